#include "PlannerTask.h"

#include <algorithm>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>

#include "CollisionGeometry.h"
#include "DataPaths.h"
#include "Spatial.h"
#include "detail/YamlReader.h"

namespace RAPTOR {
namespace planner {

using detail::Reader;

VecX known_acceleration_limits(const std::string& urdf, const Model& model, std::string& source) {
    namespace fs = std::filesystem;
    const fs::path path(urdf);
    const std::string stem = path.stem().string();
    std::vector<fs::path> candidates = {path.parent_path() / (stem + "_planning.json")};
    if (stem.find('_') != std::string::npos) {
        candidates.push_back(path.parent_path() /
                             (stem.substr(0, stem.find('_')) + "_planning.json"));
    }
    source = candidates.front().string();
    for (const fs::path& file : candidates) {
        std::error_code error;
        if (!fs::is_regular_file(file, error)) {
            continue;
        }
        YAML::Node data;
        try {
            data = YAML::LoadFile(file.string());
        } catch (const YAML::Exception& e) {
            throw RaptorError(file.string() + ": not valid JSON: " + e.what());
        }
        const YAML::Node names = data["joint_names"];
        YAML::Node values;
        for (const char* section : {"user_guide_limits", "datasheet_limits"}) {
            if (data[section] && data[section]["acceleration"]) {
                values = data[section]["acceleration"];
            }
        }
        if (!names || !values || !names.IsSequence() || !values.IsSequence() ||
            names.size() != values.size()) {
            throw RaptorError(file.string() +
                              ": expected joint_names and an acceleration list of the same length");
        }
        const double inf = std::numeric_limits<double>::infinity();
        VecX limits = VecX::Constant(model.nv(), inf);
        for (size_t k = 0; k < names.size(); k++) {
            const std::string name = names[k].as<std::string>();
            for (int j = 0; j < model.nv(); j++) {
                if (model.joint_names()[j] == name) {
                    limits(j) = values[k].as<double>();
                }
            }
        }
        source = file.string();
        return (limits.array() < inf).any() ? limits : VecX();
    }
    return VecX();
}

std::vector<CollisionSphere> automatic_spheres(const Model& model, double radius, double spacing) {
    return segment_spheres(model, radius, spacing);
}

namespace {

PlannerTask read_task(const std::string& path, const std::string* text) {
    PlannerTask task;
    task.file = path;
    Reader read(path);
    YAML::Node root;
    try {
        root = text != nullptr ? YAML::Load(*text) : YAML::LoadFile(path);
    } catch (const YAML::BadFile&) {
        throw RaptorError(path + ": cannot open the task file");
    } catch (const YAML::Exception& e) {
        throw RaptorError(path + ": not valid YAML: " + e.what());
    }
    if (!root.IsMap()) {
        throw RaptorError(path + ": expected a YAML map at the top level");
    }

    const YAML::Node robot = read.required(root, "robot", "robot");
    const std::string urdf = read.text(read.required(robot, "urdf", "robot.urdf"), "robot.urdf");
    // Relative paths are relative to the task file; "ROBOTS/" is the project's Robots folder.
    const std::string robots_prefix = "ROBOTS/";
    if (urdf.rfind(robots_prefix, 0) == 0) {
        task.urdf = robots_directory() + "/" + urdf.substr(robots_prefix.size());
    } else if (std::filesystem::path(urdf).is_absolute()) {
        task.urdf = urdf;
    } else {
        task.urdf = (std::filesystem::path(path).parent_path() / urdf).string();
    }
    ModelOptions options;
    options.print_warnings = false;  // kept in task.warnings, printed by the planner
    if (const YAML::Node locked = read.section(robot, "locked_joints", "robot.locked_joints")) {
        for (const auto& entry : locked) {
            const std::string name = read.text(entry.first, "robot.locked_joints");
            options.locked_joints[name] = read.number(entry.second, "robot.locked_joints." + name);
        }
    }
    if (robot.IsMap() && robot["accept_inconsistent_inertia"]) {
        try {
            options.accept_inconsistent_inertia = robot["accept_inconsistent_inertia"].as<bool>();
        } catch (const YAML::Exception&) {
            read.fail("robot.accept_inconsistent_inertia", "expected true or false");
        }
    }
    if (robot.IsMap() && robot["inertia_tolerance"]) {
        options.inertia_tolerance =
            read.number(robot["inertia_tolerance"], "robot.inertia_tolerance");
    }
    try {
        task.model = std::make_shared<const Model>(Model::from_urdf(task.urdf, options));
    } catch (const RaptorError& e) {
        const std::string message = e.what();
        read.fail(message.find("locked_joints:") != std::string::npos ? "robot.locked_joints"
                                                                      : "robot.urdf",
                  message);
    }
    const Model& model = *task.model;
    task.warnings = model.warnings();
    const int n = model.nv();
    task.end_effector =
        read.text(read.required(robot, "end_effector", "robot.end_effector"), "robot.end_effector");
    try {
        model.frame_id(task.end_effector);
    } catch (const RaptorError&) {
        read.fail("robot.end_effector",
                  "unknown frame '" + task.end_effector + "' in " + task.urdf);
    }

    if (const YAML::Node t = read.section(root, "trajectory", "trajectory")) {
        if (t["type"]) {
            task.trajectory = read.text(t["type"], "trajectory.type");
            if (task.trajectory != "armour" && task.trajectory != "polynomial") {
                read.fail("trajectory.type",
                          "'" + task.trajectory + "', expected armour or polynomial");
            }
        }
        if (t["duration"] && t["duration"].IsScalar() && t["duration"].Scalar() == "free") {
            task.free_duration = true;
            if (task.trajectory != "polynomial") {
                read.fail("trajectory.duration",
                          "free needs type: polynomial (ARMOUR's cost is the distance to the "
                          "goal, not the time)");
            }
            if (t["duration_bounds"]) {
                const VecX bounds =
                    read.vector(t["duration_bounds"], "trajectory.duration_bounds", 2);
                if (!(bounds(0) > 0) || !(bounds(1) > bounds(0))) {
                    read.fail("trajectory.duration_bounds",
                              "expected [lo, hi] with 0 < lo < hi, got [" + to_string(bounds(0)) +
                                  ", " + to_string(bounds(1)) + "]");
                }
                task.duration_lower = bounds(0);
                task.duration_upper = bounds(1);
            }
            task.duration = std::clamp(1.0, task.duration_lower, task.duration_upper);
            if (t["duration_guess"]) {
                task.duration = read.number(t["duration_guess"], "trajectory.duration_guess");
                if (!(task.duration >= task.duration_lower &&
                      task.duration <= task.duration_upper)) {
                    read.fail("trajectory.duration_guess", "must lie within duration_bounds");
                }
            }
            if (t["effort_weight"]) {
                task.effort_weight = read.number(t["effort_weight"], "trajectory.effort_weight");
                if (!(task.effort_weight >= 0)) {
                    read.fail("trajectory.effort_weight", "must be >= 0");
                }
            }
        } else if (t["duration"]) {
            task.duration = read.number(t["duration"], "trajectory.duration");
            if (!(task.duration > 0)) {
                read.fail("trajectory.duration", "must be > 0 (or free)");
            }
        }
        for (const char* key : {"duration_bounds", "duration_guess", "effort_weight"}) {
            if (t[key] && !task.free_duration) {
                read.fail(std::string("trajectory.") + key, "needs duration: free");
            }
        }
        if (t["instances"]) {
            task.instances = read.integer(t["instances"], "trajectory.instances", 2, 100000);
        }
        if (t["degree"]) {
            // >= 5: start and goal states need 6 coefficients; <= 30: the basis lives on the
            // stack (Trajectories/README.md).
            task.degree = read.integer(t["degree"], "trajectory.degree", 5, 30);
        }
    }

    const YAML::Node start = read.required(root, "start", "start");
    if (!start.IsMap()) {
        read.fail("start", "expected a map (with q)");
    }
    task.q0 = read.vector(read.required(start, "q", "start.q"), "start.q", n);
    task.q_d0 = start["q_d"] ? read.vector(start["q_d"], "start.q_d", n) : VecX::Zero(n);
    task.q_dd0 = start["q_dd"] ? read.vector(start["q_dd"], "start.q_dd", n) : VecX::Zero(n);

    const YAML::Node goal = read.required(root, "goal", "goal");
    if (!goal.IsMap()) {
        read.fail("goal", "expected a map (with q or pose)");
    }
    if (goal["q"]) {
        task.goal_q = read.vector(goal["q"], "goal.q", n);
    } else if (goal["pose"]) {
        const YAML::Node pose = read.section(goal, "pose", "goal.pose");
        task.goal_position = Eigen::Vector3d(read.vector(
            read.required(pose, "position", "goal.pose.position"), "goal.pose.position", 3));
        if (pose["rpy"]) {
            task.goal_rotation = read.rotation(pose["rpy"], "goal.pose.rpy");
        }
        if (pose["position_tolerance"]) {
            task.position_tolerance =
                read.number(pose["position_tolerance"], "goal.pose.position_tolerance");
        }
        if (pose["rotation_tolerance"]) {
            task.rotation_tolerance =
                read.number(pose["rotation_tolerance"], "goal.pose.rotation_tolerance");
        }
    } else {
        read.fail("goal", "needs q (a configuration) or pose (position and optionally rpy)");
    }

    task.position_lower = model.position_lower();
    task.position_upper = model.position_upper();
    task.velocity_limit = model.velocity_limits();
    task.torque_limit = model.effort_limits();
    if (const YAML::Node limits = read.section(root, "limits", "limits")) {
        if (limits["position_lower"]) {
            task.position_lower =
                read.vector(limits["position_lower"], "limits.position_lower", n, true);
        }
        if (limits["position_upper"]) {
            task.position_upper =
                read.vector(limits["position_upper"], "limits.position_upper", n, true);
        }
        if (limits["velocity"]) {
            task.velocity_limit = read.vector(limits["velocity"], "limits.velocity", n);
        }
        if (limits["torque"]) {
            task.torque_limit = read.vector(limits["torque"], "limits.torque", n);
        }
        if (limits["acceleration"]) {
            const YAML::Node a = limits["acceleration"];
            if (a.IsScalar() && a.Scalar() == "none") {
                task.acceleration_source = "none (the task says so)";
            } else {
                task.acceleration_limit = read.vector(a, "limits.acceleration", n, true);
                task.acceleration_source = "the task file";
                for (int j = 0; j < n; j++) {
                    if (!(task.acceleration_limit(j) > 0)) {
                        read.fail("limits.acceleration[" + std::to_string(j) + "]",
                                  to_string(task.acceleration_limit(j)) + ", expected > 0");
                    }
                }
            }
        }
    }
    // A free duration rides the limits: without acceleration limits the fastest motion
    // accelerates far beyond what the motors give. Where the robot's are known (its planning
    // data beside the URDF), they apply unless the task says otherwise.
    if (task.free_duration && task.acceleration_source.empty()) {
        std::string source;
        task.acceleration_limit = known_acceleration_limits(task.urdf, model, source);
        if (task.acceleration_limit.size() > 0) {
            task.acceleration_source = source;
        } else {
            task.acceleration_source = "none known";
            task.warnings.push_back(
                "no acceleration limits are known for this robot (no " + source +
                "): the fastest motion is bounded by the velocity and torque limits alone; give "
                "limits.acceleration");
        }
    }
    for (int j = 0; j < n; j++) {
        if (task.position_lower(j) > task.position_upper(j)) {
            read.fail("limits",
                      "joint " + model.joint_names()[j] + " has lower position limit above upper");
        }
        if (!(task.velocity_limit(j) > 0) || !(task.torque_limit(j) > 0)) {
            read.fail("limits",
                      "joint " + model.joint_names()[j] + " needs velocity and torque limits > 0");
        }
    }

    if (root["obstacles"]) {
        const YAML::Node obstacles = root["obstacles"];
        if (!obstacles.IsSequence()) {
            read.fail("obstacles", "expected a list");
        }
        for (size_t k = 0; k < obstacles.size(); k++) {
            const std::string field = "obstacles[" + std::to_string(k) + "]";
            const YAML::Node o = obstacles[k];
            if (!o.IsMap()) {
                read.fail(field, "expected a map with box, sphere or cylinder");
            }
            const std::string name =
                o["name"] ? read.text(o["name"], field + ".name") : "obstacle_" + std::to_string(k);
            if (o["box"]) {
                BoxObstacle box;
                box.name = name;
                box.center = read.vector(read.required(o["box"], "center", field + ".box.center"),
                                         field + ".box.center", 3);
                box.half_sizes =
                    read.vector(read.required(o["box"], "half_sizes", field + ".box.half_sizes"),
                                field + ".box.half_sizes", 3);
                if (read.section(o, "box", field + ".box")["rpy"]) {
                    box.rotation = read.rotation(o["box"]["rpy"], field + ".box.rpy");
                }
                if (!(box.half_sizes.minCoeff() > 0)) {
                    read.fail(field + ".box.half_sizes", "must be > 0");
                }
                task.boxes.push_back(box);
            } else if (o["sphere"]) {
                SphereObstacle s;
                s.name = name;
                s.center =
                    read.vector(read.required(o["sphere"], "center", field + ".sphere.center"),
                                field + ".sphere.center", 3);
                s.radius =
                    read.number(read.required(o["sphere"], "radius", field + ".sphere.radius"),
                                field + ".sphere.radius");
                if (!(s.radius > 0)) {
                    read.fail(field + ".sphere.radius", "must be > 0");
                }
                task.sphere_obstacles.push_back(s);
            } else if (o["cylinder"]) {
                CylinderObstacle c;
                c.name = name;
                const std::string at = field + ".cylinder";
                c.center = read.vector(read.required(o["cylinder"], "center", at + ".center"),
                                       at + ".center", 3);
                c.radius = read.number(read.required(o["cylinder"], "radius", at + ".radius"),
                                       at + ".radius");
                const double length = read.number(
                    read.required(o["cylinder"], "length", at + ".length"), at + ".length");
                c.half_length = length / 2;
                if (read.section(o, "cylinder", at)["rpy"]) {
                    c.rotation = read.rotation(o["cylinder"]["rpy"], at + ".rpy");
                }
                if (!(c.radius > 0)) {
                    read.fail(at + ".radius", "must be > 0");
                }
                if (!(length > 0)) {
                    read.fail(at + ".length", "must be > 0");
                }
                task.cylinders.push_back(c);
            } else {
                read.fail(field, "needs box, sphere or cylinder");
            }
        }
    }

    double radius = 0.06, spacing = 0.08;
    if (root["collision_spheres"]) {
        const YAML::Node cs = root["collision_spheres"];
        const bool from_urdf =
            (cs.IsScalar() && cs.Scalar() == "from_urdf") || (cs.IsMap() && cs["from_urdf"]);
        if (from_urdf) {
            SphereCoverSettings settings;
            const YAML::Node options_node = cs.IsMap() ? cs["from_urdf"] : YAML::Node();
            if (options_node && !options_node.IsNull() && !options_node.IsMap()) {
                read.fail("collision_spheres.from_urdf",
                          "expected a map {max_excess, max_spheres, package_dirs}");
            }
            if (options_node && options_node.IsMap()) {
                if (options_node["max_excess"]) {
                    settings.max_excess = read.number(options_node["max_excess"],
                                                      "collision_spheres.from_urdf.max_excess");
                    if (!(settings.max_excess > 0)) {
                        read.fail("collision_spheres.from_urdf.max_excess", "must be > 0");
                    }
                }
                if (options_node["max_spheres"]) {
                    settings.max_spheres_per_shape =
                        read.integer(options_node["max_spheres"],
                                     "collision_spheres.from_urdf.max_spheres", 1, 100000);
                }
                if (const YAML::Node dirs = options_node["package_dirs"]) {
                    if (!dirs.IsSequence()) {
                        read.fail("collision_spheres.from_urdf.package_dirs",
                                  "expected a list of folders");
                    }
                    for (size_t k = 0; k < dirs.size(); k++) {
                        const std::string dir =
                            read.text(dirs[k], "collision_spheres.from_urdf.package_dirs[" +
                                                   std::to_string(k) + "]");
                        // Relative folders are relative to the task file.
                        settings.package_dirs.push_back(
                            std::filesystem::path(dir).is_absolute()
                                ? dir
                                : (std::filesystem::path(path).parent_path() / dir).string());
                    }
                }
            }
            settings.fallback_radius = radius;
            settings.fallback_spacing = spacing;
            settings.print_warnings = false;
            const SphereCover cover = collision_spheres_from_urdf(model, settings);
            task.spheres = cover.spheres;
            task.warnings.insert(task.warnings.end(), cover.warnings.begin(), cover.warnings.end());
            if (task.spheres.empty()) {
                read.fail("collision_spheres", "from_urdf: " + task.urdf +
                                                   " has no <collision> element on a moving "
                                                   "link");
            }
        } else if (cs.IsMap()) {
            if (cs["radius"]) {
                radius = read.number(cs["radius"], "collision_spheres.radius");
            }
            if (cs["spacing"]) {
                spacing = read.number(cs["spacing"], "collision_spheres.spacing");
            }
        } else if (cs.IsSequence()) {
            for (size_t k = 0; k < cs.size(); k++) {
                const std::string field = "collision_spheres[" + std::to_string(k) + "]";
                CollisionSphere s;
                s.frame =
                    read.text(read.required(cs[k], "frame", field + ".frame"), field + ".frame");
                try {
                    model.frame_id(s.frame);
                } catch (const RaptorError&) {
                    read.fail(field + ".frame", "unknown frame '" + s.frame + "' in " + task.urdf);
                }
                s.center = cs[k]["center"] ? read.vector(cs[k]["center"], field + ".center", 3)
                                           : VecX::Zero(3);
                s.radius = read.number(read.required(cs[k], "radius", field + ".radius"),
                                       field + ".radius");
                s.name = s.frame + "#" + std::to_string(k);
                if (!(s.radius > 0)) {
                    read.fail(field + ".radius", "must be > 0");
                }
                task.spheres.push_back(s);
            }
        } else {
            read.fail("collision_spheres",
                      "expected {radius, spacing}, a list of spheres or from_urdf");
        }
    }
    if (!(radius > 0) || !(spacing >= 1e-3)) {
        read.fail("collision_spheres", "radius must be > 0 and spacing >= 0.001 m");
    }
    if (task.spheres.empty()) {
        task.spheres = automatic_spheres(model, radius, spacing);
    }
    if (root["safety_margin"]) {
        task.safety_margin = read.number(root["safety_margin"], "safety_margin");
        if (task.safety_margin < 0) {
            read.fail("safety_margin", "must be >= 0");
        }
    }
    if (root["output"]) {
        task.output = read.text(root["output"], "output");
    }
    return task;
}

}  // namespace

namespace {

PlannerTask load(const std::string& path, const std::string* text) {
    // Every check above names its field; what yaml-cpp itself throws past them (a conversion,
    // an access it refuses) is still a RaptorError naming the file and the place.
    try {
        return read_task(path, text);
    } catch (const YAML::Exception& e) {
        throw RaptorError(path + ": line " + std::to_string(e.mark.line + 1) + ", column " +
                          std::to_string(e.mark.column + 1) + ": " + e.msg);
    }
}

}  // namespace

PlannerTask load_task(const std::string& path) {
    return load(path, nullptr);
}

PlannerTask load_task_text(const std::string& text, const std::string& path) {
    return load(path, &text);
}

}  // namespace planner
}  // namespace RAPTOR
