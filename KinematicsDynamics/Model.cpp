// Model's own queries, and from_urdf's entry points (the reading, validation, joint locking,
// tree walk and mimic mapping are one file each, around detail/ModelBuilder.h).
#include "Model.h"

#include <cmath>
#include <iomanip>
#include <set>
#include <sstream>

#include "detail/ModelBuilder.h"

namespace RAPTOR {

const char* to_string(JointType type) {
    switch (type) {
        case JointType::Revolute:
            return "revolute";
        case JointType::Continuous:
            return "continuous";
        case JointType::Prismatic:
            return "prismatic";
    }
    return "unknown";
}

Model Model::from_urdf(const std::string& path) {
    return ModelBuilder(path, ModelOptions()).build();
}

Model Model::from_urdf(const std::string& path, const ModelOptions& options) {
    if (!(options.inertia_tolerance >= 0.0) || !std::isfinite(options.inertia_tolerance)) {
        throw RaptorError(path + ": ModelOptions::inertia_tolerance = " +
                          RAPTOR::to_string(options.inertia_tolerance) +
                          ", expected a finite value >= 0");
    }
    return ModelBuilder(path, options).build();
}

int Model::frame_id(const std::string& frame_name) const {
    for (size_t i = 0; i < frames_.size(); i++) {
        if (frames_[i].name == frame_name) {
            return static_cast<int>(i);
        }
    }
    throw RaptorError("Model '" + name_ + "' (" + source_ + "): unknown frame '" + frame_name +
                      "'");
}

int Model::joint_id(const std::string& joint_name) const {
    for (int i = 0; i < nv_; i++) {
        if (joint_names_[i] == joint_name) {
            return i;
        }
    }
    for (int b = 0; b < nb(); b++) {
        if (body_joint_names_[b] == joint_name) {
            throw RaptorError("Model '" + name_ + "' (" + source_ + "): joint '" + joint_name +
                              "' is a mimic of '" + joint_names_[body_dofs_[b]] +
                              "', not a degree of freedom");
        }
    }
    throw RaptorError("Model '" + name_ + "' (" + source_ + "): unknown joint '" + joint_name +
                      "'");
}

int Model::body_id(const std::string& joint_name) const {
    for (int b = 0; b < nb(); b++) {
        if (body_joint_names_[b] == joint_name) {
            return b;
        }
    }
    throw RaptorError("Model '" + name_ + "' (" + source_ + "): no movable joint '" + joint_name +
                      "'");
}

std::vector<int> Model::coupled_dofs(int dof) const {
    if (dof < 0 || dof >= nv_) {
        throw RaptorError(name_ + ": coupled_dofs: dof " + std::to_string(dof) + " is not in [0, " +
                          std::to_string(nv_) + ")");
    }
    const auto on_branch = [&](int a, int b) {  // a is b or one of its ancestors
        for (int k = b; k >= 0; k = parents_[k]) {
            if (k == a) {
                return true;
            }
        }
        return false;
    };
    std::vector<bool> coupled(nv_, false);
    for (int b = 0; b < nb(); b++) {
        if (body_dofs_[b] != dof) {
            continue;
        }
        for (int other = 0; other < nb(); other++) {
            if (on_branch(b, other) || on_branch(other, b)) {
                coupled[body_dofs_[other]] = true;
            }
        }
    }
    std::vector<int> out;
    for (int i = 0; i < nv_; i++) {
        if (coupled[i]) {
            out.push_back(i);
        }
    }
    return out;
}

std::vector<Eigen::Vector3d> Model::segment_ends(int body) const {
    if (body < -1 || body >= nb()) {
        throw RaptorError(name_ + ": segment_ends: body " + std::to_string(body) +
                          " is not -1 (the base) or a body index below " + std::to_string(nb()));
    }
    std::vector<Eigen::Vector3d> ends;
    for (int child = 0; child < nb(); child++) {
        if (parents_[child] == body) {
            ends.push_back(joint_placements_[child].p);
        }
    }
    for (const Frame& frame : frames_) {
        if (frame.body == body) {
            ends.push_back(frame.placement.p);
        }
    }
    return ends;
}

double Model::total_mass() const {
    double mass = base_inertia_.mass;
    for (const auto& inertia : inertias_) {
        mass += inertia.mass;
    }
    return mass;
}

Model Model::with_armature(const VecX& armature) const {
    check_size("Model::with_armature", "armature", armature.size(), nv_);
    check_finite("Model::with_armature", "armature", armature);
    if (armature.size() > 0 && armature.minCoeff() < 0.0) {
        throw RaptorError("Model::with_armature: armature must be >= 0");
    }
    Model copy = *this;
    copy.armature_ = armature;
    return copy;
}

Model Model::with_gravity(const Eigen::Vector3d& gravity) const {
    check_finite("Model::with_gravity", "gravity", gravity);
    Model copy = *this;
    copy.gravity_ = gravity;
    return copy;
}

std::string Model::summary() const {
    std::ostringstream out;
    out << "Model '" << name_ << "' from " << source_ << "\n";
    out << "  nq = " << nq() << ", nv = " << nv();
    if (has_mimic_joints()) {
        out << ", nb = " << nb() << " moving bodies (mimic joints follow a DOF)";
    }
    out << ", total mass = " << total_mass() << " kg, gravity = (" << gravity_.transpose() << ")\n";
    size_t width = 6;
    for (const auto& name : body_joint_names_) {
        width = std::max(width, name.size() + 2);
    }
    out << "  " << std::left << std::setw(4) << "#" << std::setw(width) << "joint" << std::setw(11)
        << "type" << std::setw(8) << "parent" << std::setw(10) << "lower" << std::setw(10)
        << "upper" << std::setw(10) << "velocity" << std::setw(9) << "effort" << std::setw(9)
        << "mass"
        << "body\n";
    out << std::fixed << std::setprecision(4);
    for (int b = 0; b < nb(); b++) {
        const int d = body_dofs_[b];
        out << "  " << std::setw(4) << b << std::setw(width) << body_joint_names_[b]
            << std::setw(11) << RAPTOR::to_string(joint_types_[b]) << std::setw(8) << parents_[b];
        if (dof_bodies_[d] == b) {
            out << std::setw(10) << position_lower_(d) << std::setw(10) << position_upper_(d)
                << std::setw(10) << velocity_limits_(d) << std::setw(9) << effort_limits_(d);
        } else {
            std::ostringstream rule;
            rule << std::defaultfloat << "= " << body_multipliers_(b) << " q" << d << " + "
                 << body_offsets_(b);
            out << std::setw(39) << rule.str();
        }
        out << std::setw(9) << inertias_[b].mass << body_names_[b] << "\n";
    }
    out << "  frames:";
    for (const auto& frame : frames_) {
        out << " " << frame.name << "(" << frame.body << ")";
    }
    out << "\n";
    return out.str();
}

}  // namespace RAPTOR
