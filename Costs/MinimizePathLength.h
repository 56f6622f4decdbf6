#ifndef RAPTOR_MINIMIZE_PATH_LENGTH_H
#define RAPTOR_MINIMIZE_PATH_LENGTH_H

#include "Regrid.h"
#include "TrajectorySquares.h"

namespace RAPTOR {

/// A smooth measure of joint-space path length: f = sum_i |q(t_{i+1}) - q(t_i)|^2. Unlike the sum
/// of norms it is differentiable everywhere; for a fixed end point it is smallest for the
/// straight joint-space path traversed at uniform speed over the grid.
class MinimizePathLength : public TrajectorySquares {
  public:
    explicit MinimizePathLength(std::shared_ptr<Trajectories> traj);
    std::shared_ptr<Costs> on_grid(Regrid& grid) const override {
        std::shared_ptr<Trajectories> moved = grid.trajectory(traj);
        return moved ? std::make_shared<MinimizePathLength>(moved) : nullptr;
    }

  private:
    static std::vector<Residual> residuals_of(const std::shared_ptr<Trajectories>& traj);
};

}  // namespace RAPTOR

#endif
