#include "RneaDerivatives.h"

#include "JointTransforms.h"

namespace RAPTOR {

RneaDerivatives::RneaDerivatives(std::shared_ptr<const Model> model_in)
    : Rnea(std::move(model_in)) {
    // Entries of joints on different branches are structurally zero: set once, never written.
    dtau_dq = MatX::Zero(nv_, nv_);
    dtau_dv = MatX::Zero(nv_, nv_);
    dtau_da = MatX::Zero(nv_, nv_);
    if (mimic_) {
        dq_b_ = dv_b_ = da_b_ = MatX::Zero(n_, n_);
    }
    subtree_end_.assign(n_, 0);
    for (int i = n_ - 1; i >= 0; i--) {
        subtree_end_[i] = std::max(subtree_end_[i], i + 1);
        const int p = model->parents()[i];
        if (p >= 0) {
            subtree_end_[p] = std::max(subtree_end_[p], subtree_end_[i]);
        }
    }
    Xw_.resize(n_);
    for (auto* vectors : {&Sw_, &vw_, &aw_, &psi_, &c_, &momentum_c_, &Fc_, &y_, &b_}) {
        vectors->assign(n_, Vec6::Zero());
    }
    Yc_.resize(n_);
    rate_c_.resize(n_);
}

void RneaDerivatives::world_forward_pass(const VecX& q, const VecX& v, const VecX& a) {
    const std::vector<int>& parents = model->parents();
    // The "world" frame is the base frame moved to the centroid of the joint origins: any
    // fixed frame gives the same results, and short lever arms round less (the moments about a
    // far origin are large and cancel; this halves to thirds the rounding of M and dtau/dv).
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int i = 0; i < n_; i++) {
        const int p = parents[i];
        const Transform X = joint_transform(*model, i, q(i));
        Xw_[i] = p < 0 ? X : Xw_[p] * X;
        centroid += Xw_[i].p;
    }
    centroid /= n_;
    for (int i = 0; i < n_; i++) {
        Xw_[i].p -= centroid;
        const int p = parents[i];
        Vec6& S = Sw_[i];
        const Eigen::Vector3d axis = Xw_[i].R * model->joint_axes()[i];
        if (model->joint_types()[i] == JointType::Prismatic) {
            S << Eigen::Vector3d::Zero(), axis;
        } else {
            S << axis, Xw_[i].p.cross(axis);
        }
        const Vec6 v_parent = p < 0 ? Vec6::Zero() : vw_[p];
        const Vec6& a_parent = p < 0 ? a_base_ : aw_[p];
        psi_[i] = cross_motion(v_parent, S);
        c_[i] = cross_motion(a_parent, S) + cross_motion(v_parent, psi_[i]);
        vw_[i] = v_parent + S * v(i);
        aw_[i] = a_parent + S * a(i) + psi_[i] * v(i);
        Yc_[i] = inertia_[i].expressed_in_parent(Xw_[i]);
        momentum_c_[i] = Yc_[i] * vw_[i];
        Fc_[i] = Yc_[i] * aw_[i] + cross_force(vw_[i], momentum_c_[i]);
        rate_c_[i] = Yc_[i].rate(vw_[i]);
    }
}

void RneaDerivatives::accumulate_into_parent(int i) {
    const int p = model->parents()[i];
    if (p < 0) {
        return;
    }
    Yc_[p] += Yc_[i];
    rate_c_[p] += rate_c_[i];
    momentum_c_[p] += momentum_c_[i];
    Fc_[p] += Fc_[i];
}

Vec6 RneaDerivatives::apply_B(int i, const Vec6& x) const {
    return rate_c_[i] * x + cross_force(x, momentum_c_[i]);
}

Vec6 RneaDerivatives::apply_B_transpose(int i, const Vec6& y) const {
    // (x x* h) . y = x . H^T y with H^T y = (h_n x y_n + h_f x y_f, h_f x y_n).
    const Vec6& h = momentum_c_[i];
    Vec6 out = rate_c_[i] * y;
    out.head<3>() += h.head<3>().cross(y.head<3>()) + h.tail<3>().cross(y.tail<3>());
    out.tail<3>() += h.tail<3>().cross(y.head<3>());
    return out;
}

void RneaDerivatives::map_to_dofs() {
    dof_vector(*model, tau_b_, tau);
    dof_matrix(*model, dq_b_, dtau_dq);
    dof_matrix(*model, dv_b_, dtau_dv);
    dof_matrix(*model, da_b_, dtau_da);
}

void RneaDerivatives::add_joint_term_derivatives() {
    for (int i = 0; i < nv_; i++) {
        dtau_dv(i, i) += model->damping()(i);
        dtau_da(i, i) += model->armature()(i);
    }
}

void RneaDerivatives::compute(const VecX& q, const VecX& v, const VecX& a) {
    check_inputs("RneaDerivatives::compute", q, v, a);
    const BodyInputs body = to_bodies(q, v, a);
    world_forward_pass(body.q, body.v, body.a);
    const std::vector<int>& parents = model->parents();
    if (mimic_) {
        swap_body_buffers();  // the loop below fills body-level results
    }
    for (int i = n_ - 1; i >= 0; i--) {
        // The composites of i are complete here: its whole subtree has been added.
        const Vec6& S = Sw_[i];
        tau(i) = S.dot(Fc_[i]);
        y_[i] = Yc_[i] * S;
        b_[i] = apply_B_transpose(i, S);
        const Vec6 two_psi = 2.0 * psi_[i];
        for (int k = i; k < subtree_end_[i]; k++) {
            dtau_dq(k, i) = y_[k].dot(c_[i]) + b_[k].dot(psi_[i]);
            dtau_dv(k, i) = y_[k].dot(two_psi) + b_[k].dot(S);
        }
        dtau_da(i, i) = S.dot(y_[i]);
        if (parents[i] >= 0) {
            const Vec6 dF_dq = cross_force(S, Fc_[i]) + Yc_[i] * c_[i] + apply_B(i, psi_[i]);
            const Vec6 dF_dv = apply_B(i, S) + Yc_[i] * two_psi;
            for (int j = parents[i]; j >= 0; j = parents[j]) {
                dtau_dq(j, i) = Sw_[j].dot(dF_dq);
                dtau_dv(j, i) = Sw_[j].dot(dF_dv);
                dtau_da(j, i) = dtau_da(i, j) = Sw_[j].dot(y_[i]);
            }
        }
        accumulate_into_parent(i);
    }
    if (mimic_) {
        swap_body_buffers();
        map_to_dofs();
    }
    add_joint_terms(v, a);
    add_joint_term_derivatives();
}

}  // namespace RAPTOR
