#include "RotationLog.h"

#include <algorithm>
#include <cmath>

namespace RAPTOR {

namespace {

/// f(c) = acos(c) / sqrt(1 - c^2) and its first two derivatives.
void theta_over_sin(double c, double& f, double& f1, double& f2) {
    const double x = 1.0 - c;
    if (x < 1e-3) {
        // f(1 - x) = sum a_n x^n; truncation error below 1e-18 for x < 1e-3.
        static const double a[] = {1.0,       1.0 / 3,   2.0 / 15,   2.0 / 35,
                                   8.0 / 315, 8.0 / 693, 16.0 / 3003};
        f = f1 = f2 = 0.0;
        double power = 1.0;
        for (int n = 0; n < 7; n++) {
            f += a[n] * power;
            if (n + 1 < 7) {
                f1 -= (n + 1) * a[n + 1] * power;  // d/dc = -d/dx
            }
            if (n + 2 < 7) {
                f2 += (n + 2) * (n + 1) * a[n + 2] * power;
            }
            power *= x;
        }
        return;
    }
    const double s2 = 1.0 - c * c;
    f = std::acos(c) / std::sqrt(s2);
    f1 = (c * f - 1.0) / s2;
    f2 = (f + 3.0 * c * f1) / s2;
}

}  // namespace

void RotationLog::compute(const Eigen::Matrix3d& R, bool compute_derivatives,
                          bool compute_hessian) {
    const double c = std::clamp((R.trace() - 1.0) / 2.0, -1.0, 1.0);
    const Eigen::Vector3d w(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
    double f, f1, f2;
    theta_over_sin(c, f, f1, f2);
    phi = 0.5 * f * w;
    if (!compute_derivatives && !compute_hessian) {
        return;
    }
    // Gradients of c and of w_k with respect to the entries (index r + 3 col).
    Eigen::Matrix<double, 9, 1> dc = Eigen::Matrix<double, 9, 1>::Zero();
    dc(0) = dc(4) = dc(8) = 0.5;
    Eigen::Matrix<double, 3, 9> dw = Eigen::Matrix<double, 3, 9>::Zero();
    dw(0, 5) = 1.0;   // R(2,1)
    dw(0, 7) = -1.0;  // R(1,2)
    dw(1, 6) = 1.0;   // R(0,2)
    dw(1, 2) = -1.0;  // R(2,0)
    dw(2, 1) = 1.0;   // R(1,0)
    dw(2, 3) = -1.0;  // R(0,1)
    for (int k = 0; k < 3; k++) {
        jacobian.row(k) = 0.5 * (f1 * w(k) * dc.transpose() + f * dw.row(k));
    }
    if (!compute_hessian) {
        return;
    }
    for (int k = 0; k < 3; k++) {
        hessian[k] = 0.5 * (f2 * w(k) * dc * dc.transpose() +
                            f1 * (dc * dw.row(k) + dw.row(k).transpose() * dc.transpose()));
    }
}

}  // namespace RAPTOR
