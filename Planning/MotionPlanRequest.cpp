#include "MotionPlanRequest.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <iostream>
#include <set>

#include "detail/YamlReader.h"

namespace RAPTOR {

namespace {

using detail::Reader;

double tolerance(const Reader& read, const YAML::Node& node, const std::string& key,
                 const std::string& field) {
    if (!node[key]) {
        return 0.0;
    }
    const double value = read.number(node[key], field + "." + key);
    if (value < 0.0) {
        read.fail(field + "." + key, to_string(value) + ", expected a tolerance >= 0");
    }
    return value;
}

PoseGoal read_pose_goal(const Reader& read, const YAML::Node& goal, const std::string& field) {
    PoseGoal pose;
    const YAML::Node positions =
        read.list(goal["position_constraints"], field + ".position_constraints");
    if (positions.size() != 1) {
        read.fail(field + ".position_constraints",
                  std::to_string(positions.size()) + " constraints, expected one");
    }
    const std::string at = field + ".position_constraints[0]";
    const YAML::Node pc = positions[0];
    pose.link = read.text(read.required(pc, "link_name", at + ".link_name"), at + ".link_name");
    if (pc["target_point_offset"]) {
        pose.offset =
            detail::ros_point(read, pc["target_point_offset"], at + ".target_point_offset");
    }
    const YAML::Node region = read.required(pc, "constraint_region", at + ".constraint_region");
    const std::string rat = at + ".constraint_region";
    const YAML::Node primitives =
        read.list(read.required(region, "primitives", rat + ".primitives"), rat + ".primitives");
    const YAML::Node poses =
        read.list(read.required(region, "primitive_poses", rat + ".primitive_poses"),
                  rat + ".primitive_poses");
    if (primitives.size() != 1 || poses.size() != 1) {
        read.fail(rat, "expected one primitive and one primitive pose");
    }
    const YAML::Node pose_node = poses[0];
    pose.position = detail::ros_point(
        read, read.required(pose_node, "position", rat + ".primitive_poses[0].position"),
        rat + ".primitive_poses[0].position");
    const std::string type =
        read.text(read.required(primitives[0], "type", rat + ".primitives[0].type"),
                  rat + ".primitives[0].type");
    const YAML::Node dims =
        read.required(primitives[0], "dimensions", rat + ".primitives[0].dimensions");
    if (type == "sphere" || type == "2") {
        pose.position_tolerance = read.vector(dims, rat + ".primitives[0].dimensions", 1)(0);
    } else if (type == "box" || type == "1") {
        pose.position_tolerance =
            read.vector(dims, rat + ".primitives[0].dimensions", 3).minCoeff() / 2;
    } else {
        read.fail(rat + ".primitives[0].type",
                  "'" + type + "', expected sphere or box for a goal region");
    }
    if (!(pose.position_tolerance >= 0.0)) {
        read.fail(rat + ".primitives[0].dimensions", "expected sizes >= 0");
    }
    if (goal["orientation_constraints"]) {
        const YAML::Node orientations =
            read.list(goal["orientation_constraints"], field + ".orientation_constraints");
        if (orientations.size() > 1) {
            read.fail(field + ".orientation_constraints",
                      std::to_string(orientations.size()) + " constraints, expected at most one");
        }
        if (orientations.size() == 1) {
            const std::string oat = field + ".orientation_constraints[0]";
            const YAML::Node oc = orientations[0];
            const std::string link =
                read.text(read.required(oc, "link_name", oat + ".link_name"), oat + ".link_name");
            if (link != pose.link) {
                read.fail(oat + ".link_name",
                          "'" + link + "', but the position constraint is on '" + pose.link + "'");
            }
            pose.rotation = detail::ros_rotation(
                read, read.required(oc, "orientation", oat + ".orientation"), oat + ".orientation");
            pose.rotation_tolerance =
                std::min({tolerance(read, oc, "absolute_x_axis_tolerance", oat),
                          tolerance(read, oc, "absolute_y_axis_tolerance", oat),
                          tolerance(read, oc, "absolute_z_axis_tolerance", oat)});
        }
    }
    return pose;
}

MotionPlanRequest read_request(const YAML::Node& root, const std::string& source) {
    const Reader read(source);
    if (!root.IsMap()) {
        throw RaptorError(source + ": expected a YAML map at the top level (a MotionPlanRequest)");
    }
    MotionPlanRequest request;
    request.file = source;
    if (root["group_name"]) {
        request.group_name = read.text(root["group_name"], "group_name");
    }
    if (root["planner_id"]) {
        request.planner_id = read.text(root["planner_id"], "planner_id");
    }
    if (root["allowed_planning_time"]) {
        request.allowed_planning_time =
            read.number(root["allowed_planning_time"], "allowed_planning_time");
    }
    if (root["start_state"]) {
        const YAML::Node state = read.section(root, "start_state", "start_state");
        const YAML::Node js = read.section(state, "joint_state", "start_state.joint_state");
        if (js && (js["name"] || js["position"])) {
            const std::string field = "start_state.joint_state";
            const YAML::Node names =
                read.list(read.required(js, "name", field + ".name"), field + ".name");
            const VecX q = read.vector(read.required(js, "position", field + ".position"),
                                       field + ".position", static_cast<int>(names.size()));
            std::set<std::string> seen;
            for (size_t j = 0; j < names.size(); j++) {
                const std::string name =
                    read.text(names[j], field + ".name[" + std::to_string(j) + "]");
                if (!seen.insert(name).second) {
                    read.fail(field + ".name", "joint '" + name + "' is named twice");
                }
                request.start.emplace_back(name, q(static_cast<int>(j)));
            }
        }
    }
    const YAML::Node goals =
        read.list(read.required(root, "goal_constraints", "goal_constraints"), "goal_constraints");
    if (goals.size() == 0) {
        read.fail("goal_constraints", "no goal");
    }
    request.goal_count = static_cast<int>(goals.size());
    const YAML::Node goal = goals[0];
    const std::string field = "goal_constraints[0]";
    if (!goal.IsMap()) {
        read.fail(field, "expected a map of constraints");
    }
    const bool has_joints = goal["joint_constraints"] && goal["joint_constraints"].IsSequence() &&
                            goal["joint_constraints"].size() > 0;
    const bool has_position = goal["position_constraints"] &&
                              goal["position_constraints"].IsSequence() &&
                              goal["position_constraints"].size() > 0;
    if (has_joints) {
        const YAML::Node joints = goal["joint_constraints"];
        std::set<std::string> seen;
        for (size_t k = 0; k < joints.size(); k++) {
            const std::string at = field + ".joint_constraints[" + std::to_string(k) + "]";
            const YAML::Node jc = joints[k];
            JointGoal joint;
            joint.joint =
                read.text(read.required(jc, "joint_name", at + ".joint_name"), at + ".joint_name");
            joint.position =
                read.number(read.required(jc, "position", at + ".position"), at + ".position");
            joint.tolerance_above = tolerance(read, jc, "tolerance_above", at);
            joint.tolerance_below = tolerance(read, jc, "tolerance_below", at);
            if (!seen.insert(joint.joint).second) {
                read.fail(at + ".joint_name", "joint '" + joint.joint + "' is named twice");
            }
            request.joint_goals.push_back(joint);
        }
    } else if (goal["joint_constraints"] && !goal["joint_constraints"].IsSequence()) {
        read.fail(field + ".joint_constraints", "expected a list");
    }
    if (has_position) {
        if (has_joints) {
            read.fail(field, "has joint and position constraints; expected one kind of goal");
        }
        request.pose_goal = read_pose_goal(read, goal, field);
    }
    if (!has_joints && !has_position) {
        read.fail(field, "has neither joint_constraints nor position_constraints");
    }
    return request;
}

}  // namespace

MotionPlanRequest read_motion_plan_request(const std::string& path) {
    return read_request(detail::load_yaml(nullptr, path, "motion plan request file"), path);
}

MotionPlanRequest parse_motion_plan_request(const std::string& text, const std::string& source) {
    return read_request(detail::load_yaml(&text, source, "motion plan request"), source);
}

PlanningQuery resolve_request(const MotionPlanRequest& request, const Model& model,
                              const std::map<std::string, double>& fallback, bool print_warnings) {
    const std::string& file = request.file;
    const int nv = model.nv();
    PlanningQuery query;
    const std::vector<std::string>& fixed = model.fixed_joint_names();
    // Where a joint named in the request goes: its DOF, or -1 after the fixed-joint rules.
    std::set<std::string> warned;
    const auto dof_of = [&](const std::string& joint, double value, const std::string& where) {
        const auto& names = model.joint_names();
        const auto it = std::find(names.begin(), names.end(), joint);
        if (it != names.end()) {
            return static_cast<int>(it - names.begin());
        }
        const auto locked = model.locked_joints().find(joint);
        std::string warning;
        if (locked != model.locked_joints().end()) {
            if (std::abs(locked->second - value) > 1e-6) {
                warning = file + ": " + where + ": joint '" + joint + "' is locked at " +
                          to_string(locked->second) + " in the model; the request's " +
                          to_string(value) + " is not used";
            }
        } else if (std::find(fixed.begin(), fixed.end(), joint) != fixed.end()) {
            warning = file + ": " + where + ": joint '" + joint +
                      "' is fixed in the model; the request's value " + to_string(value) +
                      " is ignored";
        } else if (model.has_mimic_joints() &&
                   std::find(model.body_joint_names().begin(), model.body_joint_names().end(),
                             joint) != model.body_joint_names().end()) {
            warning = file + ": " + where + ": joint '" + joint +
                      "' mimics another joint in the model; the request's value " +
                      to_string(value) + " is ignored";
        } else {
            throw RaptorError(file + ": " + where + ": joint '" + joint + "' is not a joint of " +
                              model.source());
        }
        if (!warning.empty() && warned.insert(joint).second) {
            query.warnings.push_back(warning);
        }
        return -1;
    };
    const auto check_limits = [&](int dof, double value, const std::string& where) {
        const double lo = model.position_lower()(dof), hi = model.position_upper()(dof);
        if (!std::isfinite(value) || value < lo - 1e-9 || value > hi + 1e-9) {
            throw RaptorError(file + ": " + where + ": joint '" + model.joint_names()[dof] +
                              "' at " + to_string(value) + " is outside its limits [" +
                              to_string(lo) + ", " + to_string(hi) + "]");
        }
    };

    query.q_start = VecX::Constant(nv, std::numeric_limits<double>::quiet_NaN());
    for (const auto& [joint, value] : request.start) {
        const int dof = dof_of(joint, value, "start_state");
        if (dof >= 0) {
            query.q_start(dof) = value;
        }
    }
    for (int j = 0; j < nv; j++) {
        if (std::isnan(query.q_start(j))) {
            const auto it = fallback.find(model.joint_names()[j]);
            if (it == fallback.end()) {
                throw RaptorError(file + ": start_state: no position for joint '" +
                                  model.joint_names()[j] + "'");
            }
            query.q_start(j) = it->second;
        }
        check_limits(j, query.q_start(j), "start_state");
    }

    if (request.pose_goal) {
        model.frame_id(request.pose_goal->link);  // throws naming an unknown link
        query.pose_goal = request.pose_goal;
        query.joint_order = model.joint_names();
        for (int j = 0; j < nv; j++) {
            query.dofs.push_back(j);
        }
    } else {
        query.q_goal = VecX::Constant(nv, std::numeric_limits<double>::quiet_NaN());
        for (const JointGoal& goal : request.joint_goals) {
            const int dof = dof_of(goal.joint, goal.position, "goal_constraints[0]");
            if (dof < 0) {
                continue;
            }
            check_limits(dof, goal.position, "goal_constraints[0]");
            query.q_goal(dof) = goal.position;
            query.joint_order.push_back(goal.joint);
            query.dofs.push_back(dof);
        }
        for (int j = 0; j < nv; j++) {
            if (std::isnan(query.q_goal(j))) {
                throw RaptorError(file + ": goal_constraints[0]: no joint constraint for joint '" +
                                  model.joint_names()[j] + "'");
            }
        }
    }
    if (request.goal_count > 1) {
        query.warnings.push_back(file + ": " + std::to_string(request.goal_count) +
                                 " goals; the first is planned for");
    }
    if (print_warnings) {
        for (const std::string& w : query.warnings) {
            std::cerr << "warning: " << w << "\n";
        }
    }
    return query;
}

}  // namespace RAPTOR
