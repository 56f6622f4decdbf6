#include "PlanningScene.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <map>

#include "detail/YamlReader.h"

namespace RAPTOR {

namespace {

using detail::Reader;

/// A pose map {position, orientation}; a missing part is the identity's.
Transform scene_pose(const Reader& read, const YAML::Node& node, const std::string& field) {
    if (!node.IsMap()) {
        read.fail(field, "expected a map with position and orientation");
    }
    Transform pose;
    if (node["position"]) {
        pose.p = detail::ros_point(read, node["position"], field + ".position");
    }
    if (node["orientation"]) {
        pose.R = detail::ros_rotation(read, node["orientation"], field + ".orientation");
    }
    return pose;
}

double positive(const Reader& read, const YAML::Node& node, const std::string& field) {
    const double value = read.number(node, field);
    if (!(value > 0.0)) {
        read.fail(field, to_string(value) + ", expected a size > 0");
    }
    return value;
}

void read_object(const Reader& read, const YAML::Node& object, const std::string& field,
                 PlanningScene& scene, std::map<std::string, std::string>& object_of) {
    if (!object.IsMap()) {
        read.fail(field, "expected a map (a collision object)");
    }
    const std::string id = read.text(read.required(object, "id", field + ".id"), field + ".id");
    const std::string where = field + " (" + id + ")";
    if (object["operation"]) {
        const std::string op = read.text(object["operation"], where + ".operation");
        if (op == "REMOVE" || op == "1" || op == "remove") {
            return;
        }
        if (op != "ADD" && op != "0" && op != "add" && op != "APPEND" && op != "2" &&
            op != "MOVE" && op != "3") {
            read.fail(where + ".operation", "'" + op + "', expected ADD, REMOVE, APPEND or MOVE");
        }
    }
    for (const char* unsupported : {"meshes", "planes"}) {
        const YAML::Node list = object[unsupported];
        if (list && !(list.IsSequence() && list.size() == 0)) {
            read.fail(
                where + "." + unsupported,
                std::string(unsupported) + " are not supported (boxes, spheres and cylinders are)");
        }
    }
    if (object["header"] && object["header"].IsMap() && object["header"]["frame_id"]) {
        const std::string frame =
            read.text(object["header"]["frame_id"], where + ".header.frame_id");
        if (!frame.empty() &&
            std::find(scene.frames.begin(), scene.frames.end(), frame) == scene.frames.end()) {
            scene.frames.push_back(frame);
        }
    }
    const Transform object_pose =
        object["pose"] ? scene_pose(read, object["pose"], where + ".pose") : Transform();
    const YAML::Node primitives = object["primitives"];
    const YAML::Node poses = object["primitive_poses"];
    const size_t count =
        primitives.IsDefined() ? read.list(primitives, where + ".primitives").size() : 0;
    const size_t pose_count =
        poses.IsDefined() ? read.list(poses, where + ".primitive_poses").size() : 0;
    if (count != pose_count) {
        read.fail(where, std::to_string(count) + " primitives but " + std::to_string(pose_count) +
                             " primitive_poses");
    }
    for (size_t k = 0; k < count; k++) {
        const std::string at = where + ".primitives[" + std::to_string(k) + "]";
        const YAML::Node primitive = primitives[k];
        if (!primitive.IsMap()) {
            read.fail(at, "expected a map with type and dimensions");
        }
        const std::string type =
            read.text(read.required(primitive, "type", at + ".type"), at + ".type");
        const YAML::Node dims = read.required(primitive, "dimensions", at + ".dimensions");
        const Transform pose =
            object_pose *
            scene_pose(read, poses[k], where + ".primitive_poses[" + std::to_string(k) + "]");
        const std::string name = count == 1 ? id : id + "[" + std::to_string(k) + "]";
        if (type == "box" || type == "BOX" || type == "1") {
            read.vector(dims, at + ".dimensions", 3);
            BoxObstacle box;
            for (int a = 0; a < 3; a++) {
                box.half_sizes(a) =
                    positive(read, dims[a], at + ".dimensions[" + std::to_string(a) + "]") / 2;
            }
            box.center = pose.p;
            box.rotation = pose.R;
            box.name = name;
            scene.obstacles.boxes.push_back(box);
        } else if (type == "sphere" || type == "SPHERE" || type == "2") {
            read.vector(dims, at + ".dimensions", 1);
            SphereObstacle sphere;
            sphere.radius = positive(read, dims[0], at + ".dimensions[0]");
            sphere.center = pose.p;
            sphere.name = name;
            scene.obstacles.spheres.push_back(sphere);
        } else if (type == "cylinder" || type == "CYLINDER" || type == "3") {
            read.vector(dims, at + ".dimensions", 2);
            CylinderObstacle cylinder;
            cylinder.half_length = positive(read, dims[0], at + ".dimensions[0] (height)") / 2;
            cylinder.radius = positive(read, dims[1], at + ".dimensions[1] (radius)");
            cylinder.center = pose.p;
            cylinder.rotation = pose.R;
            cylinder.name = name;
            scene.obstacles.cylinders.push_back(cylinder);
        } else {
            read.fail(at + ".type",
                      "'" + type +
                          "' is not supported (box, sphere and cylinder are; MoveIt's "
                          "numbers 1, 2, 3)");
        }
        // Names must be unique: the allowed matrix and the reports name obstacles by them.
        if (!object_of.emplace(name, id).second) {
            read.fail(where, "two obstacles are named '" + name + "'");
        }
    }
}

/// A list of booleans (true / false, or 1 / 0).
std::vector<bool> boolean_row(const Reader& read, const YAML::Node& node, const std::string& field,
                              size_t size) {
    if (!node.IsSequence() || node.size() != size) {
        read.fail(field, "expected a list of " + std::to_string(size) + " booleans");
    }
    std::vector<bool> row(size);
    for (size_t k = 0; k < size; k++) {
        const std::string at = field + "[" + std::to_string(k) + "]";
        const std::string value = read.text(node[k], at);
        if (value == "true" || value == "True" || value == "1") {
            row[k] = true;
        } else if (value == "false" || value == "False" || value == "0") {
            row[k] = false;
        } else {
            read.fail(at, "'" + value + "', expected true or false");
        }
    }
    return row;
}

std::vector<std::string> name_list(const Reader& read, const YAML::Node& node,
                                   const std::string& field) {
    std::vector<std::string> names;
    for (size_t k = 0; k < read.list(node, field).size(); k++) {
        names.push_back(read.text(node[k], field + "[" + std::to_string(k) + "]"));
    }
    return names;
}

void read_allowed(const Reader& read, const YAML::Node& acm, PlanningScene& scene,
                  const std::map<std::string, std::string>& object_of) {
    const std::string field = "allowed_collision_matrix";
    if (!acm.IsMap()) {
        read.fail(field, "expected a map");
    }
    // An entry naming an object applies to each of its primitives.
    const auto expand = [&](const std::string& name) {
        std::vector<std::string> out;
        for (const auto& [obstacle, id] : object_of) {
            if (id == name) {
                out.push_back(obstacle);
            }
        }
        if (out.empty()) {
            out.push_back(name);
        }
        return out;
    };
    if (acm["entry_names"] || acm["entry_values"]) {
        const std::vector<std::string> names =
            name_list(read, read.required(acm, "entry_names", field + ".entry_names"),
                      field + ".entry_names");
        const YAML::Node values = read.required(acm, "entry_values", field + ".entry_values");
        if (!values.IsSequence() || values.size() != names.size()) {
            read.fail(field + ".entry_values",
                      "expected " + std::to_string(names.size()) + " rows (one per entry name)");
        }
        std::vector<std::vector<bool>> matrix;
        for (size_t r = 0; r < names.size(); r++) {
            matrix.push_back(boolean_row(
                read, values[r], field + ".entry_values[" + std::to_string(r) + "]", names.size()));
        }
        for (size_t r = 0; r < names.size(); r++) {
            for (size_t c = r + 1; c < names.size(); c++) {
                if (matrix[r][c] != matrix[c][r]) {
                    read.fail(field + ".entry_values",
                              "not symmetric: " + names[r] + " / " + names[c] + " is " +
                                  (matrix[r][c] ? "true" : "false") + " but " + names[c] + " / " +
                                  names[r] + " is " + (matrix[c][r] ? "true" : "false"));
                }
                if (matrix[r][c]) {
                    for (const std::string& a : expand(names[r])) {
                        for (const std::string& b : expand(names[c])) {
                            scene.allowed.allow(a, b);
                        }
                    }
                }
            }
        }
    }
    if (acm["default_entry_names"] || acm["default_entry_values"]) {
        const std::vector<std::string> names = name_list(
            read, read.required(acm, "default_entry_names", field + ".default_entry_names"),
            field + ".default_entry_names");
        const std::vector<bool> values = boolean_row(
            read, read.required(acm, "default_entry_values", field + ".default_entry_values"),
            field + ".default_entry_values", names.size());
        for (size_t k = 0; k < names.size(); k++) {
            if (values[k]) {
                for (const std::string& a : expand(names[k])) {
                    scene.allowed.allow_everything(a);
                }
            }
        }
    }
}

PlanningScene read_scene(const YAML::Node& root, const std::string& source) {
    const Reader read(source);
    if (!root.IsMap()) {
        throw RaptorError(source + ": expected a YAML map at the top level (a PlanningScene)");
    }
    PlanningScene scene;
    scene.file = source;
    if (root["name"]) {
        scene.name = read.text(root["name"], "name");
    }
    std::map<std::string, std::string> object_of;  // obstacle name -> object id
    if (root["world"]) {
        const YAML::Node world = read.section(root, "world", "world");
        if (world["collision_objects"]) {
            const YAML::Node objects =
                read.list(world["collision_objects"], "world.collision_objects");
            for (size_t k = 0; k < objects.size(); k++) {
                read_object(read, objects[k], "world.collision_objects[" + std::to_string(k) + "]",
                            scene, object_of);
            }
        }
    }
    for (int o = 0; o < scene.obstacles.size(); o++) {
        scene.object_ids.push_back(object_of.at(scene.obstacles.name(o)));
    }
    if (root["allowed_collision_matrix"]) {
        read_allowed(read, root["allowed_collision_matrix"], scene, object_of);
    }
    if (root["robot_state"]) {
        const YAML::Node state = read.section(root, "robot_state", "robot_state");
        if (state["joint_state"]) {
            const YAML::Node js = read.section(state, "joint_state", "robot_state.joint_state");
            if (js["name"] || js["position"]) {
                const std::vector<std::string> names =
                    name_list(read, read.required(js, "name", "robot_state.joint_state.name"),
                              "robot_state.joint_state.name");
                const YAML::Node positions =
                    read.required(js, "position", "robot_state.joint_state.position");
                // Names with an empty position list (MoveIt writes them for a state that only
                // names its joints) give no values.
                if (!(positions.IsSequence() && positions.size() == 0 && !names.empty())) {
                    const VecX q = read.vector(positions, "robot_state.joint_state.position",
                                               static_cast<int>(names.size()));
                    for (size_t j = 0; j < names.size(); j++) {
                        scene.robot_state[names[j]] = q(static_cast<int>(j));
                    }
                }
            }
        }
    }
    return scene;
}

}  // namespace

PlanningScene read_planning_scene(const std::string& path) {
    return read_scene(detail::load_yaml(nullptr, path, "planning scene file"), path);
}

PlanningScene parse_planning_scene(const std::string& text, const std::string& source) {
    return read_scene(detail::load_yaml(&text, source, "planning scene"), source);
}

}  // namespace RAPTOR
