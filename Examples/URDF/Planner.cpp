#include "Planner.h"

namespace RAPTOR {
namespace planner {

std::shared_ptr<Trajectories> Planner::make_trajectory(int N, TimeDiscretization grid) const {
    const int n = task.model->nv();
    if (task.trajectory == "polynomial") {
        return std::make_shared<Polynomial>(task.duration, N, n, grid, task.degree);
    }
    return std::make_shared<ArmourBezierCurves>(task.duration, N, n, grid, task.q0, task.q_d0,
                                                task.q_dd0);
}

std::shared_ptr<Trajectories> Planner::make_trajectory(const VecX& tspan) const {
    const int n = task.model->nv();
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

VecX Planner::straight_motion() const {
    if (!task.goal_q) {
        throw RaptorError("Planner::straight_motion: the task has no goal configuration");
    }
    if (task.trajectory != "polynomial") {
        return *task.goal_q;
    }
    const int n = task.model->nv(), nb = task.degree + 1;
    const double T = task.duration;
    VecX z = VecX::Zero(n * nb);
    for (int j = 0; j < n; j++) {
        const double d = (*task.goal_q)(j)-task.q0(j);
        z(j * nb) = task.q0(j);
        z(j * nb + 3) = 10 * d / std::pow(T, 3);
        z(j * nb + 4) = -15 * d / std::pow(T, 4);
        z(j * nb + 5) = 6 * d / std::pow(T, 5);
    }
    return z;
}

void Planner::set_parameters(const PlannerTask& task_in) {
    task = task_in;
    const auto& model = task.model;
    const int n = model->nv();
    traj = grid.size() > 0 ? make_trajectory(grid) : make_trajectory(task.instances, Chebyshev);
    dynamics = std::make_shared<InverseDynamics>(model, traj);
    add_constraint(std::make_shared<JointLimits>(traj, task.position_lower, task.position_upper,
                                                 model->joint_names()));
    add_constraint(std::make_shared<VelocityLimits>(traj, -task.velocity_limit, task.velocity_limit,
                                                    model->joint_names()));
    add_constraint(std::make_shared<TorqueLimits>(dynamics, task.torque_limit));
    if (!task.boxes.empty() || !task.sphere_obstacles.empty()) {
        collision = std::make_shared<CollisionAvoidance>(model, traj, task.spheres, task.boxes,
                                                         task.sphere_obstacles, task.safety_margin);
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
            // At rest at the end: q_d(T) = q_dd(T) = 0 is linear in the coefficients.
            traj->compute(VecX::Zero(traj->varLength), true, false);
            MatX A(2 * n, traj->varLength);
            A << traj->pq_d_pz(last), traj->pq_dd_pz(last);
            add_constraint(std::make_shared<LinearConstraints>(A, VecX::Zero(2 * n),
                                                               VecX::Zero(2 * n), "FinalRest"));
        }
        add_cost(std::make_shared<MinimizeJerk>(traj), 1e-4);
        if (task.goal_q) {
            initial_guess = straight_motion();
        } else {
            initial_guess = VecX::Zero(traj->varLength);
            for (int j = 0; j < n; j++) {
                initial_guess(j * (task.degree + 1)) = task.q0(j);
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
