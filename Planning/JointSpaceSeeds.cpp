#include "JointSpaceSeeds.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/util/Console.h>
#include <chrono>
#include <cmath>
#include <mutex>

namespace RAPTOR {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

/// OMPL's uniform sampler with a seed of its own (OMPL seeds every generator from one global
/// sequence otherwise, so paths would depend on what else ran before).
class SeededSampler : public ob::RealVectorStateSampler {
  public:
    SeededSampler(const ob::StateSpace* space, unsigned seed) : ob::RealVectorStateSampler(space) {
        rng_.setLocalSeed(seed);
    }
};

class SeededSimplifier : public og::PathSimplifier {
  public:
    SeededSimplifier(const ob::SpaceInformationPtr& si, unsigned seed) : og::PathSimplifier(si) {
        rng_.setLocalSeed(seed + 7919u);
    }
};

ob::PlannerPtr make_planner(const std::string& name, const ob::SpaceInformationPtr& si,
                            double range) {
    ob::PlannerPtr planner;
    if (name == "RRTConnect") {
        auto p = std::make_shared<og::RRTConnect>(si);
        if (range > 0)
            p->setRange(range);
        planner = p;
    } else if (name == "RRT") {
        auto p = std::make_shared<og::RRT>(si);
        if (range > 0)
            p->setRange(range);
        planner = p;
    } else if (name == "BiTRRT") {
        auto p = std::make_shared<og::BiTRRT>(si);
        if (range > 0)
            p->setRange(range);
        planner = p;
    } else if (name == "KPIECE1") {
        auto p = std::make_shared<og::KPIECE1>(si);
        if (range > 0)
            p->setRange(range);
        planner = p;
    } else if (name == "BKPIECE1") {
        auto p = std::make_shared<og::BKPIECE1>(si);
        if (range > 0)
            p->setRange(range);
        planner = p;
    } else if (name == "LBKPIECE1") {
        auto p = std::make_shared<og::LBKPIECE1>(si);
        if (range > 0)
            p->setRange(range);
        planner = p;
    } else if (name == "EST") {
        auto p = std::make_shared<og::EST>(si);
        if (range > 0)
            p->setRange(range);
        planner = p;
    } else if (name == "SBL") {
        auto p = std::make_shared<og::SBL>(si);
        if (range > 0)
            p->setRange(range);
        planner = p;
    } else if (name == "PRM") {
        planner = std::make_shared<og::PRM>(si);
    } else {
        throw RaptorError("plan_joint_space_path: unknown planner '" + name +
                          "' (RRTConnect, RRT, BiTRRT, KPIECE1, BKPIECE1, LBKPIECE1, EST, SBL, "
                          "PRM)");
    }
    return planner;
}

void quiet_ompl() {
    static std::once_flag once;
    std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); });
}

}  // namespace

double joint_path_length(const std::vector<VecX>& waypoints) {
    double length = 0.0;
    for (size_t k = 1; k < waypoints.size(); k++) {
        length += (waypoints[k] - waypoints[k - 1]).norm();
    }
    return length;
}

VecX joint_path_point(const std::vector<VecX>& waypoints, double s) {
    if (waypoints.empty()) {
        throw RaptorError("joint_path_point: the path has no waypoint");
    }
    const double total = joint_path_length(waypoints);
    if (total <= 0.0 || waypoints.size() == 1) {
        return waypoints.front();
    }
    double target = std::min(std::max(s, 0.0), 1.0) * total;
    for (size_t k = 1; k < waypoints.size(); k++) {
        const double segment = (waypoints[k] - waypoints[k - 1]).norm();
        if (target <= segment || k + 1 == waypoints.size()) {
            const double f = segment > 0.0 ? std::min(target / segment, 1.0) : 0.0;
            return waypoints[k - 1] + f * (waypoints[k] - waypoints[k - 1]);
        }
        target -= segment;
    }
    return waypoints.back();
}

