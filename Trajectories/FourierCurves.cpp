#include "FourierCurves.h"

#include <cmath>

namespace RAPTOR {

namespace {

int block_size(const std::string& who, int degree) {
    if (degree < 1) {
        throw RaptorError(who + ": degree = " + std::to_string(degree) +
                          ", expected at least one harmonic");
    }
    return 2 * degree + 1;
}

double checked_w(const std::string& who, double w) {
    if (!std::isfinite(w) || w == 0.0) {
        throw RaptorError(who + ": w = " + to_string(w) + ", expected a finite non-zero frequency");
    }
    return w;
}

}  // namespace

FourierCurves::FourierCurves(double T, int N, int Nact, TimeDiscretization discretization,
                             int degree_in)
    : Trajectories(Nact * block_size("FourierCurves", degree_in) + 1, T, N, Nact, discretization),
      degree(degree_in) {}

FourierCurves::FourierCurves(const VecX& tspan, int Nact, int degree_in)
    : Trajectories(Nact * block_size("FourierCurves", degree_in) + 1, tspan, Nact),
      degree(degree_in) {}

FourierCurves::FourierCurves(double T, int N, int Nact, TimeDiscretization discretization,
                             int degree_in, double fixed_w)
    : Trajectories(Nact * block_size("FixedFrequencyFourierCurves", degree_in), T, N, Nact,
                   discretization),
      degree(degree_in),
      frequency_in_z_(false),
      fixed_w_(checked_w("FixedFrequencyFourierCurves", fixed_w)) {}

FourierCurves::FourierCurves(const VecX& tspan, int Nact, int degree_in, double fixed_w)
    : Trajectories(Nact * block_size("FixedFrequencyFourierCurves", degree_in), tspan, Nact),
      degree(degree_in),
      frequency_in_z_(false),
      fixed_w_(checked_w("FixedFrequencyFourierCurves", fixed_w)) {}

void FourierCurves::evaluate(const VecX& z, double t, VecX& q_out, VecX& q_d_out, VecX& q_dd_out,
                             MatX* pq, MatX* pq_d, MatX* pq_dd, MatX* hq, MatX* hq_d,
                             MatX* hq_dd) const {
    const int wi = varLength - 1;  // index of w in z, when it is there
    const double w = frequency_in_z_ ? z(wi) : fixed_w_;
    if (w == 0.0) {
        throw DecisionVectorError(name() + "::compute", wi,
                                  "= w = 0, expected a non-zero base frequency");
    }
    const int block = 2 * degree + 1;
    for (int j = 0; j < Nact; j++) {
        const int offset = j * block;
        double q_j = z(offset + 2 * degree);  // c_j
        double q_d_j = 0.0, q_dd_j = 0.0;
        // Derivatives of q_j, q_d_j, q_dd_j with respect to w, first and second.
        double q_w = 0.0, q_d_w = 0.0, q_dd_w = 0.0;
        double q_ww = 0.0, q_d_ww = 0.0, q_dd_ww = 0.0;
        for (int l = 1; l <= degree; l++) {
            const double a = z(offset + 2 * (l - 1));
            const double b = z(offset + 2 * (l - 1) + 1);
            const double u = l * t;  // theta = u w
            const double s = std::sin(u * w), c = std::cos(u * w);
            const double lw = l * w;
            // Basis of q (coefficients of a and b) and their w-derivatives.
            const double A = s / lw, Bq = -c / lw;
            const double A_w = (u * w * c - s) / (lw * w);
            const double Bq_w = (u * w * s + c) / (lw * w);
            const double A_ww = (-u * u * w * w * s - 2.0 * u * w * c + 2.0 * s) / (lw * w * w);
            const double Bq_ww = (u * u * w * w * c - 2.0 * u * w * s - 2.0 * c) / (lw * w * w);
            // Basis of q_d: cos, sin.
            const double Da_w = -u * s, Db_w = u * c;
            const double Da_ww = -u * u * c, Db_ww = -u * u * s;
            // Basis of q_dd: -l w sin, l w cos.
            const double Ea = -lw * s, Eb = lw * c;
            const double Ea_w = -(l * s + lw * u * c), Eb_w = l * c - lw * u * s;
            const double Ea_ww = -(2.0 * l * u * c - lw * u * u * s);
            const double Eb_ww = -2.0 * l * u * s - lw * u * u * c;

            q_j += a * A + b * Bq;
            q_d_j += a * c + b * s;
            q_dd_j += a * Ea + b * Eb;
            q_w += a * A_w + b * Bq_w;
            q_d_w += a * Da_w + b * Db_w;
            q_dd_w += a * Ea_w + b * Eb_w;
            q_ww += a * A_ww + b * Bq_ww;
            q_d_ww += a * Da_ww + b * Db_ww;
            q_dd_ww += a * Ea_ww + b * Eb_ww;

            if (pq != nullptr) {
                const int ia = offset + 2 * (l - 1), ib = ia + 1;
                (*pq)(j, ia) = A;
                (*pq)(j, ib) = Bq;
                (*pq_d)(j, ia) = c;
                (*pq_d)(j, ib) = s;
                (*pq_dd)(j, ia) = Ea;
                (*pq_dd)(j, ib) = Eb;
                if (hq != nullptr && frequency_in_z_) {
                    hq[j](ia, wi) = hq[j](wi, ia) = A_w;
                    hq[j](ib, wi) = hq[j](wi, ib) = Bq_w;
                    hq_d[j](ia, wi) = hq_d[j](wi, ia) = Da_w;
                    hq_d[j](ib, wi) = hq_d[j](wi, ib) = Db_w;
                    hq_dd[j](ia, wi) = hq_dd[j](wi, ia) = Ea_w;
                    hq_dd[j](ib, wi) = hq_dd[j](wi, ib) = Eb_w;
                }
            }
        }
        q_out(j) = q_j;
        q_d_out(j) = q_d_j;
        q_dd_out(j) = q_dd_j;
        if (pq != nullptr) {
            (*pq)(j, offset + 2 * degree) = 1.0;
            if (frequency_in_z_) {
                (*pq)(j, wi) = q_w;
                (*pq_d)(j, wi) = q_d_w;
                (*pq_dd)(j, wi) = q_dd_w;
                if (hq != nullptr) {
                    hq[j](wi, wi) = q_ww;
                    hq_d[j](wi, wi) = q_d_ww;
                    hq_dd[j](wi, wi) = q_dd_ww;
                }
            }
        }
    }
}

std::vector<int> FourierCurves::joint_dependencies(int j) const {
    std::vector<int> out = z_range(j * (2 * degree + 1), 2 * degree + 1);
    if (frequency_in_z_) {
        out.push_back(varLength - 1);
    }
    return out;
}

FixedFrequencyFourierCurves::FixedFrequencyFourierCurves(double T, int N, int Nact,
                                                         TimeDiscretization discretization,
                                                         int degree, double w)
    : FourierCurves(T, N, Nact, discretization, degree, w) {}

FixedFrequencyFourierCurves::FixedFrequencyFourierCurves(const VecX& tspan, int Nact, int degree,
                                                         double w)
    : FourierCurves(tspan, Nact, degree, w) {}

}  // namespace RAPTOR
