#ifndef RAPTOR_DETAIL_MODEL_BUILDER_H
#define RAPTOR_DETAIL_MODEL_BUILDER_H

// Model::from_urdf's builder, shared by the files that each do one part of the work (not
// installed: it needs urdfdom's headers):
//   ModelFromUrdf.cpp    reading the file: UTF-8, the joint graph, urdfdom, the walk's order
//   ModelValidation.cpp  the values urdfdom accepts but RAPTOR refuses (masses, inertias,
//                        limits, axes, joint types, mimic tags, one tree)
//   JointLocking.cpp     ModelOptions::locked_joints: values, mimics of locked joints, welds
//   ModelFrames.cpp      the tree walk: bodies, lumped inertias, frames, collision shapes
//   MimicMapping.cpp     bodies to degrees of freedom: mimic chains, limits, damping, friction

#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "Model.h"

namespace RAPTOR {
namespace detail {

constexpr double kInf = std::numeric_limits<double>::infinity();

inline Transform to_transform(const urdf::Pose& pose) {
    const Eigen::Quaterniond q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
    return Transform(q.normalized().toRotationMatrix(),
                     Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z));
}

inline bool finite_pose(const urdf::Pose& pose) {
    return std::isfinite(pose.position.x) && std::isfinite(pose.position.y) &&
           std::isfinite(pose.position.z) && std::isfinite(pose.rotation.x) &&
           std::isfinite(pose.rotation.y) && std::isfinite(pose.rotation.z) &&
           std::isfinite(pose.rotation.w);
}

/// Owns a urdfdom model and frees it. urdfdom's links hold their children by shared_ptr, so a
/// link that is the child of two joints (a kinematic loop, refused below) closes a cycle that
/// would never be freed (found by LeakSanitizer on tests/data/kinematic_loop.urdf): the links'
/// child and parent-joint pointers are cleared first.
class UrdfModel {
  public:
    UrdfModel() = default;
    UrdfModel(const UrdfModel&) = delete;
    UrdfModel& operator=(const UrdfModel&) = delete;
    ~UrdfModel() {
        if (model) {
            for (auto& [name, link] : model->links_) {
                if (link) {
                    link->child_links.clear();
                    link->child_joints.clear();
                    link->parent_joint.reset();
                }
            }
        }
    }
    urdf::ModelInterface* operator->() const { return model.get(); }
    urdf::ModelInterface& operator*() const { return *model; }

    urdf::ModelInterfaceSharedPtr model;
};

}  // namespace detail

/// Walks the urdfdom tree, validates it and fills a Model (Model::from_urdf).
class ModelBuilder {
  public:
    ModelBuilder(const std::string& path, const ModelOptions& options)
        : path_(path), options_(options) {}

    Model build();

  private:
    using UrdfModel = detail::UrdfModel;

    [[noreturn]] void fail(const std::string& reason) const {
        throw RaptorError(path_ + ": " + reason);
    }

    void warn(const std::string& message) {
        model_.warnings_.push_back(message);
        if (options_.print_warnings) {
            std::cerr << "RAPTOR warning: " << path_ << ": " << message << "\n";
        }
    }

    /// Every movable joint's <mimic> names a movable joint, with finite numbers, and following
    /// the masters never comes back (a mimic of a mimic is fine, a loop is not).
    void check_mimics(const urdf::ModelInterface& urdf) const;

    /// The values of the locked joints: the options' (checked), then the mimics of locked
    /// joints, through chains (a mimic of a mimic), until nothing changes.
    void resolve_locks(const urdf::ModelInterface& urdf);

    void check_lock_value(const urdf::Joint& joint, double value, const std::string& where) const;

    /// The pose a locked joint welds its child at: the joint's motion by `value` after its
    /// origin.
    static Transform locked_motion(const urdf::Joint& joint, double value);

    /// The link's <collision> elements, on frame `frame`.
    void add_collisions(const urdf::Link& link, int frame);

    void parse(UrdfModel& urdf);

    /// URDF is UTF-8 text. TinyXML (ours below and urdfdom's) trusts the length that a UTF-8 lead
    /// byte announces and reads past the end of the text when the sequence is cut short (found
    /// by fuzz_urdf under ASan: a heap-buffer-overflow in TiXmlBase::ReadName), so malformed
    /// bytes, and NUL, which XML does not allow, are refused before any parser sees them.
    void check_utf8(const std::string& text) const;

    /// Before urdfdom sees the file: the joints must form a tree of links. urdfdom builds the
    /// links' shared_ptr parent/child graph before it checks for a root, so a loop of joints
    /// (found by fuzzing: a joint whose child is an ancestor) leaks inside urdfdom when it then
    /// fails. XML errors are left to urdfdom, which reports them.
    void check_joint_graph(const std::string& text) const;

    /// urdfdom lets a link be the child of two joints (the last one wins), which hides a
    /// kinematic loop; it also tolerates joints naming links that are never reached.
    void check_single_tree(const urdf::ModelInterface& urdf) const;

    void check_inertial(const urdf::Link& link);

    void check_joint(const urdf::Joint& joint);

    /// Adds a link's frame and inertia to body `body` (-1: base), where X_body_link is the pose
    /// of the link frame in that body's joint frame, then recurses into the link's children.
    void add_link(const urdf::ModelInterface& urdf, const urdf::Link& link, int body,
                  const Transform& X_body_link);

    static VecX to_vec(const std::vector<double>& v);

    /// Body b's DOF, multiplier and offset, following its chain of masters (a mimic of a
    /// mimic composes: k2 (k1 q + c1) + c2). Masters are movable and unlocked here: a locked
    /// master locked its mimics (resolve_locks), loops were refused (check_mimics).
    void resolve_body(int b, const std::map<std::string, int>& body_of, std::vector<int>& dof,
                      std::vector<double>& k, std::vector<double>& c) const;

    /// Narrows DOF d's limits so that its mimic body b (q_b = k q + c) stays inside its own,
    /// and folds b's damping and friction into d (exact: the mimic's forces k^2 d v and
    /// |k| f sign(v) seen by the DOF).
    void fold_mimic_into_dof(int b, int d, double k, double c);

    void finish();

    std::string path_;
    ModelOptions options_;
    std::map<std::string, double> locked_;
    Model model_;
    // Per body (movable joint, mimics included), in tree order:
    std::vector<std::string> body_joint_names_, body_names_;
    std::vector<std::string> mimic_of_;  // the master joint's name, empty for a DOF
    std::vector<double> mimic_multiplier_, mimic_offset_;
    std::vector<double> body_lower_, body_upper_, body_velocity_, body_effort_, body_damping_,
        body_friction_;
    std::vector<int> parents_;
    std::vector<Transform> placements_;
    std::vector<Eigen::Vector3d> axes_;
    std::vector<JointType> types_;
    std::vector<RigidBodyInertia> inertias_;
    // Per DOF:
    std::vector<std::string> joint_names_;
    std::vector<double> lower_, upper_, velocity_, effort_, damping_, friction_;
};

}  // namespace RAPTOR

#endif
