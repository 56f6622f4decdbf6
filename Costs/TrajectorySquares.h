#ifndef RAPTOR_TRAJECTORY_SQUARES_H
#define RAPTOR_TRAJECTORY_SQUARES_H

#include <memory>
#include <vector>

#include "Costs.h"
#include "Trajectories.h"

namespace RAPTOR {

/// f = sum_r weight_r (sum_t c_t x_t - target_r)^2, where each x_t is one trajectory sample:
/// the position, velocity or acceleration (kind 0, 1, 2) of one joint at one instance. The
/// common form of the trajectory-shaping costs (jerk, path length, initial velocity and
/// acceleration, target configuration): gradient 2 sum w r J_r, Hessian
/// 2 sum w (J_r^T J_r + r H_r), with H_r from the trajectory (zero when it is linear in z).
/// On a trajectory whose hessian_is_zero() (affine in z: constant Jacobians) the Hessian is
/// the constant 2 sum w J_r^T J_r: it is computed at the first call that asks for it and added
/// from that copy afterwards, rebuilt when the residuals' weights or samples have changed.
class TrajectorySquares : public Costs {
  public:
    struct Sample {
        int kind;      // 0: q, 1: q_d, 2: q_dd
        int instance;  // 0 .. N-1
        int joint;     // 0 .. Nact-1
        double coefficient;
    };
    struct Residual {
        std::vector<Sample> samples;
        double target = 0.0;
        double weight = 1.0;
    };

    TrajectorySquares(std::string name, std::shared_ptr<Trajectories> traj,
                      std::vector<Residual> residuals);

    std::shared_ptr<Trajectories> traj;
    std::vector<Residual> residuals;

  protected:
    void evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) override;

  private:
    /// row_ = the residual's gradient (its samples' Jacobian rows, weighted).
    void fill_row(const Residual& residual);

    VecX row_;
    /// Whether constant_hessian_ was built for the residuals' current weights and samples.
    bool constant_hessian_matches();

    MatX constant_hessian_;  // 2 sum w J_r^T J_r, for a trajectory affine in z
    std::vector<double> signature_, signature_now_;  // weights and samples it was built for
    bool signature_ready_ = false;
};

}  // namespace RAPTOR

#endif
