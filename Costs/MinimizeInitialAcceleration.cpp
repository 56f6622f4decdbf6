#include "MinimizeInitialAcceleration.h"

namespace RAPTOR {

MinimizeInitialAcceleration::MinimizeInitialAcceleration(std::shared_ptr<Trajectories> traj)
    : TrajectorySquares("MinimizeInitialAcceleration", traj, residuals_of(traj)) {}

std::vector<TrajectorySquares::Residual> MinimizeInitialAcceleration::residuals_of(
    const std::shared_ptr<Trajectories>& traj) {
    if (!traj) {
        throw RaptorError("MinimizeInitialAcceleration: trajectory is null");
    }
    std::vector<Residual> out;
    for (int j = 0; j < traj->Nact; j++) {
        out.push_back({{{2, 0, j, 1.0}}, 0.0, 1.0});
    }
    return out;
}

}  // namespace RAPTOR
