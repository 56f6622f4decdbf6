#include "Rnea.h"

#include "JointTransforms.h"

namespace RAPTOR {

Rnea::Rnea(std::shared_ptr<const Model> model_in) : model(std::move(model_in)) {
    if (!model) {
        throw RaptorError("Rnea: model is null");
    }
    n_ = model->nb();
    nv_ = model->nv();
    mimic_ = model->has_mimic_joints();
    tau = VecX::Zero(nv_);
    if (mimic_) {
        q_b_ = v_b_ = a_b_ = tau_b_ = VecX::Zero(n_);
    }
    S_.resize(n_);
    inertia_.resize(n_);
    for (int i = 0; i < n_; i++) {
        S_[i] = motion_subspace(*model, i);
        inertia_[i] = SpatialInertia(model->inertias()[i]);
    }
    a_base_.head<3>().setZero();
    a_base_.tail<3>() = -model->gravity();
    X_.resize(n_);
    v_.resize(n_);
    a_.resize(n_);
    Uv_.resize(n_);
    Ua_.resize(n_);
    F_.resize(n_);
    Iv_.resize(n_);
}

void Rnea::check_inputs(const char* who, const VecX& q, const VecX& v, const VecX& a) const {
    check_size(who, "q", q.size(), nv_);
    check_size(who, "v", v.size(), nv_);
    check_size(who, "a", a.size(), nv_);
}

Rnea::BodyInputs Rnea::to_bodies(const VecX& q, const VecX& v, const VecX& a) {
    if (!mimic_) {
        return BodyInputs{q, v, a};
    }
    body_positions(*model, q, q_b_);
    body_rates(*model, v, v_b_);
    body_rates(*model, a, a_b_);
    return BodyInputs{q_b_, v_b_, a_b_};
}

void Rnea::rigid_body_pass(const VecX& q, const VecX& v, const VecX& a) {
    const std::vector<int>& parents = model->parents();
    for (int i = 0; i < n_; i++) {
        X_[i] = joint_transform(*model, i, q(i));
        const int p = parents[i];
        if (p < 0) {
            Uv_[i].setZero();
            Ua_[i] = X_[i].inverse_act_motion(a_base_);
        } else {
            Uv_[i] = X_[i].inverse_act_motion(v_[p]);
            Ua_[i] = X_[i].inverse_act_motion(a_[p]);
        }
        v_[i] = Uv_[i] + S_[i] * v(i);
        a_[i] = Ua_[i] + S_[i] * a(i) + cross_motion(v_[i], S_[i] * v(i));
        Iv_[i] = inertia_[i] * v_[i];
        F_[i] = inertia_[i] * a_[i] + cross_force(v_[i], Iv_[i]);
    }
    for (int i = n_ - 1; i >= 0; i--) {
        tau(i) = S_[i].dot(F_[i]);
        const int p = parents[i];
        if (p >= 0) {
            F_[p] += X_[i].act_force(F_[i]);
        }
    }
}

void Rnea::add_joint_terms(const VecX& v, const VecX& a) {
    for (int i = 0; i < nv_; i++) {
        tau(i) += model->damping()(i) * v(i) + model->armature()(i) * a(i) +
                  model->friction()(i) * sign(v(i));
    }
}

void Rnea::compute(const VecX& q, const VecX& v, const VecX& a) {
    check_inputs("Rnea::compute", q, v, a);
    const BodyInputs body = to_bodies(q, v, a);
    if (mimic_) {
        swap_body_buffers();
    }
    rigid_body_pass(body.q, body.v, body.a);
    if (mimic_) {
        swap_body_buffers();
        dof_vector(*model, tau_b_, tau);
    }
    add_joint_terms(v, a);
}

void Rnea::set_body_parameters(const VecX& p) {
    check_size("Rnea::set_body_parameters", "parameters", p.size(), 10 * n_);
    for (int i = 0; i < n_; i++) {
        SpatialInertia& I = inertia_[i];
        I.mass = p(10 * i);
        I.h = p.segment<3>(10 * i + 1);
        I.I_origin << p(10 * i + 4), p(10 * i + 5), p(10 * i + 6), p(10 * i + 5), p(10 * i + 7),
            p(10 * i + 8), p(10 * i + 6), p(10 * i + 8), p(10 * i + 9);
    }
}

VecX rnea(std::shared_ptr<const Model> model, const VecX& q, const VecX& v, const VecX& a) {
    Rnea solver(std::move(model));
    solver.compute(q, v, a);
    return solver.tau;
}

}  // namespace RAPTOR
