#ifndef RAPTOR_JOINT_TRANSFORMS_H
#define RAPTOR_JOINT_TRANSFORMS_H

#include <vector>

#include "Model.h"

namespace RAPTOR {

/// Motion subspace of joint i in its own frame: (axis, 0) for revolute and continuous joints,
/// (0, axis) for prismatic joints. The body's velocity relative to its parent is S_i q_d_i.
Vec6 motion_subspace(const Model& model, int i);

/// Pose of body i in its parent body's frame at joint value q_i: the fixed placement, then a
/// rotation about (or a translation along) the joint axis.
Transform joint_transform(const Model& model, int i, double q_i);

/// Fills X[i] = joint_transform(model, i, q(i)) for every joint (X is resized to nv).
void compute_joint_transforms(const Model& model, const Eigen::VectorXd& q,
                              std::vector<Transform>& X);

/// Fills the pose of every body in the base frame (X_world is resized to nv).
void compute_body_poses(const Model& model, const Eigen::VectorXd& q,
                        std::vector<Transform>& X_world);

}  // namespace RAPTOR

#endif
