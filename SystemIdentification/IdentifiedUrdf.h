#ifndef RAPTOR_IDENTIFIED_URDF_H
#define RAPTOR_IDENTIFIED_URDF_H

#include <map>
#include <string>

#include "Spatial.h"
#include "Utils.h"

namespace RAPTOR {

/// What identification changes in a robot description.
struct IdentifiedChanges {
    /// A payload to weld to payload_parent (a link name) with payload's inertia expressed in
    /// that link's frame; none when payload_parent is empty. Written as a new link payload_name
    /// on a fixed joint payload_name + "_joint" at the parent's origin.
    std::string payload_parent;
    std::string payload_name = "identified_payload";
    RigidBodyInertia payload;
    /// Joint name -> new viscous friction (URDF dynamics damping), Coulomb friction (friction).
    std::map<std::string, double> damping;
    std::map<std::string, double> friction;
};

/// The URDF text of urdf_path with the changes: the payload link and joint added, each named
/// joint's <dynamics> set (created when missing). Armature and torque offsets have no URDF
/// element: Model::with_armature carries the armature. RaptorError naming the file and the
/// link or joint when one does not exist, the payload's name is taken, or the file is not XML.
std::string identified_urdf(const std::string& urdf_path, const IdentifiedChanges& changes);
/// identified_urdf written to out_path.
void write_identified_urdf(const std::string& urdf_path, const IdentifiedChanges& changes,
                           const std::string& out_path);

}  // namespace RAPTOR

#endif
