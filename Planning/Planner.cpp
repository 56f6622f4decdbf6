#include "Planner.h"

#include <algorithm>
#include <cmath>

#include "AccelerationLimits.h"
#include "ArmourBezierCurves.h"
#include "JointLimits.h"
#include "KinematicsConstraints.h"
#include "LinearConstraints.h"
#include "MinimizeDuration.h"
#include "MinimizeJerk.h"
#include "Polynomial.h"
#include "TargetConfiguration.h"
#include "TargetPose.h"
#include "TimeScaled.h"
#include "TorqueLimits.h"
#include "TrajectoryTerminalConstraints.h"
#include "VelocityLimits.h"

namespace RAPTOR {
namespace planner {

std::shared_ptr<Trajectories> Planner::make_trajectory(int N, TimeDiscretization grid) const {
    const int n = task.model->nv();
    if (task.free_duration) {
        return std::make_shared<TimeScaled>(
            std::make_shared<Polynomial>(1.0, N, n, grid, task.degree), task.duration);
    }
    if (task.trajectory == "polynomial") {
        return std::make_shared<Polynomial>(task.duration, N, n, grid, task.degree);
    }
    return std::make_shared<ArmourBezierCurves>(task.duration, N, n, grid, task.q0, task.q_d0,
                                                task.q_dd0);
}

std::shared_ptr<Trajectories> Planner::make_trajectory(const VecX& tspan) const {
    const int n = task.model->nv();
    if (task.free_duration) {
        // tspan spans [0, T] of the solution being refined: its normalized instants.
        return std::make_shared<TimeScaled>(
            std::make_shared<Polynomial>(TimeScaled::normalized(tspan), n, task.degree),
            task.duration);
    }
    if (task.trajectory == "polynomial") {
        return std::make_shared<Polynomial>(tspan, n, task.degree);
    }
    return std::make_shared<ArmourBezierCurves>(tspan, n, task.q0, task.q_d0, task.q_dd0);
}

bool Planner::build_on_grid(const VecX& tspan) {
    const PlannerTask same = task;
    grid = tspan;
    set_parameters(same);
    return true;
}

Ipopt::SmartPtr<Planner> make_planner(PlannerTask task, const PlanOptions& options) {
    if (options.instances >= 2) {
        task.instances = options.instances;
    }
    if (options.duration > 0.0) {
        task.duration = options.duration;
    }
    if (options.threads < 1) {
        throw RaptorError("threads: " + std::to_string(options.threads) + ", expected >= 1");
    }
    Ipopt::SmartPtr<Planner> problem = new Planner();
    problem->threads = options.threads;
    problem->set_parameters(task);
    return problem;
}

Ipopt::ApplicationReturnStatus solve_planner(Planner& problem, const PlanOptions& options) {
    RepairSettings repair = options.repair;
    if (problem.task.free_duration) {
        repair.max_rounds = std::max(repair.max_rounds, 10);
    }
    return problem.solve(options.solver, repair);
}

FineGridLimits fine_grid_limits(const PlannerTask& task) {
    FineGridLimits limits;
    limits.q_lower = task.position_lower;
    limits.q_upper = task.position_upper;
    limits.velocity = task.velocity_limit;
    limits.acceleration = task.acceleration_limit;
    limits.torque = task.torque_limit;
    limits.spheres = task.spheres;
    limits.boxes = task.boxes;
    limits.sphere_obstacles = task.sphere_obstacles;
    limits.cylinders = task.cylinders;
    return limits;
}

VecX Planner::straight_motion() const {
    if (!task.goal_q) {
        throw RaptorError("Planner::straight_motion: the task has no goal configuration");
    }
    if (task.trajectory != "polynomial") {
        return *task.goal_q;
    }
    const int n = task.model->nv(), nb = task.degree + 1;
    // With a free duration the path lives on [0, 1] (T = 1 in its coefficients), then T joins.
    const double T = task.free_duration ? 1.0 : task.duration;
    VecX z = VecX::Zero(n * nb);
    for (int j = 0; j < n; j++) {
        const double d = (*task.goal_q)(j)-task.q0(j);
        z(j * nb) = task.q0(j);
        z(j * nb + 3) = 10 * d / std::pow(T, 3);
        z(j * nb + 4) = -15 * d / std::pow(T, 4);
        z(j * nb + 5) = 6 * d / std::pow(T, 5);
    }
    if (task.free_duration) {
        return std::static_pointer_cast<TimeScaled>(traj)->join(z, task.duration);
    }
    return z;
}

void Planner::set_parameters(const PlannerTask& task_in) {
    task = task_in;
    const auto& model = task.model;
    const int n = model->nv();
    traj = grid.size() > 0 ? make_trajectory(grid) : make_trajectory(task.instances, Chebyshev);
    dynamics = std::make_shared<InverseDynamics>(model, traj);
    dynamics->set_num_threads(threads);
    add_constraint(std::make_shared<JointLimits>(traj, task.position_lower, task.position_upper,
                                                 model->joint_names()));
    add_constraint(std::make_shared<VelocityLimits>(traj, -task.velocity_limit, task.velocity_limit,
                                                    model->joint_names()));
    if (task.acceleration_limit.size() > 0) {
        add_constraint(std::make_shared<AccelerationLimits>(
            traj, -task.acceleration_limit, task.acceleration_limit, model->joint_names()));
    }
    add_constraint(std::make_shared<TorqueLimits>(dynamics, task.torque_limit));
    if (!task.boxes.empty() || !task.sphere_obstacles.empty() || !task.cylinders.empty()) {
        CollisionSettings settings;
        settings.safety_margin = task.safety_margin;
        collision = std::make_shared<CollisionAvoidance>(
            model, traj, task.spheres, Obstacles{task.boxes, task.sphere_obstacles, task.cylinders},
            settings);
        collision->set_num_threads(threads);
        add_constraint(collision);
    }
    const int last = traj->N - 1;
    if (task.trajectory == "polynomial") {
        add_constraint(
            std::make_shared<TrajectoryInitialConstraints>(traj, task.q0, task.q_d0, task.q_dd0));
        if (task.goal_q) {
            add_constraint(std::make_shared<TrajectoryTerminalConstraints>(
                traj, *task.goal_q, VecX::Zero(n), VecX::Zero(n)));
        } else {
            add_constraint(std::make_shared<KinematicsConstraints>(
                model, traj, task.end_effector, std::vector<int>{last}, task.goal_position,
                task.goal_rotation, task.position_tolerance, task.rotation_tolerance));
            // At rest at the end: q_d(T) = q_dd(T) = 0 is linear in the coefficients (with a
            // free duration: p'(1) = p''(1) = 0 in the path's, since q_d = p'/T).
            Trajectories& path =
                task.free_duration ? *std::static_pointer_cast<TimeScaled>(traj)->path : *traj;
            path.compute(VecX::Zero(path.varLength), true, false);
            MatX A = MatX::Zero(2 * n, traj->varLength);
            A.leftCols(path.varLength) << path.pq_d_pz(last), path.pq_dd_pz(last);
            add_constraint(std::make_shared<LinearConstraints>(A, VecX::Zero(2 * n),
                                                               VecX::Zero(2 * n), "FinalRest"));
        }
        if (task.free_duration) {
            add_cost(std::make_shared<MinimizeDurationAndEffort>(dynamics, task.effort_weight));
            z_lower = VecX::Constant(traj->varLength, -1e19);
            z_upper = VecX::Constant(traj->varLength, 1e19);
            z_lower(traj->duration_index()) = task.duration_lower;
            z_upper(traj->duration_index()) = task.duration_upper;
        } else {
            add_cost(std::make_shared<MinimizeJerk>(traj), 1e-4);
        }
        if (task.goal_q) {
            initial_guess = straight_motion();
        } else {
            initial_guess = VecX::Zero(traj->varLength);
            for (int j = 0; j < n; j++) {
                initial_guess(j * (task.degree + 1)) = task.q0(j);
            }
            if (task.free_duration) {
                initial_guess(traj->duration_index()) = task.duration;
            }
        }
    } else {
        if (task.goal_q) {
            add_cost(
                std::make_shared<TargetConfiguration>(traj, *task.goal_q, std::vector<int>{last}));
        } else {
            add_cost(std::make_shared<TargetPose>(model, traj, task.end_effector,
                                                  std::vector<int>{last}, task.goal_position,
                                                  task.goal_rotation, 10.0, 1.0));
        }
        initial_guess = task.q0;
    }
}

}  // namespace planner
}  // namespace RAPTOR
