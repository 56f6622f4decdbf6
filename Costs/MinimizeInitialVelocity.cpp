#include "MinimizeInitialVelocity.h"

namespace RAPTOR {

MinimizeInitialVelocity::MinimizeInitialVelocity(std::shared_ptr<Trajectories> traj)
    : TrajectorySquares("MinimizeInitialVelocity", traj, residuals_of(traj)) {}

std::vector<TrajectorySquares::Residual> MinimizeInitialVelocity::residuals_of(
    const std::shared_ptr<Trajectories>& traj) {
    if (!traj) {
        throw RaptorError("MinimizeInitialVelocity: trajectory is null");
    }
    std::vector<Residual> out;
    for (int j = 0; j < traj->Nact; j++) {
        out.push_back({{{1, 0, j, 1.0}}, 0.0, 1.0});
    }
    return out;
}

}  // namespace RAPTOR
