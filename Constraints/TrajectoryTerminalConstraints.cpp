#include "TrajectoryTerminalConstraints.h"

namespace RAPTOR {

namespace {
int terminal_rows(const std::shared_ptr<Trajectories>& traj, const VecX& q, const VecX& q_d,
                  const VecX& q_dd) {
    if (!traj) {
        throw RaptorError("TrajectoryTerminalConstraints: trajectory is null");
    }
    const char* who = "TrajectoryTerminalConstraints";
    check_size(who, "q_final", q.size(), traj->Nact);
    check_finite(who, "q_final", q);
    if (q_d.size() > 0) {
        check_size(who, "q_d_final", q_d.size(), traj->Nact);
        check_finite(who, "q_d_final", q_d);
    }
    if (q_dd.size() > 0) {
        check_size(who, "q_dd_final", q_dd.size(), traj->Nact);
        check_finite(who, "q_dd_final", q_dd);
    }
    return static_cast<int>(q.size() + q_d.size() + q_dd.size());
}
}  // namespace

TrajectoryTerminalConstraints::TrajectoryTerminalConstraints(std::shared_ptr<Trajectories> traj_in,
                                                             const VecX& q_final_in,
                                                             const VecX& q_d_final_in,
                                                             const VecX& q_dd_final_in)
    : TrajectoryTerminalConstraints("TrajectoryTerminalConstraints", -1, std::move(traj_in),
                                    q_final_in, q_d_final_in, q_dd_final_in) {}

TrajectoryTerminalConstraints::TrajectoryTerminalConstraints(std::string name_in, int instance_in,
                                                             std::shared_ptr<Trajectories> traj_in,
                                                             const VecX& q_final_in,
                                                             const VecX& q_d_final_in,
                                                             const VecX& q_dd_final_in)
    : Constraints(name_in, terminal_rows(traj_in, q_final_in, q_d_final_in, q_dd_final_in),
                  traj_in->varLength),
      traj(std::move(traj_in)),
      q_final(q_final_in),
      q_d_final(q_d_final_in),
      q_dd_final(q_dd_final_in),
      instance(instance_in < 0 ? traj->N - 1 : instance_in) {
    for (int k = 0; k < m; k++) {
        declare_row(k, traj->joint_dependencies(k % traj->Nact));
    }
    finish_pattern();
}

std::shared_ptr<Trajectories> TrajectoryTerminalConstraints::moved_trajectory(Regrid& grid) const {
    const int expected = instance == 0 ? 0 : static_cast<int>(grid.tspan().size()) - 1;
    std::shared_ptr<Trajectories> moved = grid.trajectory(traj);
    if (moved && grid.instance(*traj, instance) == expected) {
        return moved;
    }
    return Regrid::trajectory_at(*traj, {instance});
}

std::shared_ptr<Constraints> TrajectoryTerminalConstraints::on_grid(Regrid& grid) const {
    std::shared_ptr<Trajectories> moved = moved_trajectory(grid);
    return moved ? std::make_shared<TrajectoryTerminalConstraints>(moved, q_final, q_d_final,
                                                                   q_dd_final)
                 : nullptr;
}

void TrajectoryTerminalConstraints::evaluate(const VecX& z, bool compute_derivatives,
                                             bool compute_hessian) {
    const bool hessian = compute_hessian && !traj->hessian_is_zero();
    traj->compute(z, compute_derivatives, hessian);
    const int last = instance, n = traj->Nact;
    for (int k = 0; k < m; k++) {
        const int block = k / n, j = k % n;  // 0: q, 1: q_d (or q_dd when no q_d), 2: q_dd
        const int kind = (block == 1 && q_d_final.size() == 0) ? 2 : block;
        const auto& value = kind == 0 ? traj->q : kind == 1 ? traj->q_d : traj->q_dd;
        const auto& jacobian = kind == 0 ? traj->pq_pz : kind == 1 ? traj->pq_d_pz : traj->pq_dd_pz;
        g(k) = value(last)(j);
        if (compute_derivatives) {
            pg_pz.row(k) = jacobian(last).row(j);
        }
        if (hessian) {
            const auto& H = kind == 0   ? traj->pq_pz_pz
                            : kind == 1 ? traj->pq_d_pz_pz
                                        : traj->pq_dd_pz_pz;
            pg_pz_pz(k) = H(j, last);
        }
    }
}

void TrajectoryTerminalConstraints::fill_bounds() {
    VecX target(m);
    target.head(q_final.size()) = q_final;
    target.segment(q_final.size(), q_d_final.size()) = q_d_final;
    target.tail(q_dd_final.size()) = q_dd_final;
    g_lb = target;
    g_ub = target;
}

std::string TrajectoryTerminalConstraints::row_description(int k) const {
    const int n = traj->Nact, block = k / n;
    const int kind = (block == 1 && q_d_final.size() == 0) ? 2 : block;
    const char* what = kind == 0 ? "position" : kind == 1 ? "velocity" : "acceleration";
    return std::string(instance == 0 ? "initial " : "final ") + what + " of joint " +
           std::to_string(k % n);
}

}  // namespace RAPTOR
