#include "RneaSecondDerivatives.h"

#include <algorithm>

#include "JointTransforms.h"

namespace RAPTOR {

RneaSecondDerivatives::RneaSecondDerivatives(std::shared_ptr<const Model> model_in)
    : RneaDerivatives(std::move(model_in)) {
    for (auto* tensor : {&d2tau_dq2, &d2tau_dqdv, &d2tau_dv2, &d2tau_dqda}) {
        tensor->assign(nv_, MatX::Zero(nv_, nv_));
    }
    H_qq = MatX::Zero(nv_, nv_);
    H_qv = MatX::Zero(nv_, nv_);
    H_vv = MatX::Zero(nv_, nv_);
    H_qa = MatX::Zero(nv_, nv_);
    if (mimic_) {
        for (auto* tensor : {&d2_qq_b_, &d2_qv_b_, &d2_vv_b_, &d2_qa_b_}) {
            tensor->assign(n_, MatX::Zero(n_, n_));
        }
        H_qq_b_ = H_qv_b_ = H_vv_b_ = H_qa_b_ = MatX::Zero(n_, n_);
        grad_q_b_ = grad_v_b_ = grad_a_b_ = lambda_b_ = VecX::Zero(n_);
    }
    ev_.assign(n_, Vec6::Zero());
    ea_.assign(n_, Vec6::Zero());
    eF_.assign(n_, Vec6::Zero());
    const size_t size = static_cast<size_t>(3 * n_ * n_);
    for (auto* vectors : {&dv_, &da_, &dF_, &Udv_, &Uda_}) {
        vectors->assign(size, Vec6::Zero());
    }
    pair_ = VecX::Zero(n_);
    grad_q = VecX::Zero(nv_);
    grad_v = VecX::Zero(nv_);
    grad_a = VecX::Zero(nv_);
    for (auto* vectors : {&Lambda_, &ell_, &Pc_, &Wc_}) {
        vectors->assign(n_, Vec6::Zero());
    }
    Dc_.resize(n_);
}

void RneaSecondDerivatives::body_frame_directions(const VecX& v) {
    const std::vector<int>& parents = model->parents();
    for (int d = 0; d < 3 * n_; d++) {
        const int kind = d / n_;  // 0: q, 1: v, 2: a
        const int k = d % n_;
        // Bodies before k in tree order are not in k's subtree: nothing moves there.
        for (int i = 0; i < k; i++) {
            dv_[at(d, i)].setZero();
            da_[at(d, i)].setZero();
            dF_[at(d, i)].setZero();
            Udv_[at(d, i)].setZero();
            Uda_[at(d, i)].setZero();
        }
        for (int i = k; i < n_; i++) {
            const int p = parents[i];
            const Vec6& S = S_[i];
            const SpatialInertia& I = inertia_[i];
            Vec6& Udv = Udv_[at(d, i)];
            Vec6& Uda = Uda_[at(d, i)];
            const bool inside = p >= k;  // the parent is in k's subtree
            if (kind == 2) {
                // An acceleration direction moves nothing: dv = 0, df = I da (a column of M).
                Udv.setZero();
                Uda = inside ? X_[i].inverse_act_motion(da_[at(d, p)]) : Vec6::Zero();
                Vec6 da = Uda;
                if (i == k) {
                    da += S;
                }
                dv_[at(d, i)].setZero();
                da_[at(d, i)] = da;
                dF_[at(d, i)] = I * da;
                continue;
            }
            if (inside) {
                Udv = X_[i].inverse_act_motion(dv_[at(d, p)]);
                Uda = X_[i].inverse_act_motion(da_[at(d, p)]);
            } else {
                Udv.setZero();
                Uda.setZero();
            }
            Vec6 dv = Udv, da = Uda;
            if (i == k) {
                if (kind == 0) {
                    dv -= cross_motion(S, Uv_[i]);
                    da -= cross_motion(S, Ua_[i]);
                } else {
                    dv += S;
                    da += cross_motion(v_[i], S);
                }
            }
            da += cross_motion(dv, S * v(i));
            dv_[at(d, i)] = dv;
            da_[at(d, i)] = da;
            dF_[at(d, i)] = I * da + cross_force(dv, Iv_[i]) + cross_force(v_[i], I * dv);
        }
        for (int i = n_ - 1; i >= 0; i--) {
            const Vec6& dF = dF_[at(d, i)];
            const double dtau = S_[i].dot(dF);
            if (kind == 0) {
                dtau_dq(i, k) = dtau;
            } else if (kind == 1) {
                dtau_dv(i, k) = dtau;
            } else {
                dtau_da(i, k) = dtau;
            }
            const int p = parents[i];
            if (p >= 0) {
                Vec6 G = dF;
                if (kind == 0 && i == k) {
                    G += cross_force(S_[i], F_[i]);
                }
                dF_[at(d, p)] += X_[i].act_force(G);
            }
        }
    }
}

void RneaSecondDerivatives::map_tensor(const std::vector<MatX>& body,
                                       std::vector<MatX>& out) const {
    const std::vector<int>& dof = model->body_dofs();
    const VecX& k = model->body_multipliers();
    for (MatX& T : out) {
        T.setZero();
    }
    for (int b = 0; b < n_; b++) {
        MatX& T = out[dof[b]];
        for (int d = 0; d < n_; d++) {
            for (int c = 0; c < n_; c++) {
                T(dof[c], dof[d]) += k(b) * k(c) * k(d) * body[b](c, d);
            }
        }
    }
}

void RneaSecondDerivatives::second_order_pair(int d1, int d2, const VecX& v, VecX& out) {
    const std::vector<int>& parents = model->parents();
    const int kind1 = d1 / n_, k1 = d1 % n_;
    const int kind2 = d2 / n_, k2 = d2 % n_;
    // Only bodies in both joints' subtrees move along both directions.
    const int first = std::max(k1, k2);
    for (int i = 0; i < first; i++) {
        ev_[i].setZero();
        ea_[i].setZero();
        eF_[i].setZero();
    }
    for (int i = first; i < n_; i++) {
        const int p = parents[i];
        const Vec6& S = S_[i];
        Vec6 ev = Vec6::Zero(), ea = Vec6::Zero();
        if (p >= first) {
            ev = X_[i].inverse_act_motion(ev_[p]);
            ea = X_[i].inverse_act_motion(ea_[p]);
        }
        const bool q1 = kind1 == 0 && k1 == i, q2 = kind2 == 0 && k2 == i;
        if (q1) {
            ev -= cross_motion(S, Udv_[at(d2, i)]);
            ea -= cross_motion(S, Uda_[at(d2, i)]);
        }
        if (q2) {
            ev -= cross_motion(S, Udv_[at(d1, i)]);
            ea -= cross_motion(S, Uda_[at(d1, i)]);
        }
        if (q1 && q2) {
            ev += cross_motion(S, cross_motion(S, Uv_[i]));
            ea += cross_motion(S, cross_motion(S, Ua_[i]));
        }
        ea += cross_motion(ev, S * v(i));
        if (kind1 == 1 && k1 == i) {
            ea += cross_motion(dv_[at(d2, i)], S);
        }
        if (kind2 == 1 && k2 == i) {
            ea += cross_motion(dv_[at(d1, i)], S);
        }
        const SpatialInertia& I = inertia_[i];
        const Vec6& dv1 = dv_[at(d1, i)];
        const Vec6& dv2 = dv_[at(d2, i)];
        ev_[i] = ev;
        ea_[i] = ea;
        eF_[i] = I * ea + cross_force(ev, Iv_[i]) + cross_force(v_[i], I * ev) +
                 cross_force(dv1, I * dv2) + cross_force(dv2, I * dv1);
    }
    for (int i = n_ - 1; i >= 0; i--) {
        out(i) = S_[i].dot(eF_[i]);
        const int p = parents[i];
        if (p < 0) {
            continue;
        }
        Vec6 G = eF_[i];
        const bool q1 = kind1 == 0 && k1 == i, q2 = kind2 == 0 && k2 == i;
        if (q1) {
            G += cross_force(S_[i], dF_[at(d2, i)]);
        }
        if (q2) {
            G += cross_force(S_[i], dF_[at(d1, i)]);
        }
        if (q1 && q2) {
            G += cross_force(S_[i], cross_force(S_[i], F_[i]));
        }
        eF_[p] += X_[i].act_force(G);
    }
}

void RneaSecondDerivatives::compute(const VecX& q, const VecX& v, const VecX& a) {
    check_inputs("RneaSecondDerivatives::compute", q, v, a);
    const BodyInputs body = to_bodies(q, v, a);
    if (mimic_) {
        swap_body_buffers();  // the passes below fill body-level results
    }
    rigid_body_pass(body.q, body.v, body.a);
    body_frame_directions(body.v);
    const int n = n_;
    for (int k = 0; k < n; k++) {
        for (int m = 0; m < n; m++) {
            if (m >= k) {
                second_order_pair(k, m, body.v, pair_);  // (q_k, q_m)
                for (int j = 0; j < n; j++) {
                    d2tau_dq2[j](k, m) = d2tau_dq2[j](m, k) = pair_(j);
                }
                second_order_pair(n + k, n + m, body.v, pair_);  // (v_k, v_m)
                for (int j = 0; j < n; j++) {
                    d2tau_dv2[j](k, m) = d2tau_dv2[j](m, k) = pair_(j);
                }
            }
            second_order_pair(k, n + m, body.v, pair_);  // (q_k, v_m)
            for (int j = 0; j < n; j++) {
                d2tau_dqdv[j](k, m) = pair_(j);
            }
            second_order_pair(k, 2 * n + m, body.v, pair_);  // (q_k, a_m)
            for (int j = 0; j < n; j++) {
                d2tau_dqda[j](k, m) = pair_(j);
            }
        }
    }
    if (mimic_) {
        swap_body_buffers();
        map_to_dofs();
        map_tensor(d2_qq_b_, d2tau_dq2);
        map_tensor(d2_qv_b_, d2tau_dqdv);
        map_tensor(d2_vv_b_, d2tau_dv2);
        map_tensor(d2_qa_b_, d2tau_dqda);
    }
    add_joint_terms(v, a);
    add_joint_term_derivatives();
}

void RneaSecondDerivatives::compute_weighted(const VecX& q, const VecX& v, const VecX& a,
                                             const VecX& lambda) {
    check_inputs("RneaSecondDerivatives::compute_weighted", q, v, a);
    check_size("RneaSecondDerivatives::compute_weighted", "lambda", lambda.size(), nv_);
    const BodyInputs body = to_bodies(q, v, a);
    world_forward_pass(body.q, body.v, body.a);
    if (mimic_) {
        body_rates(*model, lambda, lambda_b_);
    }
    const VecX& weight = mimic_ ? lambda_b_ : lambda;  // body level
    if (mimic_) {
        swap_body_buffers();  // the passes below fill body-level results
    }
    const std::vector<int>& parents = model->parents();
    // lambda^T tau = sum_p Lambda_p . f_p: the per-body parts of P = sum I Lambda,
    // W = sum B^T Lambda and D = sum dI/dt along Lambda, before they are summed up the tree.
    for (int i = 0; i < n_; i++) {
        const int p = parents[i];
        Lambda_[i] = Sw_[i] * weight(i);
        if (p >= 0) {
            Lambda_[i] += Lambda_[p];
        }
        ell_[i] = cross_motion(Lambda_[i], Sw_[i]);
        Pc_[i] = Yc_[i] * Lambda_[i];
        Wc_[i] = apply_B_transpose(i, Lambda_[i]);
        Dc_[i] = Yc_[i].rate(Lambda_[i]);
    }
    for (int i = n_ - 1; i >= 0; i--) {
        // The composites of i are complete here: its whole subtree has been added.
        const Vec6& S = Sw_[i];
        const Vec6 &F = Fc_[i], &P = Pc_[i], &W = Wc_[i];
        tau(i) = S.dot(F);
        grad_q(i) = ell_[i].dot(F) + c_[i].dot(P) + psi_[i].dot(W);
        grad_v(i) = S.dot(W) + 2.0 * psi_[i].dot(P);
        grad_a(i) = S.dot(P);
        // Derivatives of the subtree composites F, P, W w.r.t. joint i's own q_i, v_i, a_i.
        const Vec6 dF_dq = cross_force(S, F) + Yc_[i] * c_[i] + apply_B(i, psi_[i]);
        const Vec6 dF_dv = apply_B(i, S) + 2.0 * (Yc_[i] * psi_[i]);
        const Vec6 dF_da = Yc_[i] * S;
        const Vec6 S_cross_P = cross_force(S, P);
        const Vec6 dP_dq = S_cross_P + Yc_[i] * ell_[i];
        const Vec6 dW_dq = cross_force(S, W) + apply_B_transpose(i, ell_[i]) +
                           cross_force(psi_[i], P) - Dc_[i] * psi_[i];
        const Vec6 dW_dv = S_cross_P - Dc_[i] * S;
        // lambda^T tau depends on an ancestor k (or k = i) only through ell_k, c_k, psi_k, S_k
        // and on i's subtree only through F, P, W: each entry is a few dot products.
        for (int k = i; k >= 0; k = parents[k]) {
            const double qq = ell_[k].dot(dF_dq) + c_[k].dot(dP_dq) + psi_[k].dot(dW_dq);
            H_qq(k, i) = H_qq(i, k) = qq;
            H_qv(k, i) = ell_[k].dot(dF_dv) + psi_[k].dot(dW_dv);
            H_vv(k, i) = H_vv(i, k) = Sw_[k].dot(dW_dv);
            H_qa(k, i) = ell_[k].dot(dF_da);
            if (k != i) {
                H_qv(i, k) = Sw_[k].dot(dW_dq) + 2.0 * psi_[k].dot(dP_dq);
                H_qa(i, k) = Sw_[k].dot(dP_dq);
            }
        }
        const int p = parents[i];
        if (p >= 0) {
            Pc_[p] += P;
            Wc_[p] += W;
            Dc_[p] += Dc_[i];
        }
        accumulate_into_parent(i);
    }
    if (mimic_) {
        swap_body_buffers();
        dof_vector(*model, tau_b_, tau);
        dof_vector(*model, grad_q_b_, grad_q);
        dof_vector(*model, grad_v_b_, grad_v);
        dof_vector(*model, grad_a_b_, grad_a);
        dof_matrix(*model, H_qq_b_, H_qq);
        dof_matrix(*model, H_qv_b_, H_qv);
        dof_matrix(*model, H_vv_b_, H_vv);
        dof_matrix(*model, H_qa_b_, H_qa);
    }
    add_joint_terms(v, a);
    for (int i = 0; i < nv_; i++) {
        grad_v(i) += model->damping()(i) * lambda(i);
        grad_a(i) += model->armature()(i) * lambda(i);
    }
}

}  // namespace RAPTOR
