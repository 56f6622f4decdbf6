#include "JointTransforms.h"

#include <cmath>

namespace RAPTOR {

Vec6 motion_subspace(const Model& model, int i) {
    Vec6 S = Vec6::Zero();
    if (model.joint_types()[i] == JointType::Prismatic) {
        S.tail<3>() = model.joint_axes()[i];
    } else {
        S.head<3>() = model.joint_axes()[i];
    }
    return S;
}

Transform joint_transform(const Model& model, int i, double q_i) {
    const Transform& placement = model.joint_placements()[i];
    const Eigen::Vector3d& axis = model.joint_axes()[i];
    if (model.joint_types()[i] == JointType::Prismatic) {
        return Transform(placement.R, placement.p + placement.R * (axis * q_i));
    }
    const double c = std::cos(q_i), s = std::sin(q_i);
    const Eigen::Matrix3d& P = placement.R;
    Transform X;
    X.p = placement.p;
    // Rotations about a coordinate axis (most URDFs) mix two columns of the placement only.
    if (axis.x() == 0.0 && axis.y() == 0.0 && axis.z() == 1.0) {
        X.R.col(0) = c * P.col(0) + s * P.col(1);
        X.R.col(1) = c * P.col(1) - s * P.col(0);
        X.R.col(2) = P.col(2);
    } else if (axis.x() == 1.0 && axis.y() == 0.0 && axis.z() == 0.0) {
        X.R.col(0) = P.col(0);
        X.R.col(1) = c * P.col(1) + s * P.col(2);
        X.R.col(2) = c * P.col(2) - s * P.col(1);
    } else if (axis.x() == 0.0 && axis.y() == 1.0 && axis.z() == 0.0) {
        X.R.col(0) = c * P.col(0) - s * P.col(2);
        X.R.col(1) = P.col(1);
        X.R.col(2) = c * P.col(2) + s * P.col(0);
    } else {
        X.R = P * Eigen::AngleAxisd(q_i, axis).toRotationMatrix();
    }
    return X;
}

void compute_joint_transforms(const Model& model, const Eigen::VectorXd& q,
                              std::vector<Transform>& X) {
    check_size("compute_joint_transforms", "q", q.size(), model.nq());
    VecX q_body;
    body_positions(model, q, q_body);
    X.resize(model.nb());
    for (int i = 0; i < model.nb(); i++) {
        X[i] = joint_transform(model, i, q_body(i));
    }
}

void compute_body_poses(const Model& model, const Eigen::VectorXd& q,
                        std::vector<Transform>& X_world) {
    check_size("compute_body_poses", "q", q.size(), model.nq());
    VecX q_body;
    body_positions(model, q, q_body);
    X_world.resize(model.nb());
    for (int i = 0; i < model.nb(); i++) {
        const int parent = model.parents()[i];
        const Transform X = joint_transform(model, i, q_body(i));
        X_world[i] = parent < 0 ? X : X_world[parent] * X;
    }
}

void body_positions(const Model& model, const VecX& q, VecX& q_body) {
    body_rates(model, q, q_body);
    q_body += model.body_offsets();
}

void body_rates(const Model& model, const VecX& v, VecX& v_body) {
    const std::vector<int>& dof = model.body_dofs();
    const VecX& k = model.body_multipliers();
    v_body.resize(model.nb());
    for (int b = 0; b < model.nb(); b++) {
        v_body(b) = k(b) * v(dof[b]);
    }
}

void dof_vector(const Model& model, const VecX& x, VecX& out) {
    const std::vector<int>& dof = model.body_dofs();
    const VecX& k = model.body_multipliers();
    out.setZero(model.nv());
    for (int b = 0; b < model.nb(); b++) {
        out(dof[b]) += k(b) * x(b);
    }
}

void dof_matrix(const Model& model, const MatX& X, MatX& out) {
    const std::vector<int>& dof = model.body_dofs();
    const VecX& k = model.body_multipliers();
    out.setZero(model.nv(), model.nv());
    for (int c = 0; c < model.nb(); c++) {
        for (int r = 0; r < model.nb(); r++) {
            out(dof[r], dof[c]) += k(r) * k(c) * X(r, c);
        }
    }
}

void dof_columns(const Model& model, const MatX& X, MatX& out) {
    const std::vector<int>& dof = model.body_dofs();
    const VecX& k = model.body_multipliers();
    out.setZero(X.rows(), model.nv());
    for (int b = 0; b < model.nb(); b++) {
        out.col(dof[b]) += k(b) * X.col(b);
    }
}

}  // namespace RAPTOR
