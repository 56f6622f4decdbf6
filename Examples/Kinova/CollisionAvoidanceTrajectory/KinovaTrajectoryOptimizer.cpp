#include "KinovaTrajectoryOptimizer.h"

#include "KinovaCollisionSpheres.h"
#include "KinovaConstants.h"

namespace RAPTOR {
namespace Kinova {

namespace {
VecX from_array(const double* values) {
    return Eigen::Map<const VecX>(values, NUM_JOINTS);
}

BoxObstacle box(const std::string& name, const Eigen::Vector3d& center, double yaw,
                const Eigen::Vector3d& half) {
    BoxObstacle b;
    b.name = name;
    b.center = center;
    b.rotation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    b.half_sizes = half;
    return b;
}
}  // namespace

TrajectoryTask TrajectoryTask::default_scene() {
    TrajectoryTask task;
    task.q0 = (VecX(7) << 0.0, 0.8, 0.0, 1.5, 0.0, 0.8, 0.0).finished();
    task.q_d0 = VecX::Zero(7);
    task.q_dd0 = VecX::Zero(7);
    task.q_goal = (VecX(7) << 0.9, 0.8, 0.0, 1.5, 0.0, 0.8, 0.0).finished();
    // Positive joint_1 turns the arm from +x towards -y; the wrist sweeps at 0.4-0.55 m from the
    // base axis, 0.2-0.45 m high. The wall stands across that sweep halfway (yaw -0.45 rad).
    const double wall_yaw = -0.45;
    task.boxes = {
        box("wall", Eigen::Vector3d(0.47 * std::cos(wall_yaw), 0.47 * std::sin(wall_yaw), 0.15),
            wall_yaw, Eigen::Vector3d(0.12, 0.03, 0.2)),
        box("floor", Eigen::Vector3d(0.3, -0.3, -0.06), 0.0, Eigen::Vector3d(0.6, 0.6, 0.05)),
        box("ceiling_beam", Eigen::Vector3d(0.35, -0.2, 0.95), 0.3,
            Eigen::Vector3d(0.3, 0.08, 0.03))};
    return task;
}

std::shared_ptr<Trajectories> make_trajectory(const TrajectoryTask& task, int N,
                                              TimeDiscretization grid) {
    if (task.polynomial) {
        return std::make_shared<Polynomial>(task.T, N, NUM_JOINTS, grid, task.degree);
    }
    return std::make_shared<ArmourBezierCurves>(task.T, N, NUM_JOINTS, grid, task.q0, task.q_d0,
                                                task.q_dd0);
}

std::shared_ptr<Trajectories> make_trajectory(const TrajectoryTask& task, const VecX& tspan) {
    if (task.polynomial) {
        return std::make_shared<Polynomial>(tspan, NUM_JOINTS, task.degree);
    }
    return std::make_shared<ArmourBezierCurves>(tspan, NUM_JOINTS, task.q0, task.q_d0, task.q_dd0);
}

FineGridLimits fine_grid_limits(const std::vector<BoxObstacle>& boxes) {
    FineGridLimits limits;
    limits.q_lower = from_array(JOINT_LIMITS_LOWER);
    limits.q_upper = from_array(JOINT_LIMITS_UPPER);
    limits.velocity = from_array(VELOCITY_LIMITS);
    limits.torque = from_array(TORQUE_LIMITS);
    limits.spheres = collision_spheres();
    limits.boxes = boxes;
    return limits;
}

bool TrajectoryOptimizer::build_on_grid(const VecX& tspan) {
    TrajectoryTask on_grid = task;
    on_grid.tspan = tspan;
    set_parameters(model, on_grid);
    return true;
}

void TrajectoryOptimizer::set_parameters(std::shared_ptr<const Model> model_in,
                                         const TrajectoryTask& task_in) {
    model = std::move(model_in);
    task = task_in;
    check_size("Kinova::TrajectoryOptimizer", "q0", task.q0.size(), NUM_JOINTS);
    check_size("Kinova::TrajectoryOptimizer", "q_d0", task.q_d0.size(), NUM_JOINTS);
    check_size("Kinova::TrajectoryOptimizer", "q_dd0", task.q_dd0.size(), NUM_JOINTS);
    check_size("Kinova::TrajectoryOptimizer", "q_goal", task.q_goal.size(), NUM_JOINTS);
    if (model->nv() != NUM_JOINTS) {
        throw RaptorError("Kinova::TrajectoryOptimizer: model " + model->name() + " has " +
                          std::to_string(model->nv()) + " joints, expected 7");
    }
    traj = task.tspan.size() > 0 ? make_trajectory(task, task.tspan)
                                 : make_trajectory(task, task.N, Chebyshev);
    dynamics = std::make_shared<InverseDynamics>(model, traj);
    dynamics->set_num_threads(task.threads);
    const VecX velocity = from_array(VELOCITY_LIMITS);
    add_constraint(std::make_shared<JointLimits>(traj, from_array(JOINT_LIMITS_LOWER),
                                                 from_array(JOINT_LIMITS_UPPER),
                                                 model->joint_names()));
    add_constraint(
        std::make_shared<VelocityLimits>(traj, -velocity, velocity, model->joint_names()));
    add_constraint(std::make_shared<TorqueLimits>(dynamics, from_array(TORQUE_LIMITS)));
    collision =
        std::make_shared<CollisionAvoidance>(model, traj, collision_spheres(), task.boxes,
                                             std::vector<SphereObstacle>{}, task.safety_margin);
    collision->set_num_threads(task.threads);
    add_constraint(collision);
    if (task.polynomial) {
        add_constraint(
            std::make_shared<TrajectoryInitialConstraints>(traj, task.q0, task.q_d0, task.q_dd0));
        add_constraint(std::make_shared<TrajectoryTerminalConstraints>(
            traj, task.q_goal, VecX::Zero(7), VecX::Zero(7)));
        add_cost(std::make_shared<MinimizeJerk>(traj), 1e-4);
        initial_guess = straight_motion();
    } else {
        add_cost(std::make_shared<TargetConfiguration>(traj, task.q_goal,
                                                       std::vector<int>{traj->N - 1}));
        // Start from staying put: a safe motion from which Ipopt pushes towards the goal.
        initial_guess = task.q0;
    }
}

VecX TrajectoryOptimizer::straight_motion() const {
    if (!task.polynomial) {
        return task.q_goal;  // from rest, ARMOUR's Bezier to z is the straight line q0 -> z
    }
    // Quintic rest-to-rest: q0 + d (10 s^3 - 15 s^4 + 6 s^5), s = t / T, as coefficients of t^k.
    const int nb = task.degree + 1;
    VecX z = VecX::Zero(NUM_JOINTS * nb);
    const double T = task.T;
    for (int j = 0; j < NUM_JOINTS; j++) {
        const double d = task.q_goal(j) - task.q0(j);
        z(j * nb) = task.q0(j);
        z(j * nb + 3) = 10 * d / std::pow(T, 3);
        z(j * nb + 4) = -15 * d / std::pow(T, 4);
        z(j * nb + 5) = 6 * d / std::pow(T, 5);
    }
    return z;
}

}  // namespace Kinova
}  // namespace RAPTOR
