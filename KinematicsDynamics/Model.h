#ifndef RAPTOR_MODEL_H
#define RAPTOR_MODEL_H

#include <Eigen/Dense>
#include <map>
#include <string>
#include <vector>

#include "Spatial.h"
#include "Utils.h"

namespace RAPTOR {

/// The joint types that carry a degree of freedom. Fixed joints are merged away at load time;
/// floating and planar joints are rejected.
enum class JointType { Revolute, Continuous, Prismatic };

const char* to_string(JointType type);

/// A named frame rigidly attached to a body: every URDF link becomes one, including the links
/// that fixed joints merged into their parent (end effector, camera frames).
struct Frame {
    std::string name;
    /// Index of the moving body that carries the frame (0 <= body < nb); -1 for the fixed base.
    /// Equal to its joint's index in q when the model has no mimic joints.
    int body = -1;
    /// Pose of the frame in that body's joint frame (or in the base frame when body == -1).
    Transform placement;
};

/// How Model::from_urdf reads a file (the one-argument call uses the defaults).
struct ModelOptions {
    /// Movable joints welded at a value (rad or m), like fixed joints: the body's inertia is
    /// merged into its parent, its frames are kept, it is no longer a degree of freedom
    /// ({"panda_finger_joint1": 0.04} plans the arm alone). Locking a joint also locks every
    /// joint that mimics it (q = multiplier * value + offset, through chains of mimics). An
    /// unknown or fixed joint, a non-finite value or one outside the joint's limits is a
    /// RaptorError naming the joint and the file.
    std::map<std::string, double> locked_joints;
    /// Accept inertias that are physically inconsistent by at most inertia_tolerance (a
    /// principal moment above the sum of the other two, or below zero, by up to that fraction of
    /// the largest moment), with a warning naming the link (printed on stderr and kept in
    /// Model::warnings()), instead of refusing them. KDL and Pinocchio accept such files; strict
    /// is the default. Negative masses and larger violations are refused either way.
    bool accept_inconsistent_inertia = false;
    double inertia_tolerance = 0.1;
    /// Print each warning on stderr as well (they are always kept in Model::warnings()).
    bool print_warnings = true;
};

/// A <collision> element of the URDF, on the frame of its link (Model::frames()).
struct CollisionShape {
    enum class Type { Sphere, Box, Cylinder, Mesh };
    Type type = Type::Sphere;
    int frame = 0;     // index into Model::frames()
    Transform origin;  // the element's <origin> in the link frame
    /// Sphere: (radius, 0, 0); Box: the full sizes (x, y, z); Cylinder: (radius, length, 0),
    /// its axis along the origin's z; Mesh: the <mesh scale> (1, 1, 1 when absent).
    Eigen::Vector3d size = Eigen::Vector3d::Zero();
    std::string mesh_uri;  // Mesh only: the filename attribute as written
};

/// An immutable kinematic-tree description of a robot arm, read from a URDF.
///
/// Bodies: body b (0 <= b < nb) is moved by the b-th movable joint in depth-first tree order
/// (siblings in name order), so parents()[b] < b; it is the joint's child link plus every link
/// welded to it by fixed (or locked) joints. The frame of body b is its child link's frame; at
/// zero joint value it sits at joint_placements()[b] in the frame of body parents()[b] (or of
/// the base when the parent is -1), and the joint moves it by a rotation about, or a translation
/// along, joint_axes()[b] (a unit vector in body b's frame).
///
/// Degrees of freedom: q, v, a have dim nv == nq. Every movable joint without <mimic> is one
/// DOF (in body order); a <mimic joint="J" multiplier="k" offset="c"/> joint is not: its body
/// moves by q_body(b) = body_multipliers()(b) * q(body_dofs()[b]) + body_offsets()(b) (chains
/// of mimics composed), and every algorithm accounts for the coupling exactly. Without mimic
/// joints nb == nv and body b is DOF b.
class Model {
  public:
    /// Reads a URDF. Throws RaptorError naming the file and the reason when the file is
    /// missing, is not valid URDF, is not a single tree, has an unsupported joint type or
    /// holds physically impossible values (negative mass, inertia that is not positive
    /// semi-definite or breaks the triangle inequality, lower limit above upper, NaN).
    static Model from_urdf(const std::string& path);
    /// ... with locked joints and the inertia check's leniency (ModelOptions). A movable joint
    /// with a <mimic> tag follows its master (see the class comment); a mimic of an unknown or
    /// fixed joint, a mimic loop or a non-finite multiplier is refused naming the joints. On a
    /// fixed joint the tag means nothing and is ignored with a warning.
    static Model from_urdf(const std::string& path, const ModelOptions& options);

