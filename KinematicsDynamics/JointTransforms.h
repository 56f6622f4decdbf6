#ifndef RAPTOR_JOINT_TRANSFORMS_H
#define RAPTOR_JOINT_TRANSFORMS_H

#include <vector>

#include "Model.h"

namespace RAPTOR {

/// Motion subspace of body i's joint in its own frame: (axis, 0) for revolute and continuous
/// joints, (0, axis) for prismatic joints. The body's velocity relative to its parent is S_i q_d_i.
Vec6 motion_subspace(const Model& model, int i);

/// Pose of body i in its parent body's frame at its joint value q_i (a body-level value, see
/// body_positions): the fixed placement, then a rotation about (or a translation along) the
/// joint axis.
Transform joint_transform(const Model& model, int i, double q_i);

/// Fills X[b] = joint_transform(model, b, q_body(b)) for every body (q: dim nv; X is resized
/// to nb).
void compute_joint_transforms(const Model& model, const Eigen::VectorXd& q,
                              std::vector<Transform>& X);

/// Fills the pose of every body in the base frame (q: dim nv; X_world is resized to nb).
void compute_body_poses(const Model& model, const Eigen::VectorXd& q,
                        std::vector<Transform>& X_world);

// The map between DOFs and bodies, q_body = G q + c (G: nb x nv, one entry k_b per row at
// column body_dofs()[b]; see Model). Without mimic joints G = I and c = 0. The algorithms
// run on bodies and map their inputs and outputs with these; none allocates once `out` has
// its size.

/// q_body = G q + c (dim nb).
void body_positions(const Model& model, const VecX& q, VecX& q_body);
/// v_body = G v (dim nb), for rates and accelerations.
void body_rates(const Model& model, const VecX& v, VecX& v_body);
/// out = G^T x (x: dim nb, out: dim nv): body torques to generalized forces, body gradients to
/// DOF gradients.
void dof_vector(const Model& model, const VecX& x, VecX& out);
/// out = G^T X G (X: nb x nb, out: nv x nv).
void dof_matrix(const Model& model, const MatX& X, MatX& out);
/// out = X G (X: rows x nb, out: rows x nv): body-level Jacobian columns to DOF columns.
void dof_columns(const Model& model, const MatX& X, MatX& out);

}  // namespace RAPTOR

#endif
