#include "ForwardKinematics.h"

namespace RAPTOR {

ForwardKinematics::ForwardKinematics(std::shared_ptr<const Model> model_in,
                                     std::shared_ptr<Trajectories> traj_in,
                                     const std::string& frame_name, const Transform& offset,
                                     bool position_only_in, bool z_jacobians_in)
    : model(std::move(model_in)),
      traj(std::move(traj_in)),
      frame(model, frame_name, offset),
      position_only(position_only_in),
      z_jacobians(z_jacobians_in) {
    check_trajectory_joints("ForwardKinematics", traj.get(), model->nv(), model->name());
    const int N = traj->N, n = model->nv();
    position.resize(N);
    rotation.resize(N);
    pp_pq.resize(N);
    pw_pq.resize(N);
    for (int i = 0; i < N; i++) {
        position(i).setZero();
        rotation(i).setIdentity();
        pp_pq(i) = MatX::Zero(3, n);
        pw_pq(i) = MatX::Zero(3, n);
    }
    if (z_jacobians) {
        allocate_z_jacobians();
    }
    if (model->has_mimic_joints()) {
        body_pp_pq_.resize(N);
        body_pw_pq_.resize(N);
        for (int i = 0; i < N; i++) {
            body_pp_pq_(i) = MatX::Zero(3, model->nb());
            body_pw_pq_(i) = MatX::Zero(3, model->nb());
        }
    }
    jacobian_entries_ = MatX::Zero(9, n);
    scratch_ = traj->hessian_chain_rule_scratch();
}

void ForwardKinematics::allocate_z_jacobians() {
    const int N = traj->N, L = traj->varLength;
    pp_pz.resize(N);
    pw_pz.resize(N);
    pR_pz.resize(N);
    for (int i = 0; i < N; i++) {
        pp_pz(i) = MatX::Zero(3, L);
        pw_pz(i) = MatX::Zero(3, L);
        pR_pz(i) = MatX::Zero(9, L);
    }
}

void ForwardKinematics::compute(const VecX& z, bool compute_derivatives, bool compute_hessian) {
    compute_derivatives = compute_derivatives || compute_hessian;
    const int level = EvaluationCache::order(compute_derivatives, compute_hessian);
    // Linear trajectories have zero Hessians: never ask for (or store) them.
    traj->compute(z, compute_derivatives, compute_hessian && !traj->position_hessian_is_zero());
    // A cached evaluation without the z-Jacobians does not serve a call that wants them.
    const bool wants_chained = z_jacobians && compute_derivatives;
    if (cache_.up_to_date(z, level) && (cached_chained_ || !wants_chained)) {
        return;
    }
    cache_.invalidate();  // until this evaluation is stored
    const int N = traj->N, L = traj->varLength, n = model->nv();
    if ((wants_chained || compute_hessian) && pp_pz.size() == 0) {
        allocate_z_jacobians();
    }
    if (compute_hessian && pp_pz_pz.size() == 0) {
        pp_pz_pz.resize(3, N);
        pR_pz_pz.resize(9, N);
        for (int i = 0; i < N; i++) {
            for (int r = 0; r < 3; r++) {
                pp_pz_pz(r, i) = MatX::Zero(L, L);
            }
            for (int e = 0; e < 9; e++) {
                pR_pz_pz(e, i) = MatX::Zero(L, L);
            }
        }
    }
    const int count = instances_.empty() ? N : static_cast<int>(instances_.size());
    for (int index = 0; index < count; index++) {
        const int i = instances_.empty() ? index : instances_[index];
        frame.compute(traj->q(i), compute_derivatives, compute_hessian);
        position(i) = frame.position;
        rotation(i) = frame.rotation;
        if (!compute_derivatives) {
            continue;
        }
        pp_pq(i) = frame.jacobian_position;
        pw_pq(i) = frame.jacobian_rotation;
        if (body_pp_pq_.size() > 0) {
            body_pp_pq_(i) = frame.body_jacobian_position();
            body_pw_pq_(i) = frame.body_jacobian_rotation();
        }
        if (!z_jacobians && !compute_hessian) {
            continue;
        }
        traj->chain_rule(i, frame.jacobian_position, nullptr, nullptr, pp_pz(i));
        if (position_only) {
            if (compute_hessian) {
                chain_hessians(i, 3);
            }
            continue;
        }
        traj->chain_rule(i, frame.jacobian_rotation, nullptr, nullptr, pw_pz(i));
        // dR/dq_k = skew(w_k) R, column by column of R.
        for (int k = 0; k < n; k++) {
            const Eigen::Matrix3d dR =
                skew(Eigen::Vector3d(frame.jacobian_rotation.col(k))) * frame.rotation;
            jacobian_entries_.col(k) = Eigen::Map<const Eigen::Matrix<double, 9, 1>>(dR.data());
        }
        traj->chain_rule(i, jacobian_entries_, nullptr, nullptr, pR_pz(i));
        if (!compute_hessian) {
            continue;
        }
        chain_hessians(i, 12);
    }
    cache_.store(z, level);
    cached_chained_ = z_jacobians || compute_hessian;
}

void ForwardKinematics::set_instances(std::vector<int> instances) {
    for (size_t k = 0; k < instances.size(); k++) {
        if (instances[k] < 0 || instances[k] >= traj->N ||
            (k > 0 && instances[k] <= instances[k - 1])) {
            throw RaptorError("ForwardKinematics::set_instances (frame '" +
                              model->frames()[frame.frame_id].name + "'): entry " +
                              std::to_string(k) + " is " + std::to_string(instances[k]) +
                              "; instances must ascend in [0, " + std::to_string(traj->N) + ")");
        }
    }
    instances_ = std::move(instances);
    cache_.invalidate();
}

void ForwardKinematics::chain_hessians(int i, int count) {
    // d2x/dz2 = pq^T (d2x/dq2) pq + sum_j dx/dq_j d2q_j/dz2, for x = p_r (r < 3), then R entries.
    const bool traj_linear = traj->position_hessian_is_zero();  // only q enters
    for (int r = 0; r < count; r++) {
        const MatX& H = r < 3 ? frame.hessian_position[r] : frame.hessian_rotation[r - 3];
        MatX& out = r < 3 ? pp_pz_pz(r, i) : pR_pz_pz(r - 3, i);
        traj->hessian_chain_rule(i, H, out, scratch_);
        if (!traj_linear) {
            for (int j = 0; j < model->nv(); j++) {
                const double g =
                    r < 3 ? frame.jacobian_position(r, j) : jacobian_entries_(r - 3, j);
                out += g * traj->pq_pz_pz(j, i);
            }
        }
    }
}

}  // namespace RAPTOR
