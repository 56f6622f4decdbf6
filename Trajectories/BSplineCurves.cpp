#include "BSplineCurves.h"

#include <algorithm>

namespace RAPTOR {

namespace {

int checked_degree(int degree, int control_points) {
    check_degree("BSplineCurves", degree);
    if (degree < 1) {
        throw RaptorError("BSplineCurves: degree " + std::to_string(degree) + ", expected >= 1");
    }
    if (control_points < degree + 1) {
        throw RaptorError("BSplineCurves: " + std::to_string(control_points) +
                          " control points for degree " + std::to_string(degree) +
                          ", expected at least degree + 1 = " + std::to_string(degree + 1));
    }
    return degree;
}

}  // namespace

VecX clamped_uniform_knots(int degree, int control_points) {
    const int pieces = control_points - degree;
    VecX knots(control_points + degree + 1);
    for (int k = 0; k < knots.size(); k++) {
        knots(k) = std::clamp(static_cast<double>(k - degree) / pieces, 0.0, 1.0);
    }
    return knots;
}

int bspline_basis(int p, const VecX& U, double s, BasisVector& b, BasisVector& b_s,
                  BasisVector& b_ss) {
    const int n = static_cast<int>(U.size()) - p - 1;  // control points
    // The knot span [U(i), U(i+1)) holding s; s = 1 belongs to the last non-empty span.
    int i = p;
    while (i < n - 1 && s >= U(i + 1)) {
        i++;
    }
    // ndu: the basis functions of degrees 0..p (upper triangle, ndu(r, j)) and the knot
    // differences (lower triangle, ndu(j, r)).
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxBasisSize, kMaxBasisSize> ndu(
        p + 1, p + 1);
    BasisVector left(p + 1), right(p + 1);
    ndu(0, 0) = 1.0;
    for (int j = 1; j <= p; j++) {
        left(j) = s - U(i + 1 - j);
        right(j) = U(i + j) - s;
        double saved = 0.0;
        for (int r = 0; r < j; r++) {
            ndu(j, r) = right(r + 1) + left(j - r);
            const double temp = ndu(r, j - 1) / ndu(j, r);
            ndu(r, j) = saved + right(r + 1) * temp;
            saved = left(j - r) * temp;
        }
        ndu(j, j) = saved;
    }
    b.resize(p + 1);
    b_s.setZero(p + 1);
    b_ss.setZero(p + 1);
    for (int j = 0; j <= p; j++) {
        b(j) = ndu(j, p);
    }
    // Derivatives k = 1, 2 (those above p are zero): rows of the coefficient triangle a.
    const int orders = std::min(2, p);
    Eigen::Matrix<double, 2, Eigen::Dynamic, 0, 2, kMaxBasisSize> a(2, p + 1);
    for (int r = 0; r <= p; r++) {
        int s1 = 0, s2 = 1;
        a.setZero();
        a(0, 0) = 1.0;
        for (int k = 1; k <= orders; k++) {
            double d = 0.0;
            const int rk = r - k, pk = p - k;
            if (r >= k) {
                a(s2, 0) = a(s1, 0) / ndu(pk + 1, rk);
                d = a(s2, 0) * ndu(rk, pk);
            }
            const int j1 = rk >= -1 ? 1 : -rk;
            const int j2 = r - 1 <= pk ? k - 1 : p - r;
            for (int j = j1; j <= j2; j++) {
                a(s2, j) = (a(s1, j) - a(s1, j - 1)) / ndu(pk + 1, rk + j);
                d += a(s2, j) * ndu(rk + j, pk);
            }
            if (r <= pk) {
                a(s2, k) = -a(s1, k - 1) / ndu(pk + 1, r);
                d += a(s2, k) * ndu(r, pk);
            }
            (k == 1 ? b_s : b_ss)(r) = d;
            std::swap(s1, s2);
        }
    }
    b_s *= p;
    b_ss *= p * (p - 1);
    return i - p;
}

BSplineCurves::BSplineCurves(double T, int N, int Nact, TimeDiscretization discretization,
                             int degree_in, int control_points_in)
    : Trajectories((checked_degree(degree_in, control_points_in), Nact * control_points_in), T, N,
                   Nact, discretization),
      degree(degree_in),
      control_points(control_points_in),
      knots(clamped_uniform_knots(degree_in, control_points_in)) {}

BSplineCurves::BSplineCurves(const VecX& tspan, int Nact, int degree_in, int control_points_in)
    : Trajectories((checked_degree(degree_in, control_points_in), Nact * control_points_in), tspan,
                   Nact),
      degree(degree_in),
      control_points(control_points_in),
      knots(clamped_uniform_knots(degree_in, control_points_in)) {
    if (!(T > 0.0)) {
        throw RaptorError("BSplineCurves: the last time of tspan is " + to_string(T) +
                          ", expected T > 0");
    }
}

std::vector<int> BSplineCurves::instance_dependencies(int i, int j) const {
    BasisVector b, b_s, b_ss;
    const int first = bspline_basis(degree, knots, tspan(i) / T, b, b_s, b_ss);  // as evaluate
    return z_range(j * control_points + first, degree + 1);
}

void BSplineCurves::evaluate(const VecX& z, double t, VecX& q_out, VecX& q_d_out, VecX& q_dd_out,
                             MatX* pq, MatX* pq_d, MatX* pq_dd, MatX*, MatX*, MatX*) const {
    BasisVector b, b_s, b_ss;
    // Outside [0, T] (a difference step at an end) the end pieces' polynomials continue.
    const int first = bspline_basis(degree, knots, t / T, b, b_s, b_ss);
    const BasisVector b_d = b_s / T;
    const BasisVector b_dd = b_ss / (T * T);
    const int active = degree + 1;
    for (int j = 0; j < Nact; j++) {
        const auto points = z.segment(j * control_points + first, active);
        q_out(j) = b.dot(points);
        q_d_out(j) = b_d.dot(points);
        q_dd_out(j) = b_dd.dot(points);
        if (pq != nullptr) {
            pq->row(j).segment(j * control_points + first, active) = b.transpose();
            pq_d->row(j).segment(j * control_points + first, active) = b_d.transpose();
            pq_dd->row(j).segment(j * control_points + first, active) = b_dd.transpose();
        }
    }
}

MatX BSplineCurves::derivative_control_points(const VecX& z, int order) const {
    check_decision_vector(z, "BSplineCurves::derivative_control_points");
    if (order < 0) {
        throw RaptorError("BSplineCurves::derivative_control_points: order " +
                          std::to_string(order) + ", expected >= 0");
    }
    MatX points(Nact, control_points);
    for (int j = 0; j < Nact; j++) {
        points.row(j) = z.segment(j * control_points, control_points).transpose();
    }
    // Differentiating a degree-p B-spline on knots u gives one of degree p - 1 on u(1..end-1)
    // with control points p (P_{k+1} - P_k) / (u_{k+p+1} - u_{k+1}), k = 0 .. n - 2 (in s; / T
    // in t).
    int p = degree;
    for (int d = 0; d < order; d++) {
        const int n = static_cast<int>(points.cols());
        if (p == 0 || n < 2) {
            return MatX::Zero(Nact, std::max(0, control_points - order));
        }
        MatX next(Nact, n - 1);
        for (int k = 0; k < n - 1; k++) {
            const double span = knots(k + d + p + 1) - knots(k + d + 1);
            next.col(k) = p * (points.col(k + 1) - points.col(k)) / (span * T);
        }
        points = next;
        p--;
    }
    return points;
}

}  // namespace RAPTOR
