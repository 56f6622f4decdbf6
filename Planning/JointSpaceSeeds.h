#ifndef RAPTOR_JOINT_SPACE_SEEDS_H
#define RAPTOR_JOINT_SPACE_SEEDS_H

// Collision-free joint-space paths from OMPL's sampling-based planners, to seed trajectory
// optimization where a straight line will not find its way (out of a bookshelf, into a cage).

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "Utils.h"

namespace RAPTOR {

struct SeedPathSettings {
    /// OMPL's geometric planner: "RRTConnect" (the default), "RRT", "KPIECE1", "BKPIECE1",
    /// "LBKPIECE1", "PRM", "EST", "SBL", "BiTRRT" (any other name is a RaptorError; the KPIECE
    /// planners and SBL need 3 or more joints: OMPL 1.5 aborts in their projection below that).
    std::string planner = "RRTConnect";
    /// s: the planner gives up after this long without a path.
    double time_limit = 1.0;
    /// rad: the planner's step (0: OMPL's default, a fifth of the space's extent, 2 rad for the
    /// Panda). 1 rad found the MotionBenchMaker cages' paths that the default missed.
    double range = 1.0;
    /// rad: the longest joint-space step (Euclidean norm over the joints) a motion is checked
    /// along without an intermediate check.
    double check_step = 0.02;
    /// Shortcutting after the search (fixed effort, so a seed's result does not depend on the
    /// machine's speed): vertex reduction, then random shortcuts.
    bool simplify = true;
    int shortcut_attempts = 100;
    /// The random seed of the sampler and of the shortcutting: different seeds give different
    /// paths; the same seed, the same path (when the planner stops at its first solution).
    unsigned seed = 1;
};

struct SeedPath {
    bool found = false;
    std::string status;           // OMPL's planner status ("Exact solution", "Timeout", ...)
    std::vector<VecX> waypoints;  // start first, goal last; joint-space segments between them
    double planning_time = 0.0;   // s, search and shortcutting
    int states_checked = 0;       // validity checks made
};

/// A path from start to goal inside [lower, upper] (dim n each) on which `is_valid` holds at
/// every waypoint and every check_step along the segments between them. is_valid is called
/// from the calling thread only. `stop`, when given, ends the search early once it is true.
/// RaptorError on mismatched sizes, an unknown planner or non-finite bounds.
SeedPath plan_joint_space_path(const std::function<bool(const VecX&)>& is_valid, const VecX& lower,
                               const VecX& upper, const VecX& start, const VecX& goal,
                               const SeedPathSettings& settings,
                               const std::atomic<bool>* stop = nullptr);

/// Path length in joint space: the sum of the segments' Euclidean norms.
double joint_path_length(const std::vector<VecX>& waypoints);

/// The point at fraction s in [0, 1] of the path's length (piecewise linear).
VecX joint_path_point(const std::vector<VecX>& waypoints, double s);

}  // namespace RAPTOR

#endif
