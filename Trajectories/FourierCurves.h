#ifndef RAPTOR_FOURIER_CURVES_H
#define RAPTOR_FOURIER_CURVES_H

#include "Trajectories.h"

namespace RAPTOR {

/// Finite Fourier series joint trajectories, the excitation trajectories of system
/// identification (Swevers et al. 1997): with n = degree harmonics and base frequency w,
///   q_d_j(t) = sum_{l=1}^{n} a_jl cos(l w t) + b_jl sin(l w t)
///   q_j(t)   = c_j + sum_{l=1}^{n} a_jl / (l w) sin(l w t) - b_jl / (l w) cos(l w t)
///   q_dd_j(t)= sum_{l=1}^{n} l w (-a_jl sin(l w t) + b_jl cos(l w t))
/// Layout of z: joint j owns the block z[j*(2n+1) .. j*(2n+1)+2n] =
///   [a_j1, b_j1, a_j2, b_j2, ..., a_jn, b_jn, c_j];
/// the base frequency w is the last entry, z[Nact*(2n+1)]. varLength = Nact*(2n+1) + 1.
/// q is nonlinear in w, so the Hessians are not zero (their nonzeros sit in the row and
/// column of w). w must not be zero.
class FourierCurves : public Trajectories {
  public:
    FourierCurves(double T, int N, int Nact, TimeDiscretization discretization, int degree);
    FourierCurves(const VecX& tspan, int Nact, int degree);

    std::string name() const override { return "FourierCurves"; }
    std::shared_ptr<Trajectories> on_grid(const VecX& tspan) const override {
        return copy_on_grid(*this, tspan);
    }
    bool hessian_is_zero() const override { return false; }
    /// Joint j's block, and w when it is part of z.
    std::vector<int> joint_dependencies(int j) const override;

    /// Number of harmonics n >= 1.
    int degree = 0;

  protected:
    /// For FixedFrequencyFourierCurves: w given, not part of z.
    FourierCurves(double T, int N, int Nact, TimeDiscretization discretization, int degree,
                  double fixed_w);
    FourierCurves(const VecX& tspan, int Nact, int degree, double fixed_w);

    void evaluate(const VecX& z, double t, VecX& q, VecX& q_d, VecX& q_dd, MatX* pq, MatX* pq_d,
                  MatX* pq_dd, MatX* hq, MatX* hq_d, MatX* hq_dd) const override;

    bool frequency_in_z_ = true;
    double fixed_w_ = 0.0;
};

/// FourierCurves with a given base frequency w: z holds only the per-joint blocks
/// [a_j1, b_j1, ..., a_jn, b_jn, c_j], varLength = Nact*(2n+1). Linear in z.
class FixedFrequencyFourierCurves : public FourierCurves {
  public:
    FixedFrequencyFourierCurves(double T, int N, int Nact, TimeDiscretization discretization,
                                int degree, double w);
    FixedFrequencyFourierCurves(const VecX& tspan, int Nact, int degree, double w);

    std::string name() const override { return "FixedFrequencyFourierCurves"; }
    std::shared_ptr<Trajectories> on_grid(const VecX& tspan) const override {
        return copy_on_grid(*this, tspan);
    }
    bool hessian_is_zero() const override { return true; }

    double w() const { return fixed_w_; }
};

}  // namespace RAPTOR

#endif
