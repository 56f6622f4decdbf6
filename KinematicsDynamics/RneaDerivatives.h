#ifndef RAPTOR_RNEA_DERIVATIVES_H
#define RAPTOR_RNEA_DERIVATIVES_H

#include "Rnea.h"

namespace RAPTOR {

/// RNEA and its exact first derivatives dtau/dq, dtau/dv, dtau/da.
///
/// Method: the recursion is differentiated step by step in each of the 3 nv directions
/// (q_k, v_k, a_k): the derivative of a motion carried from a parent into body k is
/// d/dq_k (X_k^-1 m) = -S_k x (X_k^-1 m), of a force carried back
/// d/dq_k (X_k^* f) = X_k^* (S_k x* f) (Featherstone 2008, sec. 2.9; the same identities
/// underlie Carpentier and Mansard, "Analytical derivatives of rigid body dynamics
/// algorithms", RSS 2018). Each direction touches only the subtree of its joint on the way
/// out and its ancestors on the way back. dtau/da is the joint-space inertia M(q) plus the
/// armature; Coulomb friction is treated as piecewise constant (derivative 0; it jumps at v = 0).
class RneaDerivatives : public Rnea {
  public:
    explicit RneaDerivatives(std::shared_ptr<const Model> model);

    /// Fills tau and its Jacobians.
    void compute(const VecX& q, const VecX& v, const VecX& a);

    /// nv x nv each: column k is the derivative of tau w.r.t. q_k, v_k, a_k.
    MatX dtau_dq, dtau_dv, dtau_da;

  protected:
    void first_order_pass(const VecX& v);
    /// Index of the per-body workspace of direction d (0 <= d < 3 nv) at body i.
    int at(int d, int i) const { return d * n_ + i; }

    // First-order directional quantities, per direction and body (body frames).
    std::vector<Vec6> dv_, da_, dF_;
    std::vector<Vec6> Udv_, Uda_;  // the parent's part of dv, da seen in body i
};

}  // namespace RAPTOR

#endif
