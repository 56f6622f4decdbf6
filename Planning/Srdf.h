#ifndef RAPTOR_SRDF_H
#define RAPTOR_SRDF_H

#include <map>
#include <string>
#include <vector>

#include "AllowedCollisions.h"
#include "Model.h"

namespace RAPTOR {

/// What RAPTOR reads from an SRDF (MoveIt's semantic robot description, beside the URDF): the
/// link pairs whose collisions are never checked (<disable_collisions link1 link2 reason>),
/// the named group states and the planning groups' chains.
struct Srdf {
    std::string file;
    std::string robot_name;
    /// The <disable_collisions> pairs (CollisionSettings::allowed for self-collision rows).
    AllowedCollisions disabled_collisions;
    /// <group_state name group>: joint -> value, by "group/name".
    std::map<std::string, std::map<std::string, double>> group_states;
    /// <group><chain base_link tip_link/>: (base, tip) by group name.
    std::map<std::string, std::pair<std::string, std::string>> chains;

    /// Throws a RaptorError naming the file and the link when a <disable_collisions> link is not
    /// a link (frame) of the model: an SRDF written for another robot.
    void check_links(const Model& model) const;
};

/// Reads an SRDF file. A file that does not open or parse, a root that is not <robot>, a
/// <disable_collisions> without link1 or link2, or a <group_state> joint value that is not a
/// finite number is a RaptorError naming the file, the line and the element.
Srdf read_srdf(const std::string& path);
/// The same from text; `source` names it in messages.
Srdf parse_srdf(const std::string& text, const std::string& source = "<string>");

}  // namespace RAPTOR

#endif