    int nq() const { return nv_; }
    int nv() const { return nv_; }
    /// Number of moving bodies: one per movable joint, mimic joints included (nb >= nv).
    int nb() const { return static_cast<int>(parents_.size()); }
    bool has_mimic_joints() const { return nb() != nv_; }
    const std::string& name() const { return name_; }
    /// The file the model was read from.
    const std::string& source() const { return source_; }

    /// dim nv: the names of the joints that are degrees of freedom, in tree order.
    const std::vector<std::string>& joint_names() const { return joint_names_; }
    /// dim nb: the URDF joint that moves each body (mimic joints included).
    const std::vector<std::string>& body_joint_names() const { return body_joint_names_; }
    /// dim nb: the URDF child link of each body's joint.
    const std::vector<std::string>& body_names() const { return body_names_; }
    /// dim nb: parent body index, -1 for bodies attached to the base.
    const std::vector<int>& parents() const { return parents_; }
    /// dim nb: pose of body b's frame (at zero joint value) in its parent body's frame.
    const std::vector<Transform>& joint_placements() const { return joint_placements_; }
    /// dim nb: unit joint axis in the body's own frame.
    const std::vector<Eigen::Vector3d>& joint_axes() const { return joint_axes_; }
    /// dim nb.
    const std::vector<JointType>& joint_types() const { return joint_types_; }
    /// dim nb: inertia of body b expressed in its frame (fixed children lumped in).
    const std::vector<RigidBodyInertia>& inertias() const { return inertias_; }
    /// dim nb: the DOF (index into q) that moves body b, its multiplier and offset:
    /// q_body(b) = body_multipliers()(b) * q(body_dofs()[b]) + body_offsets()(b) (1 and 0 for
    /// a joint that is a DOF itself).
    const std::vector<int>& body_dofs() const { return body_dofs_; }
    const VecX& body_multipliers() const { return body_multipliers_; }
    const VecX& body_offsets() const { return body_offsets_; }
    /// dim nv: the body moved by DOF i's own joint.
    const std::vector<int>& dof_bodies() const { return dof_bodies_; }
    /// The DOFs whose positions, rates or accelerations can change tau(dof): those with a body
    /// on the root-to-leaf branch (ancestor, descendant or itself) of one of dof's bodies, in
    /// increasing order.
    std::vector<int> coupled_dofs(int dof) const;
    /// Inertia of the fixed base (root link and links welded to it); it does not move.
    const RigidBodyInertia& base_inertia() const { return base_inertia_; }

    /// dim nv: position limits (rad or m); -inf / +inf for continuous joints. A DOF's limits
    /// are narrowed to keep its mimic joints inside theirs (with a warning when that changes
    /// them).
    const VecX& position_lower() const { return position_lower_; }
    const VecX& position_upper() const { return position_upper_; }
    /// dim nv: URDF <limit velocity> (narrowed like positions: |k| v within each mimic's limit)
    /// and <limit effort> of the DOF's own joint; +inf where the URDF gives none. A mimic's
    /// effort limit is not used: the DOF's limit bounds its generalized force tau.
    const VecX& velocity_limits() const { return velocity_limits_; }
    const VecX& effort_limits() const { return effort_limits_; }
    /// dim nv: viscous damping d (tau += d * v) and Coulomb friction f (tau += f * sign(v)).
    /// A mimic joint's own damping d_m and friction f_m are folded into its DOF exactly, as
    /// k^2 d_m and |k| f_m.
    const VecX& damping() const { return damping_; }
    const VecX& friction() const { return friction_; }
    /// dim nv: rotor inertia added to the diagonal of M (tau += Ia * a); zero from a URDF.
    const VecX& armature() const { return armature_; }
    /// Gravity acceleration in the base frame, (0, 0, -9.81) by default.
    const Eigen::Vector3d& gravity() const { return gravity_; }

