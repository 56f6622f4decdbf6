#ifndef RAPTOR_MINIMIZE_INITIAL_ACCELERATION_H
#define RAPTOR_MINIMIZE_INITIAL_ACCELERATION_H

#include "TrajectorySquares.h"

namespace RAPTOR {

/// f = |q_dd(t_0)|^2.
class MinimizeInitialAcceleration : public TrajectorySquares {
  public:
    explicit MinimizeInitialAcceleration(std::shared_ptr<Trajectories> traj);

  private:
    static std::vector<Residual> residuals_of(const std::shared_ptr<Trajectories>& traj);
};

}  // namespace RAPTOR

#endif
