#include "Polynomial.h"

namespace RAPTOR {

namespace {
int checked_var_length(int Nact, int degree) {
    check_degree("Polynomial", degree);
    return Nact * (degree + 1);
}
}  // namespace

Polynomial::Polynomial(double T, int N, int Nact, TimeDiscretization discretization, int degree_in)
    : Trajectories(checked_var_length(Nact, degree_in), T, N, Nact, discretization),
      degree(degree_in) {}

Polynomial::Polynomial(const VecX& tspan, int Nact, int degree_in)
    : Trajectories(checked_var_length(Nact, degree_in), tspan, Nact), degree(degree_in) {}

void Polynomial::evaluate(const VecX& z, double t, VecX& q_out, VecX& q_d_out, VecX& q_dd_out,
                          MatX* pq, MatX* pq_d, MatX* pq_dd, MatX*, MatX*, MatX*) const {
    // Basis t^k and its first two time derivatives, shared by all joints.
    const int nb = degree + 1;
    BasisVector b(nb), b_d(nb), b_dd(nb);
    double power = 1.0;    // t^k
    double power_1 = 0.0;  // t^(k-1)
    double power_2 = 0.0;  // t^(k-2)
    for (int k = 0; k < nb; k++) {
        b(k) = power;
        b_d(k) = k * power_1;
        b_dd(k) = k * (k - 1) * power_2;
        power_2 = power_1;
        power_1 = power;
        power *= t;
    }
    for (int j = 0; j < Nact; j++) {
        const auto coefficients = z.segment(j * nb, nb);
        q_out(j) = b.dot(coefficients);
        q_d_out(j) = b_d.dot(coefficients);
        q_dd_out(j) = b_dd.dot(coefficients);
        if (pq != nullptr) {
            pq->row(j).segment(j * nb, nb) = b.transpose();
            pq_d->row(j).segment(j * nb, nb) = b_d.transpose();
            pq_dd->row(j).segment(j * nb, nb) = b_dd.transpose();
        }
    }
}

}  // namespace RAPTOR
