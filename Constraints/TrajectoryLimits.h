#ifndef RAPTOR_TRAJECTORY_LIMITS_H
#define RAPTOR_TRAJECTORY_LIMITS_H

#include <memory>

#include "Constraints.h"
#include "Regrid.h"
#include "Trajectories.h"

namespace RAPTOR {

/// Which trajectory quantity a TrajectoryLimits block bounds.
enum class LimitedQuantity { Position, Velocity, Acceleration };

/// lower_j <= x_j(t_i) <= upper_j at every time instance i, for x = q, q_d or q_dd (per-instant
/// rows, the TOWR pattern). Joints whose two bounds are both infinite (continuous joints) get no
/// rows. Row order: instance by instance, the bounded joints in order within each. Linear in the
/// trajectory, so its Hessians are the trajectory's own (zero for linear trajectories).
/// JointLimits, VelocityLimits and AccelerationLimits are this class with a fixed quantity.
class TrajectoryLimits : public Constraints {
  public:
    TrajectoryLimits(std::string name, LimitedQuantity quantity, std::shared_ptr<Trajectories> traj,
                     const VecX& lower, const VecX& upper,
                     std::vector<std::string> joint_names = {});

    std::string row_description(int k) const override;
    int row_instance(int k) const override { return rows[k].first; }
    void weighted_hessian(const VecX& z, const VecX& lambda, MatX& H) override;
    std::shared_ptr<Constraints> on_grid(Regrid& grid) const override;

    std::shared_ptr<Trajectories> traj;
    LimitedQuantity quantity;
    VecX lower, upper;
    std::vector<std::string> joint_names;
    /// The joints that have rows, and the (instance, joint) of each row.
    std::vector<int> bounded_joints;
    std::vector<std::pair<int, int>> rows;

  protected:
    void evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) override;
    void fill_bounds() override;

  private:
    const Eigen::Array<VecX, 1, Eigen::Dynamic>& values() const;
    const Eigen::Array<MatX, 1, Eigen::Dynamic>& jacobians() const;
    const Eigen::Array<MatX, Eigen::Dynamic, Eigen::Dynamic>& hessians() const;
    /// The limited quantity's Hessians are identically zero (positions: the trajectory's
    /// position_hessian_is_zero, which TimeScaled keeps for a linear path).
    bool hessians_are_zero() const;
};

}  // namespace RAPTOR

#endif
