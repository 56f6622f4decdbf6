#ifndef RAPTOR_PLANNER_TASK_H
#define RAPTOR_PLANNER_TASK_H

// A planning task for any URDF arm, read from a YAML file (see README.md for the format).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "CollisionAvoidance.h"
#include "Model.h"

namespace RAPTOR {
namespace planner {

struct PlannerTask {
    std::string file;  // the task file, for messages
    std::string urdf;  // resolved path
    std::shared_ptr<const Model> model;
    std::string end_effector;

    std::string trajectory = "armour";  // "armour" or "polynomial"
    double duration = 1.0;              // with free_duration: the initial guess of T
    /// trajectory.duration: free (polynomial only): T is a decision variable in
    /// [duration_lower, duration_upper] and the cost is T + effort_weight * integral |tau|^2 dt.
    bool free_duration = false;
    double duration_lower = 0.1, duration_upper = 10.0, effort_weight = 0.0;
    int instances = 16;
    int degree = 7;

    VecX q0, q_d0, q_dd0;
    std::optional<VecX> goal_q;
    std::optional<Eigen::Vector3d> goal_position;
    std::optional<Eigen::Matrix3d> goal_rotation;
    double position_tolerance = 1e-3, rotation_tolerance = 1e-2;

    VecX position_lower, position_upper, velocity_limit, torque_limit;
    /// limits.acceleration (symmetric; +inf: that joint unbounded): empty for none. With a free
    /// duration it defaults to the robot's known limits (known_acceleration_limits); a fixed
    /// duration gets them only from the task file. acceleration_source says where they came
    /// from ("the task file", the data file's path, "none known", "none (the task says so)").
    VecX acceleration_limit;
    std::string acceleration_source;
    std::vector<BoxObstacle> boxes;
    std::vector<SphereObstacle> sphere_obstacles;
    std::vector<CylinderObstacle> cylinders;
    std::vector<CollisionSphere> spheres;
    double safety_margin = 0.02;
    std::string output = ".";
    /// What loading the robot and its collision spheres warned about (urdf_planner prints them).
    std::vector<std::string> warnings;
};

/// Reads and checks a task file: every problem raises RaptorError "<file>: <field>: <reason>"
/// (missing field, wrong number of values, unknown frame, a URDF that does not load, ...).
PlannerTask load_task(const std::string& path);
/// The same from YAML (or JSON) text; `path` names it in messages and relative paths (the URDF,
/// package folders) are relative to its folder (the working directory for a bare name).
PlannerTask load_task_text(const std::string& text, const std::string& path);

/// The acceleration limits (dim nv, +inf where unknown) of a robot whose planning data lie beside
/// its URDF, `<stem>_planning.json` or, for a variant, `<first word of stem>_planning.json`
/// (Robots/kinova-gen3/gen3_planning.json, Robots/franka-panda/panda_planning.json): its
/// joint_names and the acceleration list of user_guide_limits or datasheet_limits, matched to
/// the model's DOFs by name. Empty when there is no such file or it names none of the DOFs;
/// source: the file read (or the first one looked for).
VecX known_acceleration_limits(const std::string& urdf, const Model& model, std::string& source);

/// Spheres along each body's segments: from the body's frame origin to each child joint and to
/// each frame welded to it, at most `spacing` apart, all of `radius`; a body with no segment gets
/// one sphere at its origin.
std::vector<CollisionSphere> automatic_spheres(const Model& model, double radius, double spacing);

}  // namespace planner
}  // namespace RAPTOR

#endif
