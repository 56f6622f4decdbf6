#ifndef RAPTOR_KINOVA_FASTEST_TRAJECTORY_PROBLEM_H
#define RAPTOR_KINOVA_FASTEST_TRAJECTORY_PROBLEM_H

// The fastest collision-free motion of the main scene (KinovaTrajectoryOptimizer.h's default
// scene: 0.9 rad about the base, past the wall, between floor and ceiling beam), rest to rest,
// within the user-guide joint position, velocity, acceleration and torque limits. The duration T is
// a decision variable: TimeScaled wraps a polynomial built on the normalized span [0, 1]. The
// initial guess is the collision-free T = 1 s motion of the main example's Polynomial variant (the
// same polynomial: on [0, 1] its coefficients are the path's), which the solve then speeds up. In a
// header so that tests/Optimizer.cpp checks its assembled derivatives too.

#include <IpIpoptApplication.hpp>
#include <memory>

#include "KinovaCollisionSpheres.h"
#include "KinovaConstants.h"
#include "KinovaTrajectoryOptimizer.h"
#include "RAPTOR.h"

namespace RAPTOR {
namespace Kinova {

struct FastestTask {
    TrajectoryTask scene = TrajectoryTask::default_scene();  // q0, q_goal, boxes, margin
    int degree = 7;  // polynomial degree of each joint's path
    int N = 32;      // instances over the normalized span
    TimeDiscretization grid = Chebyshev;
    double T_guess = 2.0;                  // s: the initial guess's duration
    double T_lower = 0.1, T_upper = 10.0;  // s: bounds on the duration
    /// 0: minimize T alone (MinimizeDuration); > 0: T + w * integral |tau|^2 dt
    /// (MinimizeDurationAndEffort).
    double effort_weight = 0.0;
    /// The user guide's acceleration limits (KinovaConstants.h); off only to compare: without
    /// them the fastest motion accelerates at 5-17 times those limits.
    bool acceleration_limits = true;
};

class FastestTrajectoryProblem : public Optimizer {
  public:
    void set_parameters(std::shared_ptr<const Model> model_in, const FastestTask& task_in) {
        set_parameters(model_in, task_in, make_time_grid(1.0, task_in.N, task_in.grid));
    }

    /// ... on the given normalized instances s in [0, 1] (t = T s).
    void set_parameters(std::shared_ptr<const Model> model_in, const FastestTask& task_in,
                        const VecX& s) {
        model = std::move(model_in);
        task = task_in;
        const TrajectoryTask& scene = task.scene;
        scaled = std::make_shared<TimeScaled>(
            std::make_shared<Polynomial>(s, NUM_JOINTS, task.degree), task.T_guess);
        traj = scaled;
        dynamics = std::make_shared<InverseDynamics>(model, traj);
        const VecX velocity = Eigen::Map<const VecX>(VELOCITY_LIMITS, NUM_JOINTS);
        add_constraint(std::make_shared<JointLimits>(
            traj, Eigen::Map<const VecX>(JOINT_LIMITS_LOWER, NUM_JOINTS),
            Eigen::Map<const VecX>(JOINT_LIMITS_UPPER, NUM_JOINTS), model->joint_names()));
        add_constraint(
            std::make_shared<VelocityLimits>(traj, -velocity, velocity, model->joint_names()));
        if (task.acceleration_limits) {
            const VecX acceleration = Eigen::Map<const VecX>(ACCELERATION_LIMITS, NUM_JOINTS);
            add_constraint(std::make_shared<AccelerationLimits>(traj, -acceleration, acceleration,
                                                                model->joint_names()));
        }
        add_constraint(std::make_shared<TorqueLimits>(
            dynamics, Eigen::Map<const VecX>(TORQUE_LIMITS, NUM_JOINTS)));
        collision = std::make_shared<CollisionAvoidance>(model, traj, collision_spheres(),
                                                         scene.boxes, std::vector<SphereObstacle>{},
                                                         scene.safety_margin);
        add_constraint(collision);
        // Rest to rest: positions and velocities at both ends (accelerations free: the torque
        // limits bound them).
        add_constraint(
            std::make_shared<TrajectoryInitialConstraints>(traj, scene.q0, VecX::Zero(NUM_JOINTS)));
        add_constraint(std::make_shared<TrajectoryTerminalConstraints>(traj, scene.q_goal,
                                                                       VecX::Zero(NUM_JOINTS)));
        if (task.effort_weight > 0.0) {
            add_cost(std::make_shared<MinimizeDurationAndEffort>(dynamics, task.effort_weight));
        } else {
            add_cost(std::make_shared<MinimizeDuration>(traj));
        }
        const int n = scaled->path->varLength;
        z_lower = scaled->join(VecX::Constant(n, -1e19), task.T_lower);
        z_upper = scaled->join(VecX::Constant(n, 1e19), task.T_upper);
        initial_guess = straight_motion();
    }

    /// The straight joint-space line from q0 to q_goal, at rest at both ends (the quintic
    /// 10 s^3 - 15 s^4 + 6 s^5 profile), over T_guess seconds: it runs into the wall.
    VecX straight_motion() const {
        const int nb = task.degree + 1;
        VecX z_path = VecX::Zero(NUM_JOINTS * nb);
        for (int j = 0; j < NUM_JOINTS; j++) {
            const double d = task.scene.q_goal(j) - task.scene.q0(j);
            z_path(j * nb) = task.scene.q0(j);
            z_path(j * nb + 3) = 10 * d;
            z_path(j * nb + 4) = -15 * d;
            z_path(j * nb + 5) = 6 * d;
        }
        return scaled->join(z_path, task.T_guess);
    }

    /// A collision-free start: the main example's Polynomial problem (same scene, degree and
    /// limits, T = 1 s fixed, minimum jerk) solved first; its coefficients on [0, 1] are the
    /// path's, with T = 1. Returns the straight motion when that solve fails.
    VecX feasible_start(const SolverSettings& settings) const {
        TrajectoryTask fixed = task.scene;
        fixed.polynomial = true;
        fixed.degree = task.degree;
        fixed.T = 1.0;
        Ipopt::SmartPtr<TrajectoryOptimizer> first = new TrajectoryOptimizer();
        first->set_parameters(model, fixed);
        SolverSettings quiet = settings;
        quiet.quiet = true;
        quiet.derivative_test = false;
        const auto status = first->solve(quiet);
        if (status != Ipopt::Solve_Succeeded || !first->ifFeasible) {
            return straight_motion();
        }
        return scaled->join(first->solution, 1.0);
    }

    /// The same task on a grid of real times (Optimizer::solve's fine-grid check and repair):
    /// the grid spans [0, T] of the solution, so its normalized instants are tspan / T.
    bool build_on_grid(const VecX& tspan) override {
        const VecX guess = initial_guess;
        set_parameters(model, task, TimeScaled::normalized(tspan));
        initial_guess = guess;
        return true;
    }

    std::shared_ptr<const Model> model;
    FastestTask task;
    std::shared_ptr<TimeScaled> scaled;
    std::shared_ptr<InverseDynamics> dynamics;
    std::shared_ptr<CollisionAvoidance> collision;
};

}  // namespace Kinova
}  // namespace RAPTOR

#endif
