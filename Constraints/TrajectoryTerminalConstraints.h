#ifndef RAPTOR_TRAJECTORY_TERMINAL_CONSTRAINTS_H
#define RAPTOR_TRAJECTORY_TERMINAL_CONSTRAINTS_H

#include <memory>

#include "Constraints.h"
#include "Regrid.h"
#include "Trajectories.h"

namespace RAPTOR {

/// The trajectory's state at its last instance t_{N-1} equals given values:
///   q(T) = q_final, and, when given (non-empty), q_d(T) = q_d_final, q_dd(T) = q_dd_final.
/// Rows: Nact for q, then Nact for q_d and for q_dd when given. Equality rows (g_lb = g_ub).
class TrajectoryTerminalConstraints : public Constraints {
  public:
    TrajectoryTerminalConstraints(std::shared_ptr<Trajectories> traj, const VecX& q_final,
                                  const VecX& q_d_final = VecX(), const VecX& q_dd_final = VecX());

    std::string row_description(int k) const override;
    std::shared_ptr<Constraints> on_grid(Regrid& grid) const override;

    std::shared_ptr<Trajectories> traj;
    VecX q_final, q_d_final, q_dd_final;
    /// The constrained instance: N - 1 here, 0 for TrajectoryInitialConstraints.
    int instance = 0;

  protected:
    TrajectoryTerminalConstraints(std::string name, int instance,
                                  std::shared_ptr<Trajectories> traj, const VecX& q,
                                  const VecX& q_d, const VecX& q_dd);

    void evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) override;
    void fill_bounds() override;
    /// The trajectory's counterpart when the new grid has this block's instant where the block
    /// expects it (its first or last instance), else one on that instant alone.
    std::shared_ptr<Trajectories> moved_trajectory(Regrid& grid) const;
};

/// The trajectory's state at its first instance t_0 equals given values (same layout as
/// TrajectoryTerminalConstraints): for trajectories whose start is free (Polynomial, Bezier,
/// Fourier) and must begin at the robot's current state.
class TrajectoryInitialConstraints : public TrajectoryTerminalConstraints {
  public:
    TrajectoryInitialConstraints(std::shared_ptr<Trajectories> traj, const VecX& q0,
                                 const VecX& q_d0 = VecX(), const VecX& q_dd0 = VecX())
        : TrajectoryTerminalConstraints("TrajectoryInitialConstraints", 0, std::move(traj), q0,
                                        q_d0, q_dd0) {}
    std::shared_ptr<Constraints> on_grid(Regrid& grid) const override {
        std::shared_ptr<Trajectories> moved = moved_trajectory(grid);
        return moved ? std::make_shared<TrajectoryInitialConstraints>(moved, q_final, q_d_final,
                                                                      q_dd_final)
                     : nullptr;
    }
};

}  // namespace RAPTOR

#endif
