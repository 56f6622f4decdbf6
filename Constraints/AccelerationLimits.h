#ifndef RAPTOR_ACCELERATION_LIMITS_H
#define RAPTOR_ACCELERATION_LIMITS_H

#include "TrajectoryLimits.h"

namespace RAPTOR {

/// lower_j <= q_dd_j(t_i) <= upper_j at every time instance (see TrajectoryLimits); joints
/// with two infinite bounds get no rows.
class AccelerationLimits : public TrajectoryLimits {
  public:
    AccelerationLimits(std::shared_ptr<Trajectories> traj, const VecX& lower, const VecX& upper,
                       std::vector<std::string> joint_names = {})
        : TrajectoryLimits("AccelerationLimits", LimitedQuantity::Acceleration, std::move(traj),
                           lower, upper, std::move(joint_names)) {}
    std::shared_ptr<Constraints> on_grid(Regrid& grid) const override {
        std::shared_ptr<Trajectories> moved = grid.trajectory(traj);
        return moved ? std::make_shared<AccelerationLimits>(moved, lower, upper, joint_names)
                     : nullptr;
    }
};

}  // namespace RAPTOR

#endif
