#ifndef RAPTOR_MINIMIZE_DURATION_H
#define RAPTOR_MINIMIZE_DURATION_H

#include <memory>

#include "Costs.h"
#include "InverseDynamics.h"
#include "Regrid.h"
#include "Trajectories.h"

namespace RAPTOR {

/// The fastest motion: f = T, the duration of a trajectory whose duration is a decision
/// variable (TimeScaled; RaptorError for a fixed-duration trajectory). grad_f = e_T, Hessian 0.
class MinimizeDuration : public Costs {
  public:
    explicit MinimizeDuration(std::shared_ptr<Trajectories> traj);
    std::shared_ptr<Costs> on_grid(Regrid& grid) const override {
        std::shared_ptr<Trajectories> moved = grid.trajectory(traj);
        return moved ? std::make_shared<MinimizeDuration>(moved) : nullptr;
    }

    std::shared_ptr<Trajectories> traj;

  protected:
    void evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) override;

  private:
    int index_ = -1;
};

/// Fast but gentle: f = T + w * integral_0^T |tau(t)|^2 dt, the integral by the trapezoidal rule
/// on the grid: with the normalized instants s_i = t_i / T and their trapezoid weights omega_i
/// (summing to 1), f = T + w T E(z), E = sum_i omega_i |tau_i|^2. Exact derivatives:
///   grad f = (1 + w E) e_T + w T grad E,
///   hess f = w (T hess E + e_T grad E^T + grad E e_T^T),
/// with grad E = 2 sum omega_i ptau_pz(i)^T tau_i and hess E = 2 sum omega_i ptau_pz(i)^T
/// ptau_pz(i) + the weighted inverse-dynamics Hessian with weights 2 omega_i tau_i (tau depends on
/// T through q_d and q_dd, which the trajectory's Jacobians carry). The dynamics must run on a
/// trajectory with a free duration; w >= 0 (w = 0 is MinimizeDuration).
class MinimizeDurationAndEffort : public Costs {
  public:
    MinimizeDurationAndEffort(std::shared_ptr<InverseDynamics> dynamics, double effort_weight);
    std::shared_ptr<Costs> on_grid(Regrid& grid) const override {
        std::shared_ptr<InverseDynamics> moved = grid.dynamics(dynamics);
        return moved ? std::make_shared<MinimizeDurationAndEffort>(moved, effort_weight) : nullptr;
    }

    std::shared_ptr<InverseDynamics> dynamics;
    double effort_weight = 0.0;
    /// After compute: E (the time-averaged squared torque, (N m)^2) and T.
    double mean_squared_torque = 0.0, duration = 0.0;

  protected:
    void evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) override;

  private:
    int index_ = -1;
    VecX omega_;  // trapezoid weights of the normalized grid, dim N
    VecX grad_E_;
    MatX hess_E_;
    Eigen::Array<VecX, 1, Eigen::Dynamic> weights_;
};

}  // namespace RAPTOR

#endif
