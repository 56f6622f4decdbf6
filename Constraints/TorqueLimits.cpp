#include "TorqueLimits.h"

#include <cmath>

namespace RAPTOR {

namespace {

int torque_rows(const std::shared_ptr<InverseDynamics>& dynamics, const VecX& lower,
                const VecX& upper) {
    if (!dynamics) {
        throw RaptorError("TorqueLimits: dynamics is null");
    }
    const int n = dynamics->model->nv();
    check_size("TorqueLimits", "lower", lower.size(), n);
    check_size("TorqueLimits", "upper", upper.size(), n);
    int bounded = 0;
    for (int j = 0; j < n; j++) {
        bounded += std::isfinite(lower(j)) || std::isfinite(upper(j));
    }
    return bounded * dynamics->traj->N;
}

}  // namespace

std::shared_ptr<Constraints> TorqueLimits::on_grid(Regrid& grid) const {
    std::shared_ptr<InverseDynamics> moved = grid.dynamics(dynamics);
    return moved ? std::make_shared<TorqueLimits>(moved, lower, upper) : nullptr;
}

TorqueLimits::TorqueLimits(std::shared_ptr<InverseDynamics> dynamics_in, const VecX& lower_in,
                           const VecX& upper_in)
    : Constraints("TorqueLimits", torque_rows(dynamics_in, lower_in, upper_in),
                  dynamics_in->traj->varLength),
      dynamics(std::move(dynamics_in)),
      lower(lower_in),
      upper(upper_in) {
    const Model& model = *dynamics->model;
    const Trajectories& traj = *dynamics->traj;
    std::vector<std::vector<int>> columns(model.nv());
    for (int j = 0; j < model.nv(); j++) {
        for (int k : model.coupled_dofs(j)) {
            const std::vector<int> deps = traj.joint_dependencies(k);
            columns[j].insert(columns[j].end(), deps.begin(), deps.end());
        }
    }
    for (int i = 0; i < traj.N; i++) {
        for (int j = 0; j < model.nv(); j++) {
            if (std::isfinite(lower(j)) || std::isfinite(upper(j))) {
                declare_row(static_cast<int>(rows.size()), columns[j]);
                rows.emplace_back(i, j);
            }
        }
    }
    finish_pattern();
    lambda_per_instance_.resize(traj.N);
    for (int i = 0; i < traj.N; i++) {
        lambda_per_instance_(i) = VecX::Zero(model.nv());
    }
}

TorqueLimits::TorqueLimits(std::shared_ptr<InverseDynamics> dynamics_in, const VecX& limit)
    : TorqueLimits(std::move(dynamics_in), -limit, limit) {}

void TorqueLimits::evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) {
    dynamics->compute(z, compute_derivatives, compute_hessian);
    for (int k = 0; k < m; k++) {
        const auto [i, j] = rows[k];
        g(k) = dynamics->tau(i)(j);
        if (compute_derivatives) {
            pg_pz.row(k) = dynamics->ptau_pz(i).row(j);
        }
        if (compute_hessian) {
            pg_pz_pz(k) = dynamics->ptau_pz_pz(j, i);
        }
    }
}

void TorqueLimits::weighted_hessian(const VecX& z, const VecX& lambda, MatX& H) {
    if (lambda.size() != m) {
        check_size(name + "::weighted_hessian", "lambda", lambda.size(), m);
    }
    for (int i = 0; i < lambda_per_instance_.size(); i++) {
        lambda_per_instance_(i).setZero();
    }
    for (int k = 0; k < m; k++) {
        lambda_per_instance_(rows[k].first)(rows[k].second) = lambda(k);
    }
    dynamics->weighted_hessian(z, lambda_per_instance_, H);
}

void TorqueLimits::fill_bounds() {
    for (int k = 0; k < m; k++) {
        g_lb(k) = lower(rows[k].second);
        g_ub(k) = upper(rows[k].second);
    }
}

std::string TorqueLimits::row_description(int k) const {
    const auto [i, j] = rows[k];
    return "torque of " + dynamics->model->joint_names()[j] + " at time instance " +
           std::to_string(i) + " (t = " + to_string(dynamics->traj->tspan(i)) + ")";
}

}  // namespace RAPTOR
