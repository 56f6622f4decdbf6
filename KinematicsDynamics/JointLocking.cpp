// Model::from_urdf, part 3: locked joints (ModelOptions::locked_joints), welded at their values;
// locking a joint locks its mimics (detail/ModelBuilder.h).
#include "detail/ModelBuilder.h"

namespace RAPTOR {

using namespace detail;

void ModelBuilder::resolve_locks(const urdf::ModelInterface& urdf) {
    for (const auto& [name, value] : options_.locked_joints) {
        const auto it = urdf.joints_.find(name);
        if (it == urdf.joints_.end()) {
            fail("locked_joints: unknown joint '" + name + "'");
        }
        if (it->second->type == urdf::Joint::FIXED) {
            fail("locked_joints: joint '" + name + "' is fixed already");
        }
        check_lock_value(*it->second, value, "locked_joints");
        locked_[name] = value;
    }
    for (bool changed = true; changed;) {
        changed = false;
        for (const auto& [name, joint] : urdf.joints_) {
            if (!joint->mimic || joint->type == urdf::Joint::FIXED) {
                continue;
            }
            const auto master = locked_.find(joint->mimic->joint_name);
            if (master == locked_.end() || locked_.count(name) > 0) {
                continue;
            }
            const double value = joint->mimic->multiplier * master->second + joint->mimic->offset;
            check_lock_value(*joint, value,
                             "locked_joints: '" + name + "' mimics '" + master->first +
                                 "' (q = " + to_string(joint->mimic->multiplier) + " * " +
                                 to_string(master->second) + " + " +
                                 to_string(joint->mimic->offset) + ")");
            locked_[name] = value;
            changed = true;
        }
    }
    for (const auto& [name, value] : locked_) {
        const urdf::Joint& joint = *urdf.joints_.at(name);
        if (joint.mimic && locked_.count(joint.mimic->joint_name) == 0) {
            fail("locked_joints: '" + name + "' mimics '" + joint.mimic->joint_name +
                 "', which is not locked: lock '" + joint.mimic->joint_name +
                 "' instead (its mimics follow)");
        }
    }
    model_.locked_joints_ = locked_;
}

void ModelBuilder::check_lock_value(const urdf::Joint& joint, double value,
                                    const std::string& where) const {
    if (!std::isfinite(value)) {
        fail(where + ": joint '" + joint.name + "' locked at a non-finite value");
    }
    if (joint.type != urdf::Joint::CONTINUOUS && joint.limits &&
        (value < joint.limits->lower || value > joint.limits->upper)) {
        fail(where + ": joint '" + joint.name + "' locked at " + to_string(value) +
             ", outside its limits [" + to_string(joint.limits->lower) + ", " +
             to_string(joint.limits->upper) + "]");
    }
}

Transform ModelBuilder::locked_motion(const urdf::Joint& joint, double value) {
    const Eigen::Vector3d axis =
        Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z).normalized();
    if (joint.type == urdf::Joint::PRISMATIC) {
        return Transform(Eigen::Matrix3d::Identity(), axis * value);
    }
    return Transform(Eigen::AngleAxisd(value, axis).toRotationMatrix(), Eigen::Vector3d::Zero());
}

}  // namespace RAPTOR
