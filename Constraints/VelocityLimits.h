#ifndef RAPTOR_VELOCITY_LIMITS_H
#define RAPTOR_VELOCITY_LIMITS_H

#include "TrajectoryLimits.h"

namespace RAPTOR {

/// lower_j <= q_d_j(t_i) <= upper_j at every time instance (see TrajectoryLimits); joints
/// with two infinite bounds get no rows.
class VelocityLimits : public TrajectoryLimits {
  public:
    VelocityLimits(std::shared_ptr<Trajectories> traj, const VecX& lower, const VecX& upper,
                   std::vector<std::string> joint_names = {})
        : TrajectoryLimits("VelocityLimits", LimitedQuantity::Velocity, std::move(traj), lower,
                           upper, std::move(joint_names)) {}
    std::shared_ptr<Constraints> on_grid(Regrid& grid) const override {
        std::shared_ptr<Trajectories> moved = grid.trajectory(traj);
        return moved ? std::make_shared<VelocityLimits>(moved, lower, upper, joint_names) : nullptr;
    }
};

}  // namespace RAPTOR

#endif
