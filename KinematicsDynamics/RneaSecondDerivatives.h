#ifndef RAPTOR_RNEA_SECOND_DERIVATIVES_H
#define RAPTOR_RNEA_SECOND_DERIVATIVES_H

#include "RneaDerivatives.h"

namespace RAPTOR {

/// Second-order partial derivatives of RNEA w.r.t. (q, v, a).
///
/// tau is linear in a and at most quadratic in v, so the blocks that are not identically zero
/// are d2tau/dq2, d2tau/dq dv, d2tau/dv2 and d2tau/dq da (d2tau/da2 = d2tau/dv da = 0).
///
/// compute() forms the full tensors: the body-frame first-order directional recursion is
/// differentiated once more, for each pair of directions, by the product rule applied to every
/// step (the second-order identities d2/dq_k2 (X_k^-1 m) = S_k x (S_k x X_k^-1 m) and its force
/// dual; cf. Singh, Russell and Wensing, "Efficient analytical derivatives of rigid-body dynamics
/// using spatial vector algebra", RA-L 2022). O(nv^3): a pair only touches the bodies below both.
///
/// compute_weighted() never forms them. In the world frame (see RneaDerivatives)
/// lambda^T tau = sum_p Lambda_p . f_p, with Lambda_p the velocity of body p for joint rates
/// lambda, and its gradient is, per joint i,
///   d/dq_i = ell_i . F_i + c_i . P_i + psi_i . W_i,  d/dv_i = S_i . W_i + 2 psi_i . P_i,
///   d/da_i = S_i . P_i,
/// with ell_i = Lambda_i x S_i and the subtree sums P_i = sum I_p Lambda_p,
/// W_i = sum B_p^T Lambda_p. Differentiating once more w.r.t. joint i's own (q_i, v_i, a_i)
/// moves only F_i, P_i, W_i (by closed-form 6-vectors, using also D_i = sum dI_p/dt along
/// Lambda_p), so every Hessian entry of an ancestor-descendant pair is a few 6-vector dot
/// products: O(nv^2) after one forward and one backward pass.
///
/// With mimic joints both run on the bodies, with body weights G lambda for compute_weighted,
/// and are contracted by G on every index: d2tau_j/dx_k dx_m = sum G_bj G_ck G_dm
/// d2tau_body_b/dx_c dx_d (Model, JointTransforms.h).
class RneaSecondDerivatives : public RneaDerivatives {
  public:
    explicit RneaSecondDerivatives(std::shared_ptr<const Model> model);

    /// Fills tau, the first derivatives and the full second-order tensors below.
    void compute(const VecX& q, const VecX& v, const VecX& a);

    /// Fills tau, the gradient grad_q, grad_v, grad_a and the Hessian blocks H_qq, H_qv, H_vv,
    /// H_qa of lambda^T tau (not dtau_dq, dtau_dv, dtau_da, nor the tensors). lambda: dim nv.
    void compute_weighted(const VecX& q, const VecX& v, const VecX& a, const VecX& lambda);

    /// Full tensors, one nv x nv matrix per joint j (vectors of dim nv):
    /// d2tau_dq2[j](k, m) = d2 tau_j / dq_k dq_m, d2tau_dqdv[j](k, m) = d2 tau_j / dq_k dv_m,
    /// d2tau_dv2[j](k, m) = d2 tau_j / dv_k dv_m, d2tau_dqda[j](k, m) = d2 tau_j / dq_k da_m.
    std::vector<MatX> d2tau_dq2, d2tau_dqdv, d2tau_dv2, d2tau_dqda;

    /// Hessian blocks of lambda^T tau, nv x nv each: H_qq(k, m) = d2/dq_k dq_m,
    /// H_qv(k, m) = d2/dq_k dv_m, H_vv, H_qa(k, m) = d2/dq_k da_m (H_aa = H_va = 0).
    MatX H_qq, H_qv, H_vv, H_qa;
    /// Gradient of lambda^T tau, dim nv each: dtau_dq^T lambda, dtau_dv^T lambda,
    /// dtau_da^T lambda.
    VecX grad_q, grad_v, grad_a;

  protected:
    /// The body-frame first-order directional pass (3 nv directions), which the tensors
    /// differentiate once more; also fills dtau_dq, dtau_dv, dtau_da.
    void body_frame_directions(const VecX& v);
    /// Index of the per-body workspace of direction d (0 <= d < 3 nv: q_k, v_k, a_k) at body i.
    int at(int d, int i) const { return d * n_ + i; }
    /// Second derivative of tau along directions d1, d2 into out.
    void second_order_pair(int d1, int d2, const VecX& v, VecX& out);

    // First-order directional quantities, per direction and body (body frames).
    std::vector<Vec6> dv_, da_, dF_;
    std::vector<Vec6> Udv_, Uda_;     // the parent's part of dv, da seen in body i
    std::vector<Vec6> ev_, ea_, eF_;  // per body, for one pair
    VecX pair_;
    // compute_weighted, world frame, per body: Lambda_i, ell_i = Lambda_i x S_i, and the
    // per-body parts, then subtree sums, of P, W and D.
    std::vector<Vec6> Lambda_, ell_, Pc_, Wc_;
    std::vector<SpatialInertia> Dc_;
    // Body-level tensors, Hessians and gradients, with mimic joints only; lambda_b_ = G lambda.
    std::vector<MatX> d2_qq_b_, d2_qv_b_, d2_vv_b_, d2_qa_b_;
    MatX H_qq_b_, H_qv_b_, H_vv_b_, H_qa_b_;
    VecX grad_q_b_, grad_v_b_, grad_a_b_, lambda_b_;
    /// RneaDerivatives::swap_body_buffers, with the tensors, Hessians and gradients too.
    void swap_body_buffers() {
        RneaDerivatives::swap_body_buffers();
        d2tau_dq2.swap(d2_qq_b_);
        d2tau_dqdv.swap(d2_qv_b_);
        d2tau_dv2.swap(d2_vv_b_);
        d2tau_dqda.swap(d2_qa_b_);
        H_qq.swap(H_qq_b_);
        H_qv.swap(H_qv_b_);
        H_vv.swap(H_vv_b_);
        H_qa.swap(H_qa_b_);
        grad_q.swap(grad_q_b_);
        grad_v.swap(grad_v_b_);
        grad_a.swap(grad_a_b_);
    }
    /// T[j](k, m) = sum over bodies G_bj G_ck G_dm T_body[b](c, d).
    void map_tensor(const std::vector<MatX>& body, std::vector<MatX>& out) const;
};

}  // namespace RAPTOR

#endif
