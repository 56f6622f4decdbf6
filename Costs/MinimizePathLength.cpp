#include "MinimizePathLength.h"

namespace RAPTOR {

MinimizePathLength::MinimizePathLength(std::shared_ptr<Trajectories> traj)
    : TrajectorySquares("MinimizePathLength", traj, residuals_of(traj)) {}

std::vector<TrajectorySquares::Residual> MinimizePathLength::residuals_of(
    const std::shared_ptr<Trajectories>& traj) {
    if (!traj) {
        throw RaptorError("MinimizePathLength: trajectory is null");
    }
    std::vector<Residual> out;
    for (int i = 0; i + 1 < traj->N; i++) {
        for (int j = 0; j < traj->Nact; j++) {
            out.push_back({{{0, i + 1, j, 1.0}, {0, i, j, -1.0}}, 0.0, 1.0});
        }
    }
    return out;
}

}  // namespace RAPTOR
