#include "TrajectoryLimits.h"

#include <cmath>

namespace RAPTOR {

namespace {

int count_rows(const std::string& name, const std::shared_ptr<Trajectories>& traj,
               const VecX& lower, const VecX& upper) {
    if (!traj) {
        throw RaptorError(name + ": trajectory is null");
    }
    check_size(name, "lower", lower.size(), traj->Nact);
    check_size(name, "upper", upper.size(), traj->Nact);
    int bounded = 0;
    for (int j = 0; j < traj->Nact; j++) {
        if (std::isnan(lower(j)) || std::isnan(upper(j))) {
            throw RaptorError(name + ": bound of joint " + std::to_string(j) + " is NaN");
        }
        if (lower(j) > upper(j)) {
            throw RaptorError(name + ": joint " + std::to_string(j) + " has lower bound " +
                              to_string(lower(j)) + " above upper bound " + to_string(upper(j)));
        }
        bounded += std::isfinite(lower(j)) || std::isfinite(upper(j));
    }
    return bounded * traj->N;
}

}  // namespace

std::shared_ptr<Constraints> TrajectoryLimits::on_grid(Regrid& grid) const {
    std::shared_ptr<Trajectories> moved = grid.trajectory(traj);
    return moved ? std::make_shared<TrajectoryLimits>(name, quantity, moved, lower, upper,
                                                      joint_names)
                 : nullptr;
}

TrajectoryLimits::TrajectoryLimits(std::string name_in, LimitedQuantity quantity_in,
                                   std::shared_ptr<Trajectories> traj_in, const VecX& lower_in,
                                   const VecX& upper_in, std::vector<std::string> joint_names_in)
    : Constraints(name_in, count_rows(name_in, traj_in, lower_in, upper_in), traj_in->varLength),
      traj(std::move(traj_in)),
      quantity(quantity_in),
      lower(lower_in),
      upper(upper_in),
      joint_names(std::move(joint_names_in)) {
    if (!joint_names.empty()) {
        check_size(name, "joint_names", static_cast<Eigen::Index>(joint_names.size()), traj->Nact);
    }
    for (int j = 0; j < traj->Nact; j++) {
        if (std::isfinite(lower(j)) || std::isfinite(upper(j))) {
            bounded_joints.push_back(j);
        }
    }
    for (int i = 0; i < traj->N; i++) {
        for (int j : bounded_joints) {
            declare_row(static_cast<int>(rows.size()), traj->joint_dependencies(j));
            rows.emplace_back(i, j);
        }
    }
    finish_pattern();
}

const Eigen::Array<VecX, 1, Eigen::Dynamic>& TrajectoryLimits::values() const {
    return quantity == LimitedQuantity::Position   ? traj->q
           : quantity == LimitedQuantity::Velocity ? traj->q_d
                                                   : traj->q_dd;
}

const Eigen::Array<MatX, 1, Eigen::Dynamic>& TrajectoryLimits::jacobians() const {
    return quantity == LimitedQuantity::Position   ? traj->pq_pz
           : quantity == LimitedQuantity::Velocity ? traj->pq_d_pz
                                                   : traj->pq_dd_pz;
}

const Eigen::Array<MatX, Eigen::Dynamic, Eigen::Dynamic>& TrajectoryLimits::hessians() const {
    return quantity == LimitedQuantity::Position   ? traj->pq_pz_pz
           : quantity == LimitedQuantity::Velocity ? traj->pq_d_pz_pz
                                                   : traj->pq_dd_pz_pz;
}

bool TrajectoryLimits::hessians_are_zero() const {
    return quantity == LimitedQuantity::Position ? traj->position_hessian_is_zero()
                                                 : traj->hessian_is_zero();
}

void TrajectoryLimits::evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) {
    const bool hessian = compute_hessian && !hessians_are_zero();
    traj->compute(z, compute_derivatives, hessian);
    for (int k = 0; k < m; k++) {
        const auto [i, j] = rows[k];
        g(k) = values()(i)(j);
        if (compute_derivatives) {
            pg_pz.row(k) = jacobians()(i).row(j);
        }
        if (hessian) {
            pg_pz_pz(k) = hessians()(j, i);
        }
    }
}

void TrajectoryLimits::weighted_hessian(const VecX& z, const VecX& lambda, MatX& H) {
    if (lambda.size() != m) {
        check_size(name + "::weighted_hessian", "lambda", lambda.size(), m);
    }
    if (hessians_are_zero()) {
        return;
    }
    traj->compute(z, true, true);
    for (int k = 0; k < m; k++) {
        const auto [i, j] = rows[k];
        if (lambda(k) != 0.0) {
            H += lambda(k) * hessians()(j, i);
        }
    }
}

void TrajectoryLimits::fill_bounds() {
    for (int k = 0; k < m; k++) {
        g_lb(k) = lower(rows[k].second);
        g_ub(k) = upper(rows[k].second);
    }
}

std::string TrajectoryLimits::row_description(int k) const {
    const auto [i, j] = rows[k];
    const char* what = quantity == LimitedQuantity::Position   ? "position"
                       : quantity == LimitedQuantity::Velocity ? "velocity"
                                                               : "acceleration";
    return std::string(what) + " of " +
           (joint_names.empty() ? "joint " + std::to_string(j) : joint_names[j]) +
           " at time instance " + std::to_string(i) + " (t = " + to_string(traj->tspan(i)) + ")";
}

}  // namespace RAPTOR
