#include "LogCholesky.h"

#include <cmath>

namespace RAPTOR {

namespace {

using Mat4 = Eigen::Matrix4d;

// Entry (row, col) of U that each of s12, s23, s13, t1, t2, t3 (theta 4..9) scales.
const int kOffRow[6] = {0, 1, 0, 0, 1, 2};
const int kOffCol[6] = {1, 2, 2, 3, 3, 3};

Mat4 unit(int r, int c) {
    Mat4 E = Mat4::Zero();
    E(r, c) = 1.0;
    return E;
}

/// pi from J: m = J33, h = J(0:3, 3), I = tr(Sigma) 1 - Sigma.
VecX parameters_of(const Mat4& J) {
    const Eigen::Matrix3d Sigma = J.topLeftCorner<3, 3>();
    const Eigen::Matrix3d I = Sigma.trace() * Eigen::Matrix3d::Identity() - Sigma;
    VecX pi(10);
    pi << J(3, 3), J(0, 3), J(1, 3), J(2, 3), I(0, 0), I(0, 1), I(0, 2), I(1, 1), I(1, 2), I(2, 2);
    return pi;
}

Mat4 pseudo_inertia(const VecX& pi) {
    Eigen::Matrix3d I;
    I << pi(4), pi(5), pi(6), pi(5), pi(7), pi(8), pi(6), pi(8), pi(9);
    Mat4 J = Mat4::Zero();
    J.topLeftCorner<3, 3>() = 0.5 * I.trace() * Eigen::Matrix3d::Identity() - I;
    J.block<3, 1>(0, 3) = pi.segment<3>(1);
    J.block<1, 3>(3, 0) = pi.segment<3>(1).transpose();
    J(3, 3) = pi(0);
    return J;
}

}  // namespace

VecX log_cholesky_to_parameters(const VecX& theta, MatX* jacobian, std::vector<MatX>* hessians) {
    check_size("log_cholesky_to_parameters", "theta", theta.size(), kLogCholeskyParameters);
    const double ea = std::exp(theta(0));
    Mat4 V = Mat4::Zero();  // U / e^alpha
    for (int k = 0; k < 3; k++) {
        V(k, k) = std::exp(theta(1 + k));
    }
    for (int k = 0; k < 6; k++) {
        V(kOffRow[k], kOffCol[k]) = theta(4 + k);
    }
    V(3, 3) = 1.0;
    const Mat4 U = ea * V;
    const VecX pi = parameters_of(U * U.transpose());
    if (!jacobian && !hessians) {
        return pi;
    }
    // dU/dtheta_a; the second derivatives are U_aa = U (alpha), U_(alpha, x) = U_x,
    // U_(dk, dk) = U_dk, all others zero.
    Mat4 dU[10];
    dU[0] = U;
    for (int k = 0; k < 3; k++) {
        dU[1 + k] = ea * V(k, k) * unit(k, k);
    }
    for (int k = 0; k < 6; k++) {
        dU[4 + k] = ea * unit(kOffRow[k], kOffCol[k]);
    }
    const auto second = [&](int a, int b) -> Mat4 {
        if (a == 0) {
            return dU[b];
        }
        if (b == 0) {
            return dU[a];
        }
        if (a == b && a <= 3) {
            return dU[a];
        }
        return Mat4::Zero();
    };
    if (jacobian) {
        jacobian->resize(10, 10);
        for (int a = 0; a < 10; a++) {
            jacobian->col(a) = parameters_of(dU[a] * U.transpose() + U * dU[a].transpose());
        }
    }
    if (hessians) {
        hessians->assign(10, MatX::Zero(10, 10));
        for (int a = 0; a < 10; a++) {
            for (int b = a; b < 10; b++) {
                const Mat4 Uab = second(a, b);
                const Mat4 d2J = Uab * U.transpose() + dU[a] * dU[b].transpose() +
                                 dU[b] * dU[a].transpose() + U * Uab.transpose();
                const VecX d2pi = parameters_of(d2J);
                for (int k = 0; k < 10; k++) {
                    (*hessians)[k](a, b) = (*hessians)[k](b, a) = d2pi(k);
                }
            }
        }
    }
    return pi;
}

double pseudo_inertia_min_eigenvalue(const VecX& pi) {
    check_size("pseudo_inertia_min_eigenvalue", "pi", pi.size(), 10);
    return Eigen::SelfAdjointEigenSolver<Mat4>(pseudo_inertia(pi)).eigenvalues()(0);
}

VecX parameters_to_log_cholesky(const VecX& pi) {
    check_size("parameters_to_log_cholesky", "pi", pi.size(), 10);
    const Mat4 J = pseudo_inertia(pi);
    // U upper triangular with J = U U^T: reverse the order, take the lower Cholesky factor,
    // reverse back (P L P with P the reversal is upper triangular).
    Mat4 P = Mat4::Zero();
    for (int k = 0; k < 4; k++) {
        P(k, 3 - k) = 1.0;
    }
    Eigen::LLT<Mat4> llt(P * J * P);
    if (llt.info() != Eigen::Success) {
        throw RaptorError(
            "parameters_to_log_cholesky: the body is not physically consistent (the "
            "pseudo-inertia's smallest eigenvalue is " +
            std::to_string(pseudo_inertia_min_eigenvalue(pi)) + ")");
    }
    const Mat4 U = P * Mat4(llt.matrixL()) * P;
    const double ea = U(3, 3);
    VecX theta(10);
    theta(0) = std::log(ea);
    for (int k = 0; k < 3; k++) {
        theta(1 + k) = std::log(U(k, k) / ea);
    }
    for (int k = 0; k < 6; k++) {
        theta(4 + k) = U(kOffRow[k], kOffCol[k]) / ea;
    }
    return theta;
}

}  // namespace RAPTOR
