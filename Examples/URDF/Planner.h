#ifndef RAPTOR_EXAMPLES_PLANNER_H
#define RAPTOR_EXAMPLES_PLANNER_H

#include "PlannerTask.h"
#include "RAPTOR.h"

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
/// spheres against its obstacles with its safety margin.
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
};

}  // namespace planner
}  // namespace RAPTOR

#endif
