#include "InverseDynamics.h"

namespace RAPTOR {

InverseDynamics::InverseDynamics(std::shared_ptr<const Model> model_in,
                                 std::shared_ptr<Trajectories> traj_in)
    : model(std::move(model_in)), traj(std::move(traj_in)), rnea(model) {
    if (!traj) {
        throw RaptorError("InverseDynamics: trajectory is null");
    }
    if (traj->Nact != model->nv()) {
        throw RaptorError(
            "InverseDynamics: the trajectory has Nact = " + std::to_string(traj->Nact) +
            " joints, model '" + model->name() + "' has nv = " + std::to_string(model->nv()));
    }
    const int N = traj->N, L = traj->varLength, n = model->nv();
    tau.resize(N);
    ptau_pz.resize(N);
    for (int i = 0; i < N; i++) {
        tau(i) = VecX::Zero(n);
        ptau_pz(i) = MatX::Zero(n, L);
    }
    P_ = MatX::Zero(3 * n, L);
    T_ = MatX::Zero(3 * n, 3 * n);
    TP_ = MatX::Zero(3 * n, L);
    Hx_ = MatX::Zero(3 * n, 3 * n);
    gq_ = gv_ = ga_ = VecX::Zero(n);
}

void InverseDynamics::weighted_hessian(const VecX& z,
                                       const Eigen::Array<VecX, 1, Eigen::Dynamic>& lambda,
                                       MatX& H) {
    const int N = traj->N, L = traj->varLength, n = model->nv();
    check_size("InverseDynamics::weighted_hessian", "lambda", lambda.size(), N);
    check_size("InverseDynamics::weighted_hessian", "H rows", H.rows(), L);
    check_size("InverseDynamics::weighted_hessian", "H cols", H.cols(), L);
    const bool traj_linear = traj->hessian_is_zero();
    traj->compute(z, true, !traj_linear);
    for (int i = 0; i < N; i++) {
        check_size("InverseDynamics::weighted_hessian", "lambda(" + std::to_string(i) + ")",
                   lambda(i).size(), n);
        if (lambda(i).cwiseAbs().maxCoeff() == 0.0) {
            continue;
        }
        rnea.compute_weighted(traj->q(i), traj->q_d(i), traj->q_dd(i), lambda(i));
        Hx_.setZero();
        Hx_.block(0, 0, n, n) = rnea.H_qq;
        Hx_.block(0, n, n, n) = rnea.H_qv;
        Hx_.block(n, 0, n, n) = rnea.H_qv.transpose();
        Hx_.block(n, n, n, n) = rnea.H_vv;
        Hx_.block(0, 2 * n, n, n) = rnea.H_qa;
        Hx_.block(2 * n, 0, n, n) = rnea.H_qa.transpose();
        P_.topRows(n) = traj->pq_pz(i);
        P_.middleRows(n, n) = traj->pq_d_pz(i);
        P_.bottomRows(n) = traj->pq_dd_pz(i);
        TP_.noalias() = Hx_ * P_;
        H.noalias() += P_.transpose() * TP_;
        if (!traj_linear) {
            // The trajectory's own curvature, weighted by the gradient of lambda^T tau.
            gq_.noalias() = rnea.dtau_dq.transpose() * lambda(i);
            gv_.noalias() = rnea.dtau_dv.transpose() * lambda(i);
            ga_.noalias() = rnea.dtau_da.transpose() * lambda(i);
            for (int m = 0; m < n; m++) {
                H += gq_(m) * traj->pq_pz_pz(m, i) + gv_(m) * traj->pq_d_pz_pz(m, i) +
                     ga_(m) * traj->pq_dd_pz_pz(m, i);
            }
        }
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
    for (int i = 0; i < N; i++) {
        const VecX &q = traj->q(i), &v = traj->q_d(i), &a = traj->q_dd(i);
        if (compute_hessian) {
            rnea.RneaSecondDerivatives::compute(q, v, a);
        } else if (compute_derivatives) {
            rnea.RneaDerivatives::compute(q, v, a);
        } else {
            rnea.Rnea::compute(q, v, a);
        }
        tau(i) = rnea.tau;
        if (!compute_derivatives) {
            continue;
        }
        ptau_pz(i).noalias() = rnea.dtau_dq * traj->pq_pz(i);
        ptau_pz(i).noalias() += rnea.dtau_dv * traj->pq_d_pz(i);
        ptau_pz(i).noalias() += rnea.dtau_da * traj->pq_dd_pz(i);
        if (!compute_hessian) {
            continue;
        }
        P_.topRows(n) = traj->pq_pz(i);
        P_.middleRows(n, n) = traj->pq_d_pz(i);
        P_.bottomRows(n) = traj->pq_dd_pz(i);
        for (int j = 0; j < n; j++) {
            // T_j = [qq, qv, qa; vq, vv, 0; aq, 0, 0]
            T_.setZero();
            T_.block(0, 0, n, n) = rnea.d2tau_dq2[j];
            T_.block(0, n, n, n) = rnea.d2tau_dqdv[j];
            T_.block(n, 0, n, n) = rnea.d2tau_dqdv[j].transpose();
            T_.block(n, n, n, n) = rnea.d2tau_dv2[j];
            T_.block(0, 2 * n, n, n) = rnea.d2tau_dqda[j];
            T_.block(2 * n, 0, n, n) = rnea.d2tau_dqda[j].transpose();
            TP_.noalias() = T_ * P_;
            MatX& H = ptau_pz_pz(j, i);
            H.noalias() = P_.transpose() * TP_;
            if (!traj->hessian_is_zero()) {
                for (int m = 0; m < n; m++) {
                    H += rnea.dtau_dq(j, m) * traj->pq_pz_pz(m, i) +
                         rnea.dtau_dv(j, m) * traj->pq_d_pz_pz(m, i) +
                         rnea.dtau_da(j, m) * traj->pq_dd_pz_pz(m, i);
                }
            }
        }
    }
    cache_.store(z, level);
}

}  // namespace RAPTOR
