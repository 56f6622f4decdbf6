// Model::from_urdf, part 2: the values urdfdom accepts but RAPTOR refuses, each with a message
// naming the file, the link or joint and the value (detail/ModelBuilder.h).
#include "detail/ModelBuilder.h"

#include <Eigen/Eigenvalues>

#include <map>

namespace RAPTOR {

using namespace detail;

void ModelBuilder::check_single_tree(const urdf::ModelInterface& urdf) const {
    std::map<std::string, std::string> parent_joint_of;
    for (const auto& [name, joint] : urdf.joints_) {
        const auto [it, inserted] = parent_joint_of.emplace(joint->child_link_name, name);
        if (!inserted) {
            fail("kinematic loop: link '" + joint->child_link_name +
                 "' is the child of two joints ('" + it->second + "' and '" + name +
                 "'); RAPTOR needs a tree");
        }
    }
    std::vector<std::string> roots;
    for (const auto& [name, link] : urdf.links_) {
        if (parent_joint_of.count(name) == 0) {
            roots.push_back(name);
        }
    }
    if (roots.size() != 1) {
        fail(roots.empty() ? "kinematic loop: no root link"
                           : "several root links ('" + roots[0] + "' and '" + roots[1] +
                                 "'); RAPTOR needs a single tree");
    }
}

void ModelBuilder::check_inertial(const urdf::Link& link) {
    if (!link.inertial) {
        return;
    }
    const urdf::Inertial& in = *link.inertial;
    const std::string where = "link '" + link.name + "': ";
    const double values[] = {in.mass, in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz};
    for (double v : values) {
        if (!std::isfinite(v)) {
            fail(where + "inertial holds a non-finite value");
        }
    }
    if (!finite_pose(in.origin)) {
        fail(where + "inertial origin holds a non-finite value");
    }
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const double scale = std::max(1e-12, I.cwiseAbs().maxCoeff());
    if (in.mass < 0.0) {
        fail(where + "negative mass " + RAPTOR::to_string(in.mass));
    }
    if (in.mass == 0.0 && I.cwiseAbs().maxCoeff() > 0.0) {
        // A massless frame link with a placeholder inertia, common in vendor files: without mass
        // the inertia has no physical meaning, and the link adds nothing to the dynamics.
        const std::string what = where + "zero mass but non-zero inertia (largest entry " +
                                 RAPTOR::to_string(I.cwiseAbs().maxCoeff()) + ")";
        if (!options_.accept_inconsistent_inertia) {
            fail(what +
                 " (ModelOptions::accept_inconsistent_inertia loads it as a massless link, "
                 "with a warning)");
        }
        warn(what +
             ", loaded as a massless link with zero inertia "
             "(ModelOptions::accept_inconsistent_inertia)");
        return;
    }
    const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
    const double tol = 1e-9 * scale;
    // With accept_inconsistent_inertia, violations up to inertia_tolerance of the largest
    // moment are warnings; larger ones are refused as in the strict mode.
    const double lenient = options_.accept_inconsistent_inertia
                               ? options_.inertia_tolerance * moments.cwiseAbs().maxCoeff()
                               : 0.0;
    const auto report = [&](double violation, const std::string& what) {
        if (violation <= tol) {
            return;
        }
        if (violation <= lenient + tol) {
            warn(where + what + " by " + RAPTOR::to_string(violation) +
                 ", accepted (ModelOptions::accept_inconsistent_inertia)");
            return;
        }
        fail(where + what +
             (options_.accept_inconsistent_inertia
                  ? " by " + RAPTOR::to_string(violation) + ", more than inertia_tolerance allows"
                  : std::string(" (ModelOptions::accept_inconsistent_inertia accepts small "
                                "violations with a warning)")));
    };
    report(-moments.minCoeff(),
           "inertia is not positive semi-definite (smallest principal "
           "moment " +
               RAPTOR::to_string(moments.minCoeff()) + ")");
    for (int k = 0; k < 3; k++) {
        report(moments(k) - moments((k + 1) % 3) - moments((k + 2) % 3),
               "inertia breaks the triangle inequality (principal moments " +
                   RAPTOR::to_string(moments(0)) + ", " + RAPTOR::to_string(moments(1)) + ", " +
                   RAPTOR::to_string(moments(2)) + ")");
    }
}

void ModelBuilder::check_joint(const urdf::Joint& joint) {
    const std::string where = "joint '" + joint.name + "': ";
    switch (joint.type) {
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
        case urdf::Joint::PRISMATIC:
        case urdf::Joint::FIXED:
            break;
        case urdf::Joint::FLOATING:
            fail(where +
                 "unsupported joint type 'floating' (RAPTOR models fixed-base arms: "
                 "revolute, continuous, prismatic and fixed joints)");
        case urdf::Joint::PLANAR:
            fail(where +
                 "unsupported joint type 'planar' (RAPTOR supports revolute, "
                 "continuous, prismatic and fixed joints)");
        default:
            fail(where + "unknown joint type");
    }
    if (joint.mimic && joint.type == urdf::Joint::FIXED) {
        warn(where + "<mimic> on a fixed joint means nothing; ignored");
    }
    if (!finite_pose(joint.parent_to_joint_origin_transform)) {
        fail(where + "origin holds a non-finite value");
    }
    if (joint.type == urdf::Joint::FIXED) {
        return;
    }
    const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
    if (!axis.allFinite() || axis.norm() < 1e-12) {
        fail(where + "axis must be a finite non-zero vector");
    }
    if (joint.limits) {
        const urdf::JointLimits& lim = *joint.limits;
        if (joint.type != urdf::Joint::CONTINUOUS) {
            if (std::isnan(lim.lower) || std::isnan(lim.upper)) {
                fail(where + "position limit is NaN");
            }
            if (lim.lower > lim.upper) {
                fail(where + "lower limit " + RAPTOR::to_string(lim.lower) +
                     " is above upper limit " + RAPTOR::to_string(lim.upper));
            }
        }
        if (std::isnan(lim.velocity) || lim.velocity < 0.0) {
            fail(where + "velocity limit must be >= 0, got " + RAPTOR::to_string(lim.velocity));
        }
        if (std::isnan(lim.effort) || lim.effort < 0.0) {
            fail(where + "effort limit must be >= 0, got " + RAPTOR::to_string(lim.effort));
        }
    }
    if (joint.dynamics) {
        const urdf::JointDynamics& dyn = *joint.dynamics;
        if (!std::isfinite(dyn.damping) || dyn.damping < 0.0) {
            fail(where + "damping must be finite and >= 0, got " + RAPTOR::to_string(dyn.damping));
        }
        if (!std::isfinite(dyn.friction) || dyn.friction < 0.0) {
            fail(where + "friction must be finite and >= 0, got " +
                 RAPTOR::to_string(dyn.friction));
        }
    }
}

void ModelBuilder::check_mimics(const urdf::ModelInterface& urdf) const {
    for (const auto& [name, joint] : urdf.joints_) {
        if (!joint->mimic || joint->type == urdf::Joint::FIXED) {
            continue;
        }
        const std::string where =
            "joint '" + name + "': <mimic joint=\"" + joint->mimic->joint_name + "\">: ";
        const auto master = urdf.joints_.find(joint->mimic->joint_name);
        if (master == urdf.joints_.end()) {
            fail(where + "no joint of that name in the file");
        }
        if (master->second->type == urdf::Joint::FIXED) {
            fail(where + "that joint is fixed; a mimic needs a movable joint to follow");
        }
        if (!std::isfinite(joint->mimic->multiplier) || !std::isfinite(joint->mimic->offset)) {
            fail(where + "multiplier and offset must be finite, got " +
                 to_string(joint->mimic->multiplier) + " and " + to_string(joint->mimic->offset));
        }
        std::string path = name;
        const urdf::Joint* at = joint.get();
        for (size_t steps = 0; at->mimic; steps++) {
            at = urdf.joints_.at(at->mimic->joint_name).get();
            path += " -> " + at->name;
            if (at->name == name || steps > urdf.joints_.size()) {
                fail("mimic loop: " + path +
                     " (a mimic chain must end at a joint without "
                     "<mimic>)");
            }
            if (at->type == urdf::Joint::FIXED || !at->mimic ||
                urdf.joints_.count(at->mimic->joint_name) == 0) {
                break;  // reported for that joint itself
            }
        }
    }
}

}  // namespace RAPTOR
