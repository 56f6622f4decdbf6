#include "BezierCurves.h"

namespace RAPTOR {

void bernstein_basis(int n, double s, BasisVector& b, BasisVector& b_s, BasisVector& b_ss) {
    // Row m of the de Casteljau triangle is the degree-m basis. The derivatives need rows n-1 and
    // n-2: d/ds B_{k,n} = n (B_{k-1,n-1} - B_{k,n-1}), d2/ds2 B_{k,n} =
    // n (n-1) (B_{k-2,n-2} - 2 B_{k-1,n-2} + B_{k,n-2}), with B_{k,m} = 0 outside 0..m.
    BasisVector row_n1, row_n2;
    b.setZero(n + 1);
    b(0) = 1.0;
    for (int m = 0; m <= n; m++) {
        if (m > 0) {
            for (int k = m; k >= 1; k--) {
                b(k) = (1.0 - s) * b(k) + s * b(k - 1);
            }
            b(0) *= (1.0 - s);
        }
        if (m == n - 2) {
            row_n2 = b.head(m + 1);
        }
        if (m == n - 1) {
            row_n1 = b.head(m + 1);
        }
    }
    const auto at = [](const BasisVector& row, int k) {
        return (k >= 0 && k < row.size()) ? row(k) : 0.0;
    };
    b_s.setZero(n + 1);
    b_ss.setZero(n + 1);
    for (int k = 0; k <= n; k++) {
        if (n >= 1) {
            b_s(k) = n * (at(row_n1, k - 1) - at(row_n1, k));
        }
        if (n >= 2) {
            b_ss(k) = n * (n - 1) * (at(row_n2, k - 2) - 2.0 * at(row_n2, k - 1) + at(row_n2, k));
        }
    }
}

BezierCurves::BezierCurves(double T, int N, int Nact, TimeDiscretization discretization,
                           int degree_in)
    : Trajectories((check_degree("BezierCurves", degree_in), Nact * (degree_in + 1)), T, N, Nact,
                   discretization),
      degree(degree_in) {}

BezierCurves::BezierCurves(const VecX& tspan, int Nact, int degree_in)
    : Trajectories((check_degree("BezierCurves", degree_in), Nact * (degree_in + 1)), tspan, Nact),
      degree(degree_in) {
    if (!(T > 0.0)) {
        throw RaptorError("BezierCurves: the last time of tspan is " + to_string(T) +
                          ", expected T > 0");
    }
}

void BezierCurves::evaluate(const VecX& z, double t, VecX& q_out, VecX& q_d_out, VecX& q_dd_out,
                            MatX* pq, MatX* pq_d, MatX* pq_dd, MatX*, MatX*, MatX*) const {
    const int nb = degree + 1;
    BasisVector b, b_s, b_ss;
    bernstein_basis(degree, t / T, b, b_s, b_ss);
    const BasisVector b_d = b_s / T;
    const BasisVector b_dd = b_ss / (T * T);
    for (int j = 0; j < Nact; j++) {
        const auto points = z.segment(j * nb, nb);
        q_out(j) = b.dot(points);
        q_d_out(j) = b_d.dot(points);
        q_dd_out(j) = b_dd.dot(points);
        if (pq != nullptr) {
            pq->row(j).segment(j * nb, nb) = b.transpose();
            pq_d->row(j).segment(j * nb, nb) = b_d.transpose();
            pq_dd->row(j).segment(j * nb, nb) = b_dd.transpose();
        }
    }
}

}  // namespace RAPTOR
