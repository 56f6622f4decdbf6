#include "MinimizeDuration.h"

#include <cmath>

namespace RAPTOR {

namespace {

int checked_duration_index(const std::string& who, const Trajectories* traj) {
    if (traj == nullptr) {
        throw RaptorError(who + ": trajectory is null");
    }
    const int index = traj->duration_index();
    if (index < 0) {
        throw RaptorError(who + ": the trajectory " + traj->name() +
                          " has a fixed duration; wrap it in TimeScaled to make T a decision "
                          "variable");
    }
    return index;
}

}  // namespace

MinimizeDuration::MinimizeDuration(std::shared_ptr<Trajectories> traj_in)
    : Costs("MinimizeDuration", traj_in ? traj_in->varLength : 0), traj(std::move(traj_in)) {
    index_ = checked_duration_index("MinimizeDuration", traj.get());
}

void MinimizeDuration::evaluate(const VecX& z, bool compute_derivatives, bool) {
    f = z(index_);
    if (compute_derivatives) {
        grad_f(index_) = 1.0;
    }
}

MinimizeDurationAndEffort::MinimizeDurationAndEffort(std::shared_ptr<InverseDynamics> dynamics_in,
                                                     double effort_weight_in)
    : Costs("MinimizeDurationAndEffort", dynamics_in ? dynamics_in->traj->varLength : 0),
      dynamics(std::move(dynamics_in)),
      effort_weight(effort_weight_in) {
    if (!dynamics) {
        throw RaptorError("MinimizeDurationAndEffort: dynamics is null");
    }
    index_ = checked_duration_index("MinimizeDurationAndEffort", dynamics->traj.get());
    if (!(effort_weight >= 0.0) || !std::isfinite(effort_weight)) {
        throw RaptorError("MinimizeDurationAndEffort: effort_weight = " + to_string(effort_weight) +
                          ", expected a finite value >= 0");
    }
    const Trajectories& traj = *dynamics->traj;
    const VecX s = traj.tspan / traj.T;
    omega_ = VecX::Zero(traj.N);
    if (traj.N == 1) {
        omega_(0) = 1.0;
    }
    for (int i = 0; i + 1 < traj.N; i++) {
        const double half = 0.5 * (s(i + 1) - s(i));
        omega_(i) += half;
        omega_(i + 1) += half;
    }
    grad_E_ = VecX::Zero(varLength);
    hess_E_ = MatX::Zero(varLength, varLength);
    weights_.resize(traj.N);
}

void MinimizeDurationAndEffort::evaluate(const VecX& z, bool compute_derivatives,
                                         bool compute_hessian) {
    dynamics->compute(z, compute_derivatives, false);
    const int N = dynamics->traj->N;
    const double T = z(index_), w = effort_weight;
    double E = 0.0;
    if (compute_derivatives) {
        grad_E_.setZero();
    }
    if (compute_hessian) {
        hess_E_.setZero();
    }
    for (int i = 0; i < N; i++) {
        const VecX& tau = dynamics->tau(i);
        E += omega_(i) * tau.squaredNorm();
        if (compute_derivatives) {
            grad_E_.noalias() += 2.0 * omega_(i) * dynamics->ptau_pz(i).transpose() * tau;
        }
        if (compute_hessian) {
            hess_E_.noalias() +=
                2.0 * omega_(i) * dynamics->ptau_pz(i).transpose() * dynamics->ptau_pz(i);
            weights_(i) = 2.0 * omega_(i) * tau;
        }
    }
    mean_squared_torque = E;
    duration = T;
    f = T + w * T * E;
    if (compute_derivatives) {
        grad_f = w * T * grad_E_;
        grad_f(index_) += 1.0 + w * E;
    }
    if (compute_hessian) {
        dynamics->weighted_hessian(z, weights_, hess_E_);
        hess_f = (w * T) * hess_E_;
        hess_f.col(index_) += w * grad_E_;
        hess_f.row(index_) += w * grad_E_.transpose();
    }
}

}  // namespace RAPTOR
