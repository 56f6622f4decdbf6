// Model::from_urdf, part 5: bodies to degrees of freedom: mimic chains composed, a DOF's
// limits narrowed for its mimics and their damping and friction folded in (detail/ModelBuilder.h).
#include "detail/ModelBuilder.h"

#include <algorithm>

namespace RAPTOR {

using namespace detail;

VecX ModelBuilder::to_vec(const std::vector<double>& v) {
    return Eigen::Map<const VecX>(v.data(), static_cast<Eigen::Index>(v.size()));
}

void ModelBuilder::resolve_body(int b, const std::map<std::string, int>& body_of,
                                std::vector<int>& dof, std::vector<double>& k,
                                std::vector<double>& c) const {
    if (dof[b] >= 0 || mimic_of_[b].empty()) {
        return;
    }
    const int master = body_of.at(mimic_of_[b]);
    resolve_body(master, body_of, dof, k, c);
    dof[b] = dof[master];
    k[b] = mimic_multiplier_[b] * k[master];
    c[b] = mimic_multiplier_[b] * c[master] + mimic_offset_[b];
}

void ModelBuilder::fold_mimic_into_dof(int b, int d, double k, double c) {
    const std::string& name = body_joint_names_[b];
    const std::string& master = joint_names_[d];
    const double old_lower = lower_[d], old_upper = upper_[d], old_velocity = velocity_[d];
    if (types_[b] != JointType::Continuous) {
        if (k == 0.0) {
            if (c < body_lower_[b] || c > body_upper_[b]) {
                fail("joint '" + name + "' mimics '" + master + "' with multiplier 0: its " +
                     "offset " + to_string(c) + " is outside its limits [" +
                     to_string(body_lower_[b]) + ", " + to_string(body_upper_[b]) + "]");
            }
        } else {
            double lo = (body_lower_[b] - c) / k, hi = (body_upper_[b] - c) / k;
            if (k < 0.0) {
                std::swap(lo, hi);
            }
            lower_[d] = std::max(lower_[d], lo);
            upper_[d] = std::min(upper_[d], hi);
            if (lower_[d] > upper_[d]) {
                fail("joint '" + name + "' mimics '" + master + "' (q = " + to_string(k) + " * q_" +
                     master + " + " + to_string(c) + "): no value of '" + master + "' in [" +
                     to_string(old_lower) + ", " + to_string(old_upper) +
                     "] keeps it inside its limits [" + to_string(body_lower_[b]) + ", " +
                     to_string(body_upper_[b]) + "]");
            }
        }
    }
    if (k != 0.0) {
        velocity_[d] = std::min(velocity_[d], body_velocity_[b] / std::abs(k));
    }
    damping_[d] += k * k * body_damping_[b];
    friction_[d] += std::abs(k) * body_friction_[b];
    const auto changed = [](double a, double b) {
        return std::abs(a - b) > 1e-12 * std::max(1.0, std::abs(a));
    };
    if (changed(old_lower, lower_[d]) || changed(old_upper, upper_[d]) ||
        changed(old_velocity, velocity_[d])) {
        warn("joint '" + master + "': position limits [" + to_string(old_lower) + ", " +
             to_string(old_upper) + "] and velocity limit " + to_string(old_velocity) +
             " narrowed to [" + to_string(lower_[d]) + ", " + to_string(upper_[d]) + "] and " +
             to_string(velocity_[d]) + " so that its mimic '" + name +
             "' stays within its own limits");
    }
}

void ModelBuilder::finish() {
    const int nb = static_cast<int>(body_joint_names_.size());
    std::map<std::string, int> body_of;
    for (int b = 0; b < nb; b++) {
        body_of[body_joint_names_[b]] = b;
    }
    std::vector<int> dof(nb, -1);
    std::vector<double> k(nb, 1.0), c(nb, 0.0);
    for (int b = 0; b < nb; b++) {
        if (mimic_of_[b].empty()) {
            dof[b] = static_cast<int>(joint_names_.size());
            joint_names_.push_back(body_joint_names_[b]);
            model_.dof_bodies_.push_back(b);
            lower_.push_back(body_lower_[b]);
            upper_.push_back(body_upper_[b]);
            velocity_.push_back(body_velocity_[b]);
            effort_.push_back(body_effort_[b]);
            damping_.push_back(body_damping_[b]);
            friction_.push_back(body_friction_[b]);
        }
    }
    for (int b = 0; b < nb; b++) {
        resolve_body(b, body_of, dof, k, c);
    }
    for (int b = 0; b < nb; b++) {
        if (!mimic_of_[b].empty()) {
            fold_mimic_into_dof(b, dof[b], k[b], c[b]);
        }
    }
    model_.nv_ = static_cast<int>(joint_names_.size());
    model_.joint_names_ = joint_names_;
    model_.body_joint_names_ = body_joint_names_;
    model_.body_names_ = body_names_;
    model_.parents_ = parents_;
    model_.joint_placements_ = placements_;
    model_.joint_axes_ = axes_;
    model_.joint_types_ = types_;
    model_.inertias_ = inertias_;
    model_.body_dofs_ = dof;
    model_.body_multipliers_ = to_vec(k);
    model_.body_offsets_ = to_vec(c);
    model_.position_lower_ = to_vec(lower_);
    model_.position_upper_ = to_vec(upper_);
    model_.velocity_limits_ = to_vec(velocity_);
    model_.effort_limits_ = to_vec(effort_);
    model_.damping_ = to_vec(damping_);
    model_.friction_ = to_vec(friction_);
    model_.armature_ = VecX::Zero(model_.nv_);
}

}  // namespace RAPTOR
