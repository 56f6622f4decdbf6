#ifndef RAPTOR_RNEA_SECOND_DERIVATIVES_H
#define RAPTOR_RNEA_SECOND_DERIVATIVES_H

#include "RneaDerivatives.h"

namespace RAPTOR {

/// Second-order partial derivatives of RNEA w.r.t. (q, v, a), with the first-order ones.
///
/// tau is linear in a and at most quadratic in v, so the blocks that are not identically zero
/// are d2tau/dq2, d2tau/dq dv, d2tau/dv2 and d2tau/dq da (d2tau/da2 = d2tau/dv da = 0).
///
/// Method: the first-order directional recursion of RneaDerivatives is differentiated once
/// more, for each pair of directions, by the product rule applied to every step of the
/// recursion (the second-order identities d2/dq_k2 (X_k^-1 m) = S_k x (S_k x X_k^-1 m) and its
/// force dual; cf. Singh, Russell and Wensing, "Efficient analytical derivatives of rigid-body
/// dynamics using spatial vector algebra", RA-L 2022). A pair of directions only touches the
/// bodies below both joints.
class RneaSecondDerivatives : public RneaDerivatives {
  public:
    explicit RneaSecondDerivatives(std::shared_ptr<const Model> model);

    /// Fills tau, the first derivatives and the full second-order tensors below.
    void compute(const VecX& q, const VecX& v, const VecX& a);

    /// Fills tau, the first derivatives and the Hessian blocks of lambda^T tau below
    /// (without forming the tensors). lambda has dim nv.
    void compute_weighted(const VecX& q, const VecX& v, const VecX& a, const VecX& lambda);

    /// Full tensors, one nv x nv matrix per joint j (vectors of dim nv):
    /// d2tau_dq2[j](k, m) = d2 tau_j / dq_k dq_m, d2tau_dqdv[j](k, m) = d2 tau_j / dq_k dv_m,
    /// d2tau_dv2[j](k, m) = d2 tau_j / dv_k dv_m, d2tau_dqda[j](k, m) = d2 tau_j / dq_k da_m.
    std::vector<MatX> d2tau_dq2, d2tau_dqdv, d2tau_dv2, d2tau_dqda;

    /// Hessian blocks of lambda^T tau, nv x nv each: H_qq(k, m) = d2/dq_k dq_m,
    /// H_qv(k, m) = d2/dq_k dv_m, H_vv, H_qa(k, m) = d2/dq_k da_m (H_aa = H_va = 0).
    MatX H_qq, H_qv, H_vv, H_qa;

  protected:
    /// Second derivative of tau along directions d1, d2 (see RneaDerivatives::at): into out, or,
    /// when weighted, returned as lambda^T d2tau using Lambda_ (no backward pass).
    double second_order_pair(int d1, int d2, const VecX& v, VecX& out, bool weighted);

    std::vector<Vec6> ev_, ea_, eF_;  // per body, for one pair
    VecX lambda_;
    std::vector<Vec6> Lambda_;  // body velocities for joint rates lambda (body frames)
    VecX pair_;
};

}  // namespace RAPTOR

#endif
