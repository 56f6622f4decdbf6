#ifndef RAPTOR_TRAJECTORY_REPORT_H
#define RAPTOR_TRAJECTORY_REPORT_H

// What the planning examples do after a solve: evaluate the solution on a fine uniform grid,
// check limits and obstacles there (not only at the optimization's instances), write a CSV and,
// when gnuplot is installed, a PNG plot against the limits.

#include <memory>
#include <string>
#include <vector>

#include "CollisionAvoidance.h"
#include "Model.h"
#include "Trajectories.h"

namespace RAPTOR {

struct FineGridLimits {
    /// velocity, acceleration and torque symmetric; empty: not checked (infinite entries: that
    /// joint not checked).
    VecX q_lower, q_upper, velocity, acceleration, torque;
    std::vector<CollisionSphere> spheres;
    std::vector<BoxObstacle> boxes;
    std::vector<SphereObstacle> sphere_obstacles;
    std::vector<CylinderObstacle> cylinders;
};

/// Worst cases on the fine grid: how far inside each limit the trajectory stays (negative: the
/// limit is exceeded by that much) and the smallest sphere-obstacle clearance.
struct FineGridReport {
    int samples = 0;
    double position_margin = 0.0, velocity_margin = 0.0, acceleration_margin = 0.0,
           torque_margin = 0.0;
    double min_clearance = 0.0;
    std::string position_where, velocity_where, acceleration_where, torque_where, clearance_where;
};

/// Evaluates `fine` (the same trajectory class on a fine uniform grid) at z, with torques from
/// RNEA and sphere-obstacle distances, writes "t, q_j, q_d_j, q_dd_j, tau_j" rows to csv_path
/// (when not empty) and returns the worst cases.
FineGridReport evaluate_on_fine_grid(std::shared_ptr<const Model> model,
                                     std::shared_ptr<Trajectories> fine, const VecX& z,
                                     const FineGridLimits& limits, const std::string& csv_path);

void print_fine_grid_report(const FineGridReport& report);

/// Writes a gnuplot script next to the CSV and runs it when gnuplot is installed: joint
/// positions, velocities and torques against their limits. Returns the PNG path, or "" when no
/// plot was made (the CSV is there either way).
std::string plot_with_gnuplot(const std::string& csv_path, const std::string& png_path, int nv,
                              const FineGridLimits& limits);

}  // namespace RAPTOR

#endif
