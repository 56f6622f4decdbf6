#include "RneaSecondDerivatives.h"

#include <algorithm>

namespace RAPTOR {

RneaSecondDerivatives::RneaSecondDerivatives(std::shared_ptr<const Model> model_in)
    : RneaDerivatives(std::move(model_in)) {
    for (auto* tensor : {&d2tau_dq2, &d2tau_dqdv, &d2tau_dv2, &d2tau_dqda}) {
        tensor->assign(n_, MatX::Zero(n_, n_));
    }
    H_qq = MatX::Zero(n_, n_);
    H_qv = MatX::Zero(n_, n_);
    H_vv = MatX::Zero(n_, n_);
    H_qa = MatX::Zero(n_, n_);
    ev_.assign(n_, Vec6::Zero());
    ea_.assign(n_, Vec6::Zero());
    eF_.assign(n_, Vec6::Zero());
    pair_ = VecX::Zero(n_);
    lambda_ = VecX::Zero(n_);
    Lambda_.assign(n_, Vec6::Zero());
}

double RneaSecondDerivatives::second_order_pair(int d1, int d2, const VecX& v, VecX& out,
                                                bool weighted) {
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
    if (weighted) {
        // lambda^T d2tau = sum_j Lambda_j . d2f_j plus, at the pair's own q joints, the parent's
        // Lambda seen in that body against the extra force terms of the way back (the backward
        // pass folded into Lambda, the velocity of each body for joint rates lambda).
        double sum = 0.0;
        for (int i = first; i < n_; i++) {
            sum += Lambda_[i].dot(eF_[i]);
        }
        const auto parent_lambda = [&](int i) { return Vec6(Lambda_[i] - S_[i] * lambda_(i)); };
        if (kind1 == 0) {
            sum += parent_lambda(k1).dot(cross_force(S_[k1], dF_[at(d2, k1)]));
        }
        if (kind2 == 0) {
            sum += parent_lambda(k2).dot(cross_force(S_[k2], dF_[at(d1, k2)]));
        }
        if (kind1 == 0 && kind2 == 0 && k1 == k2) {
            sum += parent_lambda(k1).dot(cross_force(S_[k1], cross_force(S_[k1], F_[k1])));
        }
        return sum;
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
    return 0.0;
}

void RneaSecondDerivatives::compute(const VecX& q, const VecX& v, const VecX& a) {
    check_inputs("RneaSecondDerivatives::compute", q, v, a);
    rigid_body_pass(q, v, a);
    add_joint_terms(v, a);
    first_order_pass(v);
    const int n = n_;
    for (int k = 0; k < n; k++) {
        for (int m = 0; m < n; m++) {
            if (m >= k) {
                second_order_pair(k, m, v, pair_, false);  // (q_k, q_m)
                for (int j = 0; j < n; j++) {
                    d2tau_dq2[j](k, m) = d2tau_dq2[j](m, k) = pair_(j);
                }
                second_order_pair(n + k, n + m, v, pair_, false);  // (v_k, v_m)
                for (int j = 0; j < n; j++) {
                    d2tau_dv2[j](k, m) = d2tau_dv2[j](m, k) = pair_(j);
                }
            }
            second_order_pair(k, n + m, v, pair_, false);  // (q_k, v_m)
            for (int j = 0; j < n; j++) {
                d2tau_dqdv[j](k, m) = pair_(j);
            }
            second_order_pair(k, 2 * n + m, v, pair_, false);  // (q_k, a_m)
            for (int j = 0; j < n; j++) {
                d2tau_dqda[j](k, m) = pair_(j);
            }
        }
    }
}

void RneaSecondDerivatives::compute_weighted(const VecX& q, const VecX& v, const VecX& a,
                                             const VecX& lambda) {
    check_inputs("RneaSecondDerivatives::compute_weighted", q, v, a);
    check_size("RneaSecondDerivatives::compute_weighted", "lambda", lambda.size(), n_);
    rigid_body_pass(q, v, a);
    add_joint_terms(v, a);
    first_order_pass(v);
    lambda_ = lambda;
    for (int i = 0; i < n_; i++) {
        const int p = model->parents()[i];
        Lambda_[i] = S_[i] * lambda(i);
        if (p >= 0) {
            Lambda_[i] += X_[i].inverse_act_motion(Lambda_[p]);
        }
    }
    const int n = n_;
    for (int k = 0; k < n; k++) {
        for (int m = 0; m < n; m++) {
            if (m >= k) {
                H_qq(k, m) = H_qq(m, k) = second_order_pair(k, m, v, pair_, true);
                H_vv(k, m) = H_vv(m, k) = second_order_pair(n + k, n + m, v, pair_, true);
            }
            H_qv(k, m) = second_order_pair(k, n + m, v, pair_, true);
            H_qa(k, m) = second_order_pair(k, 2 * n + m, v, pair_, true);
        }
    }
}

}  // namespace RAPTOR
