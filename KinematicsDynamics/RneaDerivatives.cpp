#include "RneaDerivatives.h"

namespace RAPTOR {

RneaDerivatives::RneaDerivatives(std::shared_ptr<const Model> model_in)
    : Rnea(std::move(model_in)) {
    dtau_dq = MatX::Zero(n_, n_);
    dtau_dv = MatX::Zero(n_, n_);
    dtau_da = MatX::Zero(n_, n_);
    const size_t size = static_cast<size_t>(3 * n_ * n_);
    dv_.assign(size, Vec6::Zero());
    da_.assign(size, Vec6::Zero());
    dF_.assign(size, Vec6::Zero());
    Udv_.assign(size, Vec6::Zero());
    Uda_.assign(size, Vec6::Zero());
}

void RneaDerivatives::compute(const VecX& q, const VecX& v, const VecX& a) {
    check_inputs("RneaDerivatives::compute", q, v, a);
    rigid_body_pass(q, v, a);
    add_joint_terms(v, a);
    first_order_pass(v);
}

void RneaDerivatives::first_order_pass(const VecX& v) {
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
    for (int i = 0; i < n_; i++) {
        dtau_dv(i, i) += model->damping()(i);
        dtau_da(i, i) += model->armature()(i);
    }
}

}  // namespace RAPTOR