SeedPath plan_joint_space_path(const std::function<bool(const VecX&)>& is_valid, const VecX& lower,
                               const VecX& upper, const VecX& start, const VecX& goal,
                               const SeedPathSettings& settings, const std::atomic<bool>* stop) {
    const int n = static_cast<int>(lower.size());
    const std::string who = "plan_joint_space_path";
    if (n == 0 || upper.size() != n || start.size() != n || goal.size() != n) {
        throw RaptorError(who + ": lower, upper, start and goal have dims " +
                          std::to_string(lower.size()) + ", " + std::to_string(upper.size()) +
                          ", " + std::to_string(start.size()) + ", " + std::to_string(goal.size()) +
                          " (expected one n >= 1)");
    }
    if (!lower.allFinite() || !upper.allFinite() || (upper.array() <= lower.array()).any()) {
        throw RaptorError(who + ": the bounds must be finite with lower < upper");
    }
    if (!(settings.check_step > 0.0) || !(settings.time_limit > 0.0)) {
        throw RaptorError(who + ": check_step and time_limit must be > 0");
    }
    const bool projects = settings.planner == "KPIECE1" || settings.planner == "BKPIECE1" ||
                          settings.planner == "LBKPIECE1" || settings.planner == "SBL";
    if (projects && n <= 2) {
        // OMPL 1.5.2 (Debian 12) aborts in RealVectorIdentityProjectionEvaluator::project, the
        // projection it gives spaces of one or two dimensions (an Eigen assertion).
        throw RaptorError(who + ": " + settings.planner +
                          " needs a space of 3 or more dimensions with OMPL 1.5 (its projection "
                          "of smaller spaces aborts)");
    }
    quiet_ompl();
    const auto started = std::chrono::steady_clock::now();
    auto space = std::make_shared<ob::RealVectorStateSpace>(n);
    ob::RealVectorBounds bounds(n);
    for (int j = 0; j < n; j++) {
        bounds.setLow(j, lower(j));
        bounds.setHigh(j, upper(j));
    }
    space->setBounds(bounds);
    const unsigned seed = settings.seed;
    space->setStateSamplerAllocator([seed](const ob::StateSpace* s) -> ob::StateSamplerPtr {
        return std::make_shared<SeededSampler>(s, seed);
    });
    og::SimpleSetup setup(space);
    SeedPath result;
    VecX q(n);
    setup.setStateValidityChecker([&](const ob::State* state) {
        const double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
        for (int j = 0; j < n; j++) {
            q(j) = v[j];
        }
        result.states_checked++;
        return is_valid(q);
    });
    const ob::SpaceInformationPtr si = setup.getSpaceInformation();
    // OMPL's resolution is a fraction of the space's extent (its diagonal here).
    si->setStateValidityCheckingResolution(
        std::min(1.0, settings.check_step / space->getMaximumExtent()));
    ob::ScopedState<> from(space), to(space);
    for (int j = 0; j < n; j++) {
        from[j] = start(j);
        to[j] = goal(j);
    }
    setup.setStartAndGoalStates(from, to);
    setup.setPlanner(make_planner(settings.planner, si, settings.range));
    setup.setup();
    ob::PlannerTerminationCondition done =
        stop ? ob::plannerOrTerminationCondition(
                   ob::timedPlannerTerminationCondition(settings.time_limit),
                   ob::PlannerTerminationCondition([stop] { return stop->load(); }))
             : ob::timedPlannerTerminationCondition(settings.time_limit);
    const ob::PlannerStatus status = setup.solve(done);
    result.status = status.asString();
    if (status == ob::PlannerStatus::EXACT_SOLUTION) {
        og::PathGeometric& path = setup.getSolutionPath();
        if (settings.simplify) {
            SeededSimplifier simplifier(si, seed);
            simplifier.reduceVertices(path);
            simplifier.shortcutPath(path, settings.shortcut_attempts);
            simplifier.reduceVertices(path);
        }
        for (std::size_t k = 0; k < path.getStateCount(); k++) {
            const double* v = path.getState(k)->as<ob::RealVectorStateSpace::StateType>()->values;
            result.waypoints.push_back(Eigen::Map<const VecX>(v, n));
        }
        result.found = true;
    }
    result.planning_time =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return result;
}

}  // namespace RAPTOR
