#include "InverseDynamics.h"

namespace RAPTOR {

InverseDynamics::Workspace::Workspace(std::shared_ptr<const Model> model, const Trajectories& traj)
    : rnea(model),
      scratch(traj.hessian_chain_rule_scratch()),
      Hx(MatX::Zero(3 * model->nv(), 3 * model->nv())),
      unit(VecX::Zero(model->nv())) {}

InverseDynamics::InverseDynamics(std::shared_ptr<const Model> model_in,
                                 std::shared_ptr<Trajectories> traj_in)
    : model(std::move(model_in)), traj(std::move(traj_in)) {
    if (!model) {
        throw RaptorError("InverseDynamics: model is null");
    }
    check_trajectory_joints("InverseDynamics", traj.get(), model->nv(), model->name());
    const int N = traj->N, L = traj->varLength, n = model->nv();
    tau.resize(N);
    ptau_pz.resize(N);
    for (int i = 0; i < N; i++) {
        tau(i) = VecX::Zero(n);
        ptau_pz(i) = MatX::Zero(n, L);
    }
    active_.assign(N, false);
    set_num_threads(1);
}

void InverseDynamics::set_num_threads(int threads) {
    pool_ = std::make_unique<ParallelFor>(threads);
    workspaces_.clear();
    for (int t = 0; t < threads; t++) {
        workspaces_.push_back(std::make_unique<Workspace>(model, *traj));
    }
}

void InverseDynamics::compute_instance(int i, Workspace& ws, bool compute_derivatives,
                                       bool compute_hessian) {
    const int n = model->nv();
    RneaSecondDerivatives& rnea = ws.rnea;
    const VecX &q = traj->q(i), &v = traj->q_d(i), &a = traj->q_dd(i);
    if (compute_derivatives) {
        rnea.RneaDerivatives::compute(q, v, a);
    } else {
        rnea.Rnea::compute(q, v, a);
    }
    tau(i) = rnea.tau;
    if (!compute_derivatives) {
        return;
    }
    traj->chain_rule(i, rnea.dtau_dq, &rnea.dtau_dv, &rnea.dtau_da, ptau_pz(i));
    if (!compute_hessian) {
        return;
    }
    for (int j = 0; j < n; j++) {
        // The Hessian of tau_j is the weighted one with lambda = e_j: nv O(nv^2) calls cost a
        // third of the full tensors. tau and dtau_* stay as computed above.
        ws.unit.setZero();
        ws.unit(j) = 1.0;
        weighted_instance(i, ws, ws.unit, ptau_pz_pz(j, i));
    }
}

void InverseDynamics::compute(const VecX& z, bool compute_derivatives, bool compute_hessian) {
    compute_derivatives = compute_derivatives || compute_hessian;
    const int level = EvaluationCache::order(compute_derivatives, compute_hessian);
    // Linear trajectories have zero Hessians: never ask for (or store) them.
    traj->compute(z, compute_derivatives, compute_hessian && !traj->hessian_is_zero());
    if (cache_.up_to_date(z, level)) {
        return;
    }
    const int N = traj->N, L = traj->varLength, n = model->nv();
    if (compute_hessian && ptau_pz_pz.size() == 0) {
        ptau_pz_pz.resize(n, N);
        for (int i = 0; i < N; i++) {
            for (int j = 0; j < n; j++) {
                ptau_pz_pz(j, i) = MatX::Zero(L, L);
            }
        }
    }
    pool_->run(N, [&](int i, int worker) {
        compute_instance(i, *workspaces_[worker], compute_derivatives, compute_hessian);
    });
    cache_.store(z, level);
}

void InverseDynamics::weighted_instance(int i, Workspace& ws, const VecX& lambda_i, MatX& C) {
    const int n = model->nv();
    RneaSecondDerivatives& rnea = ws.rnea;
    rnea.compute_weighted(traj->q(i), traj->q_d(i), traj->q_dd(i), lambda_i);
    // Hx = [qq, qv, qa; vq, vv, 0; aq, 0, 0]
    ws.Hx.setZero();
    ws.Hx.block(0, 0, n, n) = rnea.H_qq;
    ws.Hx.block(0, n, n, n) = rnea.H_qv;
    ws.Hx.block(n, 0, n, n) = rnea.H_qv.transpose();
    ws.Hx.block(n, n, n, n) = rnea.H_vv;
    ws.Hx.block(0, 2 * n, n, n) = rnea.H_qa;
    ws.Hx.block(2 * n, 0, n, n) = rnea.H_qa.transpose();
    traj->hessian_chain_rule(i, ws.Hx, C, ws.scratch);
    if (!traj->hessian_is_zero()) {
        // The trajectory's own curvature, weighted by the gradient of lambda^T tau.
        for (int m = 0; m < n; m++) {
            C += rnea.grad_q(m) * traj->pq_pz_pz(m, i) + rnea.grad_v(m) * traj->pq_d_pz_pz(m, i) +
                 rnea.grad_a(m) * traj->pq_dd_pz_pz(m, i);
        }
    }
}

void InverseDynamics::weighted_hessian(const VecX& z,
                                       const Eigen::Array<VecX, 1, Eigen::Dynamic>& lambda,
                                       MatX& H) {
    const int N = traj->N, L = traj->varLength, n = model->nv();
    check_size("InverseDynamics::weighted_hessian", "lambda", lambda.size(), N);
    check_size("InverseDynamics::weighted_hessian", "H rows", H.rows(), L);
    check_size("InverseDynamics::weighted_hessian", "H cols", H.cols(), L);
    for (int i = 0; i < N; i++) {
        check_size("InverseDynamics::weighted_hessian", "lambda(i)", lambda(i).size(), n);
        active_[i] = lambda(i).cwiseAbs().maxCoeff() != 0.0;
    }
    if (static_cast<int>(contributions_.size()) != N) {
        contributions_.assign(N, MatX::Zero(L, L));
    }
    traj->compute(z, true, !traj->hessian_is_zero());
    pool_->run(N, [&](int i, int worker) {
        if (active_[i]) {
            weighted_instance(i, *workspaces_[worker], lambda(i), contributions_[i]);
        }
    });
    // Summed in instance order whatever the number of threads: identical results.
    for (int i = 0; i < N; i++) {
        if (active_[i]) {
            H += contributions_[i];
        }
    }
}

}  // namespace RAPTOR
