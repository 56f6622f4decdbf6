#include "TargetConfiguration.h"

namespace RAPTOR {

TargetConfiguration::TargetConfiguration(std::shared_ptr<Trajectories> traj, const VecX& q_des,
                                         const std::vector<int>& instances, const VecX& weights)
    : TrajectorySquares("TargetConfiguration", traj, residuals_of(traj, q_des, instances, weights)),
      q_des(q_des),
      instances(instances),
      weights(weights) {}

std::shared_ptr<Costs> TargetConfiguration::on_grid(Regrid& grid) const {
    std::shared_ptr<Trajectories> moved = grid.trajectory(traj);
    const std::vector<int> mapped = grid.instances(*traj, instances);
    if (!moved || mapped.empty()) {
        return nullptr;
    }
    return std::make_shared<TargetConfiguration>(moved, q_des, mapped, weights);
}

std::vector<TrajectorySquares::Residual> TargetConfiguration::residuals_of(
    const std::shared_ptr<Trajectories>& traj, const VecX& q_des, const std::vector<int>& instances,
    const VecX& weights) {
    if (!traj) {
        throw RaptorError("TargetConfiguration: trajectory is null");
    }
    std::vector<Residual> out;
    check_size("TargetConfiguration", "q_des", q_des.size(), traj->Nact);
    check_finite("TargetConfiguration", "q_des", q_des);
    if (weights.size() != 0) {
        check_size("TargetConfiguration", "weights", weights.size(), traj->Nact);
    }
    if (instances.empty()) {
        throw RaptorError("TargetConfiguration: no time instances");
    }
    for (int i : instances) {
        for (int j = 0; j < traj->Nact; j++) {
            out.push_back({{{0, i, j, 1.0}}, q_des(j), weights.size() == 0 ? 1.0 : weights(j)});
        }
    }
    return out;
}

}  // namespace RAPTOR
