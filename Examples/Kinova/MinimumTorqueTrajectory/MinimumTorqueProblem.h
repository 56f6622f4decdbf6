#ifndef RAPTOR_KINOVA_MINIMUM_TORQUE_PROBLEM_H
#define RAPTOR_KINOVA_MINIMUM_TORQUE_PROBLEM_H

// The example's problem, in a header so that tests/Optimizer.cpp checks its assembled
// derivatives too.

#include <cmath>

#include "KinovaCollisionSpheres.h"
#include "KinovaConstants.h"
#include "RAPTOR.h"

namespace RAPTOR {
namespace Kinova {

constexpr int MINIMUM_TORQUE_DEGREE = 6;
constexpr double MINIMUM_TORQUE_DURATION = 1.0;

/// The example's rest-to-rest motion.
inline VecX minimum_torque_start() {
    return (VecX(7) << 0.0, 0.3, 0.0, 1.2, 0.0, 1.0, 0.0).finished();
}
inline VecX minimum_torque_end() {
    return (VecX(7) << 0.9, -0.4, 0.5, 0.6, -0.4, 0.8, 0.7).finished();
}

class MinimumTorqueProblem : public Optimizer {
  public:
    void set_parameters(std::shared_ptr<const Model> model, const VecX& q_start, const VecX& q_end,
                        int N) {
        const Polynomial chebyshev(MINIMUM_TORQUE_DURATION, N, 7, Chebyshev, MINIMUM_TORQUE_DEGREE);
        set_parameters(model, q_start, q_end, chebyshev.tspan);
    }
    /// ... on the given instances over [0, MINIMUM_TORQUE_DURATION].
    void set_parameters(std::shared_ptr<const Model> model_in, const VecX& q_start_in,
                        const VecX& q_end_in, const VecX& tspan) {
        model = model_in;
        q_start = q_start_in;
        q_end = q_end_in;
        const int N = static_cast<int>(tspan.size());
        traj = std::make_shared<Polynomial>(tspan, 7, MINIMUM_TORQUE_DEGREE);
        dynamics = std::make_shared<InverseDynamics>(model, traj);
        // The limits hold at the instances; Optimizer::solve checks them on a fine grid and
        // adds instances where a polynomial pushed against a limit overshoots between them.
        const VecX velocity = Eigen::Map<const VecX>(Kinova::VELOCITY_LIMITS, 7);
        const VecX lower = Eigen::Map<const VecX>(Kinova::JOINT_LIMITS_LOWER, 7);
        const VecX upper = Eigen::Map<const VecX>(Kinova::JOINT_LIMITS_UPPER, 7);
        add_constraint(std::make_shared<JointLimits>(traj, lower, upper, model->joint_names()));
        add_constraint(
            std::make_shared<VelocityLimits>(traj, -velocity, velocity, model->joint_names()));
        add_constraint(std::make_shared<TorqueLimits>(
            dynamics, Eigen::Map<const VecX>(Kinova::TORQUE_LIMITS, 7)));
        add_constraint(std::make_shared<TrajectoryInitialConstraints>(traj, q_start, VecX::Zero(7),
                                                                      VecX::Zero(7)));
        add_constraint(std::make_shared<TrajectoryTerminalConstraints>(traj, q_end, VecX::Zero(7),
                                                                       VecX::Zero(7)));
        torque = std::make_shared<MinimizeTorque>(dynamics);
        add_cost(torque, 1.0 / N);
        // A little smoothing keeps the free coefficients from swinging between instances.
        add_cost(std::make_shared<MinimizeJerk>(traj), 1e-3);
        // Start from the quintic straight-line motion (a6 = 0).
        initial_guess = VecX::Zero(traj->varLength);
        for (int j = 0; j < 7; j++) {
            const double d = q_end(j) - q_start(j), T = MINIMUM_TORQUE_DURATION;
            initial_guess(j * (MINIMUM_TORQUE_DEGREE + 1)) = q_start(j);
            initial_guess(j * (MINIMUM_TORQUE_DEGREE + 1) + 3) = 10 * d / std::pow(T, 3);
            initial_guess(j * (MINIMUM_TORQUE_DEGREE + 1) + 4) = -15 * d / std::pow(T, 4);
            initial_guess(j * (MINIMUM_TORQUE_DEGREE + 1) + 5) = 6 * d / std::pow(T, 5);
        }
    }
    /// The same motion on the grid tspan (Optimizer::solve's fine-grid check and repair).
    bool build_on_grid(const VecX& tspan) override {
        const VecX guess = initial_guess;
        set_parameters(model, q_start, q_end, tspan);
        initial_guess = guess;
        return true;
    }

    std::shared_ptr<const Model> model;
    VecX q_start, q_end;
    std::shared_ptr<InverseDynamics> dynamics;
    std::shared_ptr<MinimizeTorque> torque;
};

}  // namespace Kinova
}  // namespace RAPTOR

#endif