    /// Every link of the URDF as a frame, in tree order.
    const std::vector<Frame>& frames() const { return frames_; }
    /// Index into frames(); throws RaptorError naming the frame and the model when unknown.
    int frame_id(const std::string& frame_name) const;
    const Frame& frame(const std::string& frame_name) const {
        return frames_[frame_id(frame_name)];
    }
    /// Index into q of a joint that is a DOF, by name; throws RaptorError when unknown (or a
    /// mimic joint, naming the joint it follows).
    int joint_id(const std::string& joint_name) const;
    /// Index of the body moved by a movable joint (mimics included); throws when unknown.
    int body_id(const std::string& joint_name) const;

    /// The URDF's <collision> elements, link by link in tree order (Constraints'
    /// collision_spheres_from_urdf covers them with spheres).
    const std::vector<CollisionShape>& collision_shapes() const { return collision_shapes_; }
    /// The joints welded at load (ModelOptions::locked_joints and the mimics they locked), with
    /// their values.
    const std::map<std::string, double>& locked_joints() const { return locked_joints_; }
    /// The URDF's fixed joints (type="fixed"), in the order of the tree walk.
    const std::vector<std::string>& fixed_joint_names() const { return fixed_joint_names_; }
    /// What the load accepted but a user should know (an ignored mimic tag on a fixed joint, an
    /// inconsistent inertia accepted by ModelOptions); each was also printed on stderr.
    const std::vector<std::string>& warnings() const { return warnings_; }

    /// Total mass of all bodies, the base included.
    double total_mass() const;

    /// Where body `body` (0 <= body < nb, -1 for the base) reaches, in its joint's frame: the
    /// origins of its child joints and of the frames welded to it, in that order (the body's
    /// segments run from its origin to each; the viewer's capsules and the planner's automatic
    /// collision spheres follow them).
    std::vector<Eigen::Vector3d> segment_ends(int body) const;

    /// A copy with the given armature (dim nv, each >= 0).
    Model with_armature(const VecX& armature) const;
    /// A copy with another gravity vector.
    Model with_gravity(const Eigen::Vector3d& gravity) const;

    /// A human-readable table of joints, limits, masses and frames.
    std::string summary() const;

  private:
    Model() = default;

    std::string name_;
    std::string source_;
    int nv_ = 0;
    std::vector<std::string> joint_names_;
    std::vector<std::string> body_joint_names_;
    std::vector<std::string> body_names_;
    std::vector<int> parents_;
    std::vector<Transform> joint_placements_;
    std::vector<Eigen::Vector3d> joint_axes_;
    std::vector<JointType> joint_types_;
    std::vector<RigidBodyInertia> inertias_;
    std::vector<int> body_dofs_, dof_bodies_;
    VecX body_multipliers_, body_offsets_;
    RigidBodyInertia base_inertia_;
    VecX position_lower_, position_upper_, velocity_limits_, effort_limits_;
    VecX damping_, friction_, armature_;
    Eigen::Vector3d gravity_ = Eigen::Vector3d(0.0, 0.0, -9.81);
    std::vector<Frame> frames_;
    std::vector<CollisionShape> collision_shapes_;
    std::map<std::string, double> locked_joints_;
    std::vector<std::string> fixed_joint_names_;
    std::vector<std::string> warnings_;

    friend class ModelBuilder;
};

}  // namespace RAPTOR

#endif
