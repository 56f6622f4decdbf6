#include "MinimizeTorque.h"

namespace RAPTOR {

MinimizeTorque::MinimizeTorque(std::shared_ptr<InverseDynamics> dynamics_in)
    : Costs("MinimizeTorque", dynamics_in ? dynamics_in->traj->varLength : 0),
      dynamics(std::move(dynamics_in)) {
    weights_.resize(dynamics->traj->N);
}

void MinimizeTorque::evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) {
    dynamics->compute(z, compute_derivatives, false);
    const int N = dynamics->traj->N;
    f = 0.0;
    if (compute_derivatives) {
        grad_f.setZero();
    }
    for (int i = 0; i < N; i++) {
        const VecX& tau = dynamics->tau(i);
        f += tau.squaredNorm();
        if (compute_derivatives) {
            grad_f.noalias() += 2.0 * dynamics->ptau_pz(i).transpose() * tau;
        }
        if (compute_hessian) {
            hess_f.noalias() += 2.0 * dynamics->ptau_pz(i).transpose() * dynamics->ptau_pz(i);
            weights_(i) = 2.0 * tau;
        }
    }
    if (compute_hessian) {
        dynamics->weighted_hessian(z, weights_, hess_f);
    }
}

}  // namespace RAPTOR
