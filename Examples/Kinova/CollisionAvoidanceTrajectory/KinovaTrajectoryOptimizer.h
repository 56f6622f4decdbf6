#ifndef RAPTOR_KINOVA_TRAJECTORY_OPTIMIZER_H
#define RAPTOR_KINOVA_TRAJECTORY_OPTIMIZER_H

// The Kinova Gen3 plans a T-second trajectory from a start state (q0, q_d0, q_dd0) to a goal
// configuration around box obstacles, under the user-guide joint position, velocity and torque
// limits (KinovaConstants.h), with the project's collision spheres (KinovaCollisionSpheres.h).
//
// Two trajectory families:
//  - ArmourBezierCurves (default): z is the end configuration (7 numbers); the start state is
//    built in and the arm comes to rest at z. The cost is |q(T) - q_goal|^2: the planner gets
//    as close to the goal as it safely can in one motion (ARMOUR's receding-horizon step).
//  - Polynomial (degree 7): z holds 8 coefficients per joint; the start state and the goal at
//    rest are equality constraints, and the cost is the integral of squared jerk.

#include <memory>

#include "RAPTOR.h"
#include "TrajectoryReport.h"

namespace RAPTOR {
namespace Kinova {

struct TrajectoryTask {
    VecX q0, q_d0, q_dd0, q_goal;
    double T = 1.0;
    int N = 16;  // Chebyshev instances
    /// When set, the instances themselves (over [0, T]) instead of N Chebyshev instances: the
    /// grid the repair of Optimizer::solve refines.
    VecX tspan;
    bool polynomial = false;
    int degree = 7;  // Polynomial variant only
    std::vector<BoxObstacle> boxes;
    double safety_margin = 0.03;
    int threads =
        1;  // threads for the dynamics and collision blocks over the instances (1: serial)

    /// The default scene: the arm swings 0.9 rad about its base, low over a table, past a wall
    /// that the straight joint-space motion runs into; a floor slab and a ceiling beam bound
    /// the way around.
    static TrajectoryTask default_scene();
};

class TrajectoryOptimizer : public Optimizer {
  public:
    void set_parameters(std::shared_ptr<const Model> model, const TrajectoryTask& task);

    /// The straight joint-space motion from q0 to q_goal in this problem's trajectory family
    /// (Armour: z = q_goal; Polynomial: the quintic rest-to-rest coefficients).
    VecX straight_motion() const;

    /// The same task on the grid tspan (Optimizer::solve's fine-grid check and repair).
    bool build_on_grid(const VecX& tspan) override;

    std::shared_ptr<const Model> model;
    TrajectoryTask task;
    std::shared_ptr<InverseDynamics> dynamics;
    std::shared_ptr<CollisionAvoidance> collision;
};

/// A trajectory of the same family as `task` on another grid (for the fine-grid check).
std::shared_ptr<Trajectories> make_trajectory(const TrajectoryTask& task, int N,
                                              TimeDiscretization grid);
/// The fine-grid check's limits: the user-guide joint, velocity and torque limits, the
/// project's collision spheres against these boxes.
FineGridLimits fine_grid_limits(const std::vector<BoxObstacle>& boxes);
/// ... on the given instances.
std::shared_ptr<Trajectories> make_trajectory(const TrajectoryTask& task, const VecX& tspan);

}  // namespace Kinova
}  // namespace RAPTOR

#endif
