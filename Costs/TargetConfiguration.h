#ifndef RAPTOR_TARGET_CONFIGURATION_H
#define RAPTOR_TARGET_CONFIGURATION_H

#include "Regrid.h"
#include "TrajectorySquares.h"

namespace RAPTOR {

/// Reaching a configuration: f = sum_{i in instances} sum_j w_j (q_j(t_i) - q_des_j)^2, with the
/// weights w (dim Nact, >= 0; empty: all 1). Angles are compared as numbers (no wrapping of
/// continuous joints).
class TargetConfiguration : public TrajectorySquares {
  public:
    TargetConfiguration(std::shared_ptr<Trajectories> traj, const VecX& q_des,
                        const std::vector<int>& instances, const VecX& weights = VecX());
    /// At the same times (nullptr when the new grid does not hold them all).
    std::shared_ptr<Costs> on_grid(Regrid& grid) const override;

    VecX q_des;
    std::vector<int> instances;
    VecX weights;

  private:
    static std::vector<Residual> residuals_of(const std::shared_ptr<Trajectories>& traj,
                                              const VecX& q_des, const std::vector<int>& instances,
                                              const VecX& weights);
};

}  // namespace RAPTOR

#endif
