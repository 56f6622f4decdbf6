#ifndef RAPTOR_MOTION_PLAN_REQUEST_H
#define RAPTOR_MOTION_PLAN_REQUEST_H

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "Model.h"

namespace RAPTOR {

/// One joint constraint of a goal: the joint at `position` within [-tolerance_below,
/// +tolerance_above] (MoveIt's defaults, absent from the file: 0).
struct JointGoal {
    std::string joint;
    double position = 0.0;
    double tolerance_above = 0.0, tolerance_below = 0.0;
};

/// A pose goal: a point fixed on `link` (target_point_offset, in the link frame) at `position`
/// (the centre of the position constraint's region, a sphere or box primitive whose size is
/// the tolerance), and, when an orientation constraint is given, the link's rotation within the
/// absolute axis tolerances (rad).
struct PoseGoal {
    std::string link;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    double position_tolerance = 0.0;  // m: the region's radius, or half its smallest box side
    std::optional<Eigen::Matrix3d> rotation;
    double rotation_tolerance = 0.0;  // rad: the smallest of the three axis tolerances
};

/// A MoveIt motion plan request (a moveit_msgs/MotionPlanRequest written as YAML, as MoveIt and
/// MotionBenchMaker save them). Read: start_state.joint_state (`name`, `position`),
/// goal_constraints[0] (its joint_constraints, or its position_constraints and
/// orientation_constraints: a pose goal), group_name, planner_id, allowed_planning_time. Plans
/// are rest to rest: velocities in the start state are not read.
///
/// Refused with a RaptorError naming the file, the field and the value: YAML that does not
/// parse, missing or wrongly typed fields, names and positions of different counts, a joint
/// named twice, non-finite values, negative tolerances, a request without goal constraints or
/// with a goal that has neither joint nor position constraints.
struct MotionPlanRequest {
    std::string file;  // what it was read from ("<string>" for parse_motion_plan_request)
    std::string group_name, planner_id;
    double allowed_planning_time = 0.0;  // s; 0 when absent
    /// start_state.joint_state as written: (joint name, position).
    std::vector<std::pair<std::string, double>> start;
    /// goal_constraints[0].joint_constraints, in the file's order.
    std::vector<JointGoal> joint_goals;
    /// goal_constraints[0]'s position (and orientation) constraint, when it has one.
    std::optional<PoseGoal> pose_goal;
    /// The request had more than one goal (the first is read; a warning says so).
    int goal_count = 0;
};

MotionPlanRequest read_motion_plan_request(const std::string& path);
/// The same from text; `source` names it in messages.
MotionPlanRequest parse_motion_plan_request(const std::string& text,
                                            const std::string& source = "<string>");

/// A request against a model: the start (and a joint-space goal) as the model's q.
struct PlanningQuery {
    VecX q_start;  // dim nv
    VecX q_goal;   // dim nv; empty when the goal is a pose (pose_goal: reach it through IK)
    /// The joints in the order of the request's goal joint constraints (model order for a pose
    /// goal), and their model DOF indices: the order of the benchmark's CSV columns.
    std::vector<std::string> joint_order;
    std::vector<int> dofs;
    std::optional<PoseGoal> pose_goal;
    /// Joints the request names that the model does not move, each said once: a URDF fixed
    /// joint (its value ignored) or a locked joint whose value differs from the lock's.
    std::vector<std::string> warnings;
};

/// Resolves a request against a model. Every degree of freedom needs a start value (from the
/// request's start state, else from `fallback`, a scene's robot_state) and, for a joint goal,
/// a goal value. A joint the model fixes (a URDF fixed joint or a ModelOptions::locked_joints
/// entry) is not refused: a fixed joint's value is ignored with a warning, a locked joint's is
/// compared with the lock (a difference above 1e-6 is a warning). Refused with a RaptorError
/// naming the request file, the joint and the value: a joint the model does not have, a
/// degree of freedom without a start or goal value, a start or goal outside the joint's
/// position limits by more than 1e-9, a pose goal on an unknown link.
/// Warnings are printed on stderr when print_warnings.
PlanningQuery resolve_request(const MotionPlanRequest& request, const Model& model,
                              const std::map<std::string, double>& fallback = {},
                              bool print_warnings = true);

}  // namespace RAPTOR

#endif
