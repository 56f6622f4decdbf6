#include "FrameKinematics.h"

#include <algorithm>
#include <cmath>

#include "JointTransforms.h"

namespace RAPTOR {

FrameKinematics::FrameKinematics(std::shared_ptr<const Model> model_in,
                                 const std::string& frame_name, const Transform& offset_in)
    : model(std::move(model_in)), offset(offset_in) {
    if (!model) {
        throw RaptorError("FrameKinematics: model is null");
    }
    frame_id = model->frame_id(frame_name);
    frame_joint_ = model->frames()[frame_id].body;
    frame_in_body_ = model->frames()[frame_id].placement * offset;
    for (int k = frame_joint_; k >= 0; k = model->parents()[k]) {
        chain.insert(chain.begin(), k);
    }
    for (int k : chain) {
        dofs.push_back(model->body_dofs()[k]);
    }
    std::sort(dofs.begin(), dofs.end());
    dofs.erase(std::unique(dofs.begin(), dofs.end()), dofs.end());
    mimic_ = model->has_mimic_joints();
    const int n = model->nv(), nb = model->nb();
    jacobian_position = MatX::Zero(3, n);
    jacobian_rotation = MatX::Zero(3, n);
    jacobian_rpy = MatX::Zero(3, n);
    for (auto& H : hessian_position) {
        H = MatX::Zero(n, n);
    }
    for (auto& H : hessian_rotation) {
        H = MatX::Zero(n, n);
    }
    if (mimic_) {
        q_body_ = VecX::Zero(nb);
        body_jacobian_position_ = MatX::Zero(3, nb);
        body_jacobian_rotation_ = MatX::Zero(3, nb);
        for (auto& H : body_hessian_position_) {
            H = MatX::Zero(nb, nb);
        }
        for (auto& H : body_hessian_rotation_) {
            H = MatX::Zero(nb, nb);
        }
    }
    X_world_.resize(nb);
    axis_world_.assign(nb, Eigen::Vector3d::Zero());
}

void FrameKinematics::compute(const VecX& q, bool compute_derivatives, bool compute_hessian) {
    check_size("FrameKinematics::compute", "q", q.size(), model->nq());
    compute_derivatives = compute_derivatives || compute_hessian;
    // Only the chain matters: walk it from the base.
    int parent = -1;
    if (mimic_) {
        body_positions(*model, q, q_body_);
    }
    const VecX& q_body = mimic_ ? q_body_ : q;
    for (int k : chain) {
        const Transform X = joint_transform(*model, k, q_body(k));
        X_world_[k] = parent < 0 ? X : X_world_[parent] * X;
        const Eigen::Vector3d& axis = model->joint_axes()[k];
        axis_world_[k] = axis == Eigen::Vector3d::UnitZ() ? Eigen::Vector3d(X_world_[k].R.col(2))
                                                          : Eigen::Vector3d(X_world_[k].R * axis);
        parent = k;
    }
    const Transform pose =
        frame_joint_ < 0 ? frame_in_body_ : X_world_[frame_joint_] * frame_in_body_;
    position = pose.p;
    rotation = pose.R;
    if (!compute_derivatives) {
        return;
    }
    // With mimic joints the loops below fill body-level columns under the public names (the
    // buffers are swapped in, O(1), and back, then mapped by G).
    if (mimic_) {
        jacobian_position.swap(body_jacobian_position_);
        jacobian_rotation.swap(body_jacobian_rotation_);
    }
    for (int k : chain) {
        const Eigen::Vector3d& w = axis_world_[k];
        if (model->joint_types()[k] == JointType::Prismatic) {
            jacobian_position.col(k) = w;
            jacobian_rotation.col(k).setZero();
        } else {
            jacobian_position.col(k) = w.cross(position - X_world_[k].p);
            jacobian_rotation.col(k) = w;
        }
    }
    if (mimic_ && compute_hessian) {
        hessian_position.swap(body_hessian_position_);
        hessian_rotation.swap(body_hessian_rotation_);
    }
    if (compute_hessian) {
        chain_hessians();
    }
    if (mimic_) {
        jacobian_position.swap(body_jacobian_position_);
        jacobian_rotation.swap(body_jacobian_rotation_);
        dof_columns(*model, body_jacobian_position_, jacobian_position);
        dof_columns(*model, body_jacobian_rotation_, jacobian_rotation);
    }
    if (mimic_ && compute_hessian) {
        hessian_position.swap(body_hessian_position_);
        hessian_rotation.swap(body_hessian_rotation_);
        for (int r = 0; r < 3; r++) {
            dof_matrix(*model, body_hessian_position_[r], hessian_position[r]);
        }
        for (int e = 0; e < 9; e++) {
            dof_matrix(*model, body_hessian_rotation_[e], hessian_rotation[e]);
        }
    }
}

void FrameKinematics::chain_hessians() {
    for (size_t a = 0; a < chain.size(); a++) {
        const int k = chain[a];
        const bool revolute = model->joint_types()[k] != JointType::Prismatic;
        for (size_t b = a; b < chain.size(); b++) {
            const int m = chain[b];
            Eigen::Vector3d d2p = Eigen::Vector3d::Zero();
            Eigen::Matrix3d d2R = Eigen::Matrix3d::Zero();
            if (revolute) {
                d2p = axis_world_[k].cross(Eigen::Vector3d(jacobian_position.col(m)));
                if (model->joint_types()[m] != JointType::Prismatic) {
                    d2R = skew(axis_world_[k]) * skew(axis_world_[m]) * rotation;
                }
            }
            for (int r = 0; r < 3; r++) {
                hessian_position[r](k, m) = hessian_position[r](m, k) = d2p(r);
            }
            for (int e = 0; e < 9; e++) {
                hessian_rotation[e](k, m) = hessian_rotation[e](m, k) = d2R(e % 3, e / 3);
            }
        }
    }
}

void FrameKinematics::compute_rpy() {
    rpy = rotation_to_rpy(rotation);
    const double pitch = rpy(1), yaw = rpy(2);
    if (std::abs(std::cos(pitch)) < 1e-9) {
        throw RaptorError("FrameKinematics::compute_rpy: frame '" + model->frames()[frame_id].name +
                          "' is at pitch = +-pi/2, where roll-pitch-yaw rates are not defined");
    }
    // omega = E rpy_dot with E = [Rz(yaw) Ry(pitch) e_x, Rz(yaw) e_y, e_z].
    const double cy = std::cos(yaw), sy = std::sin(yaw), cp = std::cos(pitch), sp = std::sin(pitch);
    Eigen::Matrix3d E;
    E << cy * cp, -sy, 0.0, sy * cp, cy, 0.0, -sp, 0.0, 1.0;
    jacobian_rpy = E.inverse() * jacobian_rotation;
}

void add_weighted_position_hessian(const Model& model, const std::vector<int>& chain,
                                   const MatX& jacobian_position, const MatX& jacobian_rotation,
                                   const Eigen::Vector3d& gamma, MatX& H) {
    const std::vector<int>& dof = model.body_dofs();
    const VecX& multiplier = model.body_multipliers();  // all 1 without mimic joints
    for (size_t a = 0; a < chain.size(); a++) {
        const int k = chain[a];
        if (model.joint_types()[k] == JointType::Prismatic) {
            continue;
        }
        // gamma . (w_k x J_m) = (gamma x w_k) . J_m
        const Eigen::Vector3d gw = gamma.cross(Eigen::Vector3d(jacobian_rotation.col(k)));
        const double diagonal = gw.dot(jacobian_position.col(k));
        H(dof[k], dof[k]) += multiplier(k) * multiplier(k) * diagonal;
        for (size_t b = a + 1; b < chain.size(); b++) {
            const int m = chain[b];
            const double value = multiplier(k) * multiplier(m) * gw.dot(jacobian_position.col(m));
            H(dof[k], dof[m]) += value;
            H(dof[m], dof[k]) += value;
        }
    }
}

}  // namespace RAPTOR
