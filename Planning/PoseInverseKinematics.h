#ifndef RAPTOR_POSE_INVERSE_KINEMATICS_H
#define RAPTOR_POSE_INVERSE_KINEMATICS_H

#include <functional>
#include <memory>
#include <string>

#include "Model.h"
#include "MotionPlanRequest.h"

namespace RAPTOR {

/// How solve_pose_goal searches.
struct PoseIkSettings {
    /// Starts: q_near first, then configurations drawn uniformly within the position limits
    /// (continuous joints: [-pi, pi]) from a std::mt19937 seeded with `seed`.
    int attempts = 200;
    int iterations = 60;  // damped least-squares steps per start
    /// Levenberg-Marquardt damping lambda^2 on J J^T (m^2, rad^2).
    double damping = 1e-4;
    /// A solution is aimed this far inside the goal's tolerances (a fraction of them), and at
    /// least within `floor` (m, rad) when a tolerance is 0.
    double aim = 0.5;
    double floor = 1e-6;
    unsigned seed = 1;
};

/// What solve_pose_goal found.
struct PoseIkResult {
    bool success = false;
    VecX q;                       // dim nv, within the position limits (success: the answer)
    double position_error = 0.0;  // m: |p(q) - goal.position| at q
    double rotation_error = 0.0;  // rad: the angle of R_goal R(q)^T (0 without an orientation)
    int attempts = 0;             // starts used
    int rejected = 0;             // solutions within the tolerances that `accept` refused
    std::string failure;          // why not: the best errors reached, the rejections
};

/// Inverse kinematics of a pose goal (PoseGoal: a point on a link at a position within a
/// tolerance, optionally the link's rotation within an angle): damped least squares
/// (Levenberg-Marquardt) on the 3- or 6-dimensional pose error, FrameKinematics' position and
/// angular Jacobians, each step clamped to the position limits; from q_near, then from random
/// starts, until a solution lies within the tolerances and `accept(q)` holds (for instance
/// "collision-free"; null accepts every one). Deterministic for a seed. The rotation error is
/// the angle of R_goal R^T (at most each of MoveIt's per-axis tolerances when within their
/// smallest). RaptorError when the link is not a frame of the model or q_near has the wrong size.
PoseIkResult solve_pose_goal(std::shared_ptr<const Model> model, const PoseGoal& goal,
                             const VecX& q_near, const std::function<bool(const VecX&)>& accept,
                             const PoseIkSettings& settings = {});

}  // namespace RAPTOR

#endif
