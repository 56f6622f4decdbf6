#include "MinimizePower.h"

namespace RAPTOR {

MinimizePower::MinimizePower(std::shared_ptr<InverseDynamics> dynamics_in)
    : Costs("MinimizePower", dynamics_in ? dynamics_in->traj->varLength : 0),
      dynamics(std::move(dynamics_in)) {
    weights_.resize(dynamics->traj->N);
    dP_ = VecX::Zero(varLength);
}

void MinimizePower::evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) {
    const Trajectories& traj = *dynamics->traj;
    dynamics->compute(z, compute_derivatives, false);
    const bool traj_hessian = compute_hessian && !traj.hessian_is_zero();
    if (traj_hessian) {
        dynamics->traj->compute(z, true, true);
    }
    f = 0.0;
    if (compute_derivatives) {
        grad_f.setZero();
    }
    for (int i = 0; i < traj.N; i++) {
        const VecX& tau = dynamics->tau(i);
        const VecX& v = traj.q_d(i);
        if (compute_hessian) {
            weights_(i) = VecX::Zero(tau.size());
        }
        for (int j = 0; j < tau.size(); j++) {
            const double P = tau(j) * v(j);
            f += P * P;
            if (!compute_derivatives) {
                continue;
            }
            const auto dtau = dynamics->ptau_pz(i).row(j).transpose();
            const auto dv = traj.pq_d_pz(i).row(j).transpose();
            dP_ = v(j) * dtau + tau(j) * dv;
            grad_f += 2.0 * P * dP_;
            if (compute_hessian) {
                hess_f.noalias() += 2.0 * dP_ * dP_.transpose();
                hess_f.noalias() += (2.0 * P) * (dtau * dv.transpose() + dv * dtau.transpose());
                weights_(i)(j) = 2.0 * P * v(j);
                if (traj_hessian) {
                    hess_f += (2.0 * P * tau(j)) * traj.pq_d_pz_pz(j, i);
                }
            }
        }
    }
    if (compute_hessian) {
        dynamics->weighted_hessian(z, weights_, hess_f);
    }
}

}  // namespace RAPTOR
