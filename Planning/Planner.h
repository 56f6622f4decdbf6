#ifndef RAPTOR_PLANNER_H
#define RAPTOR_PLANNER_H

#include "InverseDynamics.h"
#include "IpoptSetup.h"
#include "Optimizer.h"
#include "PlannerTask.h"
#include "TrajectoryReport.h"

namespace RAPTOR {
namespace planner {

/// The trajectory problem of a PlannerTask, for any URDF arm:
///  - armour: ArmourBezierCurves from the start state; cost |q(T) - goal|^2 (goal q) or the
///    TargetPose cost of the end effector (goal pose);
///  - polynomial: Polynomial of the task's degree; the start state as TrajectoryInitialConstraints;
///    the goal as TrajectoryTerminalConstraints at rest (goal q) or as KinematicsConstraints at
///    the last instance plus zero final velocity and acceleration (goal pose); cost 1e-4 jerk.
///  - polynomial with duration: free: the same on TimeScaled(Polynomial on [0, 1]), T bounded by
///    duration_bounds, cost T + effort_weight * integral |tau|^2 dt (MinimizeDurationAndEffort).
/// Always: joint position, velocity and torque limits, and collision avoidance of the task's
/// spheres against its obstacles with its safety margin; acceleration limits when the task has
/// them (by default with a free duration, where the robot's are known).
class Planner : public Optimizer {
  public:
    void set_parameters(const PlannerTask& task);

    /// A trajectory of the task's family on another grid.
    std::shared_ptr<Trajectories> make_trajectory(int N, TimeDiscretization grid) const;
    std::shared_ptr<Trajectories> make_trajectory(const VecX& tspan) const;
    /// The same task on the grid tspan (Optimizer::solve's fine-grid check and repair).
    bool build_on_grid(const VecX& tspan) override;
    /// The straight joint-space motion to the goal configuration (only with a goal q).
    VecX straight_motion() const;

    PlannerTask task;
    /// The instances, when build_on_grid set them (otherwise task.instances Chebyshev ones).
    VecX grid;
    std::shared_ptr<InverseDynamics> dynamics;
    std::shared_ptr<CollisionAvoidance> collision;
    /// Threads of dynamics and collision (set before set_parameters; kept on every grid).
    int threads = 1;
};

/// What the urdf_planner command line and Python's raptor.plan() change in a task and how they
/// solve it.
struct PlanOptions {
    int instances = 0;      // >= 2: replaces task.instances
    double duration = 0.0;  // > 0: replaces task.duration (the initial guess with a free one)
    int threads = 1;        // InverseDynamics and CollisionAvoidance spread over the instances
    SolverSettings solver;
    /// The verify-and-repair settings; with a free duration max_rounds is raised to at least 10
    /// (a minimum-time motion rides its limits over whole stretches).
    RepairSettings repair;
};

/// The task's problem with the options applied (RaptorError for threads < 1). Hold it in the
/// SmartPtr: Optimizer::solve needs it.
Ipopt::SmartPtr<Planner> make_planner(PlannerTask task, const PlanOptions& options);
/// Solves it with the options' solver and repair settings (Optimizer::solve).
Ipopt::ApplicationReturnStatus solve_planner(Planner& problem, const PlanOptions& options);
/// The task's limits, spheres and obstacles, for the fine-grid report and the solution files.
FineGridLimits fine_grid_limits(const PlannerTask& task);

}  // namespace planner
}  // namespace RAPTOR

#endif
