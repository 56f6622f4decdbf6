#ifndef RAPTOR_RNEA_DERIVATIVES_H
#define RAPTOR_RNEA_DERIVATIVES_H

#include "Rnea.h"

namespace RAPTOR {

/// RNEA and its exact first derivatives dtau/dq, dtau/dv, dtau/da.
///
/// Method (world frame, after Carpentier and Mansard, "Analytical derivatives of rigid body
/// dynamics algorithms", RSS 2018; derived for this file, see KinematicsDynamics/README.md):
/// every quantity is expressed in one fixed frame (base axes, origin at the centroid of the
/// joint origins, which rounds less than the base origin), where moving joint i rotates the whole
/// subtree of i about S_i. With the subtree composites Y_k (inertia), B_k (the Coriolis
/// operator x -> dI/dt x + x x* I v, summed) and F_k (force), and per joint
///   psi_i = v_i x S_i,  c_i = a_parent(i) x S_i + v_parent(i) x psi_i,
/// the derivative of the subtree force of k in i's subtree is
///   dF_k/dq_i = S_i x* F_k + Y_k c_i + B_k psi_i,  dF_k/dv_i = B_k S_i + 2 Y_k psi_i,
///   dF_k/da_i = Y_k S_i,
/// so that dtau_k/dx_i = S_k . dF_k/dx_i (the S_i x* F_k part cancels against dS_k/dq_i) for
/// k in i's subtree and dtau_j/dx_i = S_j . dF_i/dx_i for the ancestors j of i: one forward
/// and one backward pass, then one 6-vector dot product per entry. dtau/da is the joint-space
/// inertia M(q) plus the armature; Coulomb friction is treated as piecewise constant
/// (derivative 0; it jumps at v = 0). With mimic joints the passes run on the bodies and
/// dtau/dx = G^T (dtau_body/dx_body) G (Model, JointTransforms.h).
class RneaDerivatives : public Rnea {
  public:
    explicit RneaDerivatives(std::shared_ptr<const Model> model);

    /// Fills tau and its Jacobians.
    void compute(const VecX& q, const VecX& v, const VecX& a);

    /// nv x nv each: column k is the derivative of tau w.r.t. q_k, v_k, a_k.
    MatX dtau_dq, dtau_dv, dtau_da;

  protected:
    /// The world-frame RNEA forward pass: poses, S, velocities, accelerations, body forces
    /// and the per-body parts of the composites (before they are summed up the tree).
    void world_forward_pass(const VecX& q, const VecX& v, const VecX& a);
    /// Adds the composites of body i (Y, B, F) into its parent.
    void accumulate_into_parent(int i);
    /// B_i x = rate_i x + x x* momentum_i, for the composite of subtree i.
    Vec6 apply_B(int i, const Vec6& x) const;
    /// B_i^T y.
    Vec6 apply_B_transpose(int i, const Vec6& y) const;

    /// One past the last joint of joint i's subtree (the subtree is i .. end - 1 in tree order).
    std::vector<int> subtree_end_;

    // World-frame quantities per body; after the backward pass the composites (Yc_, rate_c_,
    // momentum_c_, Fc_) hold the sums over each body's subtree.
    std::vector<Transform> Xw_;       // pose of body i, base axes, origin at the joints' centroid
    std::vector<Vec6> Sw_;            // S_i
    std::vector<Vec6> vw_, aw_;       // v_i, a_i (a includes the base's -gravity)
    std::vector<Vec6> psi_, c_;       // psi_i, c_i (see the class comment)
    std::vector<SpatialInertia> Yc_;  // inertia, then composite inertia
    std::vector<SpatialInertia> rate_c_;  // dI/dt, then summed over the subtree
    std::vector<Vec6> momentum_c_;        // I v, then summed over the subtree
    std::vector<Vec6> Fc_;                // body force, then subtree force F_i
    std::vector<Vec6> y_, b_;             // Y_i S_i and B_i^T S_i
    // Body-level Jacobians (nb x nb), with mimic joints only.
    MatX dq_b_, dv_b_, da_b_;
    /// Rnea::swap_body_buffers, with the Jacobians too.
    void swap_body_buffers() {
        Rnea::swap_body_buffers();
        dtau_dq.swap(dq_b_);
        dtau_dv.swap(dv_b_);
        dtau_da.swap(da_b_);
    }
    /// With mimic joints: tau, dtau_dq, dtau_dv, dtau_da from the body-level results.
    void map_to_dofs();
    /// Adds damping and armature to the diagonals of dtau_dv and dtau_da.
    void add_joint_term_derivatives();
};

}  // namespace RAPTOR

#endif
