#include "JointTransforms.h"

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
    return Transform(placement.R * Eigen::AngleAxisd(q_i, axis).toRotationMatrix(), placement.p);
}

void compute_joint_transforms(const Model& model, const Eigen::VectorXd& q,
                              std::vector<Transform>& X) {
    check_size("compute_joint_transforms", "q", q.size(), model.nq());
    X.resize(model.nv());
    for (int i = 0; i < model.nv(); i++) {
        X[i] = joint_transform(model, i, q(i));
    }
}

void compute_body_poses(const Model& model, const Eigen::VectorXd& q,
                        std::vector<Transform>& X_world) {
    check_size("compute_body_poses", "q", q.size(), model.nq());
    X_world.resize(model.nv());
    for (int i = 0; i < model.nv(); i++) {
        const int parent = model.parents()[i];
        const Transform X = joint_transform(model, i, q(i));
        X_world[i] = parent < 0 ? X : X_world[parent] * X;
    }
}

}  // namespace RAPTOR
