#ifndef RAPTOR_PLANNING_SCENE_H
#define RAPTOR_PLANNING_SCENE_H

#include <map>
#include <string>
#include <vector>

#include "AllowedCollisions.h"
#include "SignedDistance.h"

namespace RAPTOR {

/// A MoveIt planning scene (a moveit_msgs/PlanningScene written as YAML, as MoveIt and
/// MotionBenchMaker save them): the world's collision objects as obstacles, and the allowed
/// collision matrix.
///
/// Read: world.collision_objects[] with `id`, `primitives[]` (`type` box | sphere | cylinder,
/// or MoveIt's numbers 1 | 2 | 3; `dimensions`: box [x, y, z] full side lengths, sphere
/// [radius], cylinder [height, radius] with its axis along the object's z) and
/// `primitive_poses[]` (`position` [x, y, z], `orientation` [x, y, z, w]; either may also be a
/// map with those keys), composed with the object's own `pose` when it has one (MoveIt's newer
/// format; absent: the identity). An object whose `operation` is REMOVE (or 1) is skipped.
/// Poses are taken in the robot's base frame (the frame MotionBenchMaker writes them in);
/// `header.frame_id` is kept in `frames` for the caller to check.
/// allowed_collision_matrix: `entry_names`, `entry_values` (a square matrix of booleans, true =
/// never checked) and `default_entry_names` / `default_entry_values` (a name never checked
/// against anything). An entry that names an object applies to all its primitives.
///
/// Refused with a RaptorError naming the file, the object (index and id) and the value: YAML that
/// does not parse, a missing or wrongly typed field, an unknown primitive type (cone, or
/// anything else), meshes or planes (not supported: the message says so), a dimension that is
/// not positive and finite, a pose that is not finite or a quaternion whose norm is not 1 (to
/// 1e-3; it is then normalized), primitives and poses of different counts, a non-square or
/// non-symmetric matrix.
struct PlanningScene {
    std::string name;  // the scene's `name`, possibly empty
    std::string file;  // what it was read from ("<string>" for parse_planning_scene)
    /// One obstacle per primitive. A single-primitive object keeps the object's id as its name;
    /// an object with several primitives names them "<id>[k]".
    Obstacles obstacles;
    /// The object id of each obstacle, by Obstacles index (boxes, spheres, cylinders).
    std::vector<std::string> object_ids;
    /// The pairs the allowed collision matrix never checks (object ids expanded to their
    /// primitives' obstacle names).
    AllowedCollisions allowed;
    /// The frames the objects' headers name (empty when none does).
    std::vector<std::string> frames;
    /// robot_state.joint_state, when the scene has one: name -> position.
    std::map<std::string, double> robot_state;
};

/// Reads a scene file (see PlanningScene).
PlanningScene read_planning_scene(const std::string& path);
/// The same from text; `source` names it in messages.
PlanningScene parse_planning_scene(const std::string& text, const std::string& source = "<string>");

}  // namespace RAPTOR

#endif
