#ifndef RAPTOR_MINIMIZE_INITIAL_VELOCITY_H
#define RAPTOR_MINIMIZE_INITIAL_VELOCITY_H

#include "Regrid.h"
#include "TrajectorySquares.h"

namespace RAPTOR {

/// f = |q_d(t_0)|^2.
class MinimizeInitialVelocity : public TrajectorySquares {
  public:
    explicit MinimizeInitialVelocity(std::shared_ptr<Trajectories> traj);
    std::shared_ptr<Costs> on_grid(Regrid& grid) const override {
        std::shared_ptr<Trajectories> moved = grid.trajectory(traj);
        return moved ? std::make_shared<MinimizeInitialVelocity>(moved) : nullptr;
    }

  private:
    static std::vector<Residual> residuals_of(const std::shared_ptr<Trajectories>& traj);
};

}  // namespace RAPTOR

#endif
