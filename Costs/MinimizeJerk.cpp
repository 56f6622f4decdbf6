#include "MinimizeJerk.h"

namespace RAPTOR {

MinimizeJerk::MinimizeJerk(std::shared_ptr<Trajectories> traj)
    : TrajectorySquares("MinimizeJerk", traj, residuals_of(traj)) {}

std::vector<TrajectorySquares::Residual> MinimizeJerk::residuals_of(
    const std::shared_ptr<Trajectories>& traj) {
    if (!traj) {
        throw RaptorError("MinimizeJerk: trajectory is null");
    }
    if (traj->duration_index() >= 0) {
        // Its residuals divide by time steps fixed here; with T free they would be wrong.
        throw RaptorError("MinimizeJerk: the trajectory " + traj->name() +
                          " has a free duration, and the jerk's time steps are fixed at "
                          "construction; use MinimizeDurationAndEffort (or a cost on q_dd)");
    }
    std::vector<Residual> out;
    if (traj->N < 2) {
        throw RaptorError("MinimizeJerk: needs N >= 2 time instances, got " +
                          std::to_string(traj->N));
    }
    for (int i = 0; i + 1 < traj->N; i++) {
        const double dt = traj->tspan(i + 1) - traj->tspan(i);
        if (!(dt > 0.0)) {
            continue;  // a repeated time where TrajectoryGroup members meet
        }
        for (int j = 0; j < traj->Nact; j++) {
            out.push_back({{{2, i + 1, j, 1.0 / dt}, {2, i, j, -1.0 / dt}}, 0.0, dt});
        }
    }
    return out;
}

}  // namespace RAPTOR
