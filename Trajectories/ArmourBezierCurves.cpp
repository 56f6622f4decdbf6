#include "ArmourBezierCurves.h"

#include <cmath>
#include <limits>

#include "BezierCurves.h"

namespace RAPTOR {

ArmourBezierCurves::ArmourBezierCurves(double T, int N, int Nact, TimeDiscretization discretization,
                                       const VecX& q0_in, const VecX& q_d0_in, const VecX& q_dd0_in)
    : Trajectories(Nact, T, N, Nact, discretization) {
    set_initial_state(q0_in, q_d0_in, q_dd0_in);
}

ArmourBezierCurves::ArmourBezierCurves(const VecX& tspan, int Nact, const VecX& q0_in,
                                       const VecX& q_d0_in, const VecX& q_dd0_in)
    : Trajectories(Nact, tspan, Nact) {
    if (!(T > 0.0)) {
        throw RaptorError("ArmourBezierCurves: the last time of tspan is " + to_string(T) +
                          ", expected T > 0");
    }
    set_initial_state(q0_in, q_d0_in, q_dd0_in);
}

std::pair<VecX, VecX> ArmourBezierCurves::limit_box(const VecX& q_lower, const VecX& q_upper,
                                                    const VecX& velocity, int samples) const {
    check_size("ArmourBezierCurves::limit_box", "q_lower", q_lower.size(), Nact);
    check_size("ArmourBezierCurves::limit_box", "q_upper", q_upper.size(), Nact);
    check_size("ArmourBezierCurves::limit_box", "velocity", velocity.size(), Nact);
    if (samples < 2) {
        throw RaptorError("ArmourBezierCurves::limit_box: samples = " + std::to_string(samples) +
                          ", expected at least 2");
    }
    const double inf = std::numeric_limits<double>::infinity();
    VecX lower = VecX::Constant(Nact, -inf), upper = VecX::Constant(Nact, inf);
    auto narrow = [&](int j, double a, double b, double lo, double hi) {
        // lo <= a + b z <= hi
        if (std::abs(b) < 1e-12) {
            return;
        }
        double from = (lo - a) / b, to = (hi - a) / b;
        if (b < 0.0) {
            std::swap(from, to);
        }
        lower(j) = std::max(lower(j), from);
        upper(j) = std::min(upper(j), to);
    };
    VecX q_a, q_d_a, q_dd_a, q_b, q_d_b, q_dd_b;
    const VecX zero = VecX::Zero(Nact), ones = VecX::Ones(Nact);
    for (int k = 0; k < samples; k++) {
        const double t = T * k / (samples - 1);
        compute(zero, t, q_a, q_d_a, q_dd_a);
        compute(ones, t, q_b, q_d_b, q_dd_b);
        for (int j = 0; j < Nact; j++) {
            narrow(j, q_a(j), q_b(j) - q_a(j), q_lower(j), q_upper(j));
            narrow(j, q_d_a(j), q_d_b(j) - q_d_a(j), -velocity(j), velocity(j));
        }
    }
    return {lower, upper};
}

void ArmourBezierCurves::set_initial_state(const VecX& q0_in, const VecX& q_d0_in,
                                           const VecX& q_dd0_in) {
    check_size("ArmourBezierCurves", "q0", q0_in.size(), Nact);
    check_size("ArmourBezierCurves", "q_d0", q_d0_in.size(), Nact);
    check_size("ArmourBezierCurves", "q_dd0", q_dd0_in.size(), Nact);
    check_finite("ArmourBezierCurves", "q0", q0_in);
    check_finite("ArmourBezierCurves", "q_d0", q_d0_in);
    check_finite("ArmourBezierCurves", "q_dd0", q_dd0_in);
    q0 = q0_in;
    q_d0 = q_d0_in;
    q_dd0 = q_dd0_in;
}

void ArmourBezierCurves::evaluate(const VecX& z, double t, VecX& q_out, VecX& q_d_out,
                                  VecX& q_dd_out, MatX* pq, MatX* pq_d, MatX* pq_dd, MatX*, MatX*,
                                  MatX*) const {
    BasisVector b, b_s, b_ss;
    bernstein_basis(5, t / T, b, b_s, b_ss);
    // Weights of the fixed points P0, P1, P2 and of the free end point (P3 = P4 = P5).
    const double end = b(3) + b(4) + b(5);
    const double end_d = (b_s(3) + b_s(4) + b_s(5)) / T;
    const double end_dd = (b_ss(3) + b_ss(4) + b_ss(5)) / (T * T);
    for (int j = 0; j < Nact; j++) {
        const double P0 = q0(j);
        const double P1 = q0(j) + T / 5.0 * q_d0(j);
        const double P2 = q0(j) + 2.0 * T / 5.0 * q_d0(j) + T * T / 20.0 * q_dd0(j);
        q_out(j) = b(0) * P0 + b(1) * P1 + b(2) * P2 + end * z(j);
        q_d_out(j) = (b_s(0) * P0 + b_s(1) * P1 + b_s(2) * P2) / T + end_d * z(j);
        q_dd_out(j) = (b_ss(0) * P0 + b_ss(1) * P1 + b_ss(2) * P2) / (T * T) + end_dd * z(j);
        if (pq != nullptr) {
            (*pq)(j, j) = end;
            (*pq_d)(j, j) = end_d;
            (*pq_dd)(j, j) = end_dd;
        }
    }
}

}  // namespace RAPTOR
