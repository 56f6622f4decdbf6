#ifndef RAPTOR_MINIMIZE_JERK_H
#define RAPTOR_MINIMIZE_JERK_H

#include "Regrid.h"
#include "TrajectorySquares.h"

namespace RAPTOR {

/// The integral of the squared jerk, on the grid: with jerk_i = (q_dd(t_{i+1}) - q_dd(t_i)) / dt_i,
/// f = sum_i dt_i |jerk_i|^2 (the trajectories give q_dd exactly; its time derivative is taken
/// between grid instances). Needs N >= 2.
class MinimizeJerk : public TrajectorySquares {
  public:
    explicit MinimizeJerk(std::shared_ptr<Trajectories> traj);
    std::shared_ptr<Costs> on_grid(Regrid& grid) const override {
        std::shared_ptr<Trajectories> moved = grid.trajectory(traj);
        return moved ? std::make_shared<MinimizeJerk>(moved) : nullptr;
    }

  private:
    static std::vector<Residual> residuals_of(const std::shared_ptr<Trajectories>& traj);
};

}  // namespace RAPTOR

#endif
