#ifndef RAPTOR_MINIMIZE_INITIAL_VELOCITY_H
#define RAPTOR_MINIMIZE_INITIAL_VELOCITY_H

#include "TrajectorySquares.h"

namespace RAPTOR {

/// f = |q_d(t_0)|^2.
class MinimizeInitialVelocity : public TrajectorySquares {
  public:
    explicit MinimizeInitialVelocity(std::shared_ptr<Trajectories> traj);

  private:
    static std::vector<Residual> residuals_of(const std::shared_ptr<Trajectories>& traj);
};

}  // namespace RAPTOR

#endif
