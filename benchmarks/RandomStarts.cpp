// Robustness from random initial guesses, as the peer library evaluates itself: 100 starts
// (fixed seed) on the main Kinova scene (ArmourBezierCurves, z uniform within the joint limits,
// continuous joints in [-pi, pi]) and on the reference scene (z uniform in [-1, 1]), each in
// four set-ups:
//   before      the set-up before this work: MUMPS, Ipopt's default barrier options, no repair
//   defaults    the library's defaults (RAPTOR's KKT solver, probing, bound_push 0.1), no repair
//   repair      the defaults with Optimizer::solve's verification and repair
//   projected   repair, and the start clamped into ArmourBezierCurves::limit_box, the end points
//               whose motion keeps the joint and velocity limits at every instant (from rest:
//               |z_j - q0_j| <= v_j T / 1.875, the smoothstep's peak rate)
// Reported: solved (Ipopt succeeded and the solution passes the independent 1000-sample check
// of TrajectoryReport.h: limits to 1e-6, every clearance >= 0), claimed (Ipopt succeeded),
// false successes (claimed but failing that check), Ipopt statuses, iterations (summed over the
// repair rounds), times, and the distinct optima (objectives to 4 significant digits).
//
//   raptor_random_starts [starts] [scene: main|reference|both] [setups: before,defaults,...]
#include <algorithm>
#include <iomanip>
#include <iostream>
#include <map>
#include <random>
#include <sstream>

#include "BenchmarkHelpers.h"
#include "KinovaCollisionSpheres.h"
#include "KinovaConstants.h"
#include "KinovaTrajectoryOptimizer.h"
#include "ReferenceScene.h"
#include "TrajectoryReport.h"

using namespace RAPTOR;

namespace {

VecX from_array(const double* values) {
    return Eigen::Map<const VecX>(values, 7);
}

struct Outcome {
    Ipopt::ApplicationReturnStatus status;
    bool fine_ok = false;
    int iterations = 0, rounds = 0;
    double seconds = 0.0, objective = 0.0;
};

/// The examples' independent check: joint, velocity, torque limits and clearances on 1000 samples.
bool independent_check(std::shared_ptr<Trajectories> fine, const VecX& z,
                       const std::vector<BoxObstacle>& boxes) {
    const FineGridLimits limits = Kinova::fine_grid_limits(boxes);
    const FineGridReport r = evaluate_on_fine_grid(bench::kinova(), fine, z, limits, "");
    return r.position_margin >= -1e-6 && r.velocity_margin >= -1e-6 && r.torque_margin >= -1e-6 &&
           r.min_clearance >= 0.0;
}

/// Clamps z into ArmourBezierCurves::limit_box: the end points whose motion keeps the joint and
/// velocity limits at every instant.
VecX project_start(const VecX& z, const Trajectories& traj) {
    const auto& armour = dynamic_cast<const ArmourBezierCurves&>(traj);
    const auto [lower, upper] = armour.limit_box(from_array(Kinova::JOINT_LIMITS_LOWER),
                                                 from_array(Kinova::JOINT_LIMITS_UPPER),
                                                 from_array(Kinova::VELOCITY_LIMITS));
    return z.cwiseMax(lower).cwiseMin(upper);
}

Outcome run(const std::string& scene, const std::string& setup, const VecX& start) {
    const bool before = setup == "before";
    RepairSettings repair;
    repair.enabled = setup == "repair" || setup == "projected";
    Ipopt::SmartPtr<Optimizer> problem;
    SolverSettings settings;
    std::shared_ptr<Trajectories> fine;
    std::vector<BoxObstacle> boxes;
    if (scene == "main") {
        Ipopt::SmartPtr<Kinova::TrajectoryOptimizer> p = new Kinova::TrajectoryOptimizer();
        p->set_parameters(bench::kinova(), Kinova::TrajectoryTask::default_scene());
        fine = Kinova::make_trajectory(p->task, 1000, Uniform);
        boxes = p->task.boxes;
        settings.quiet = true;
        problem = GetRawPtr(p);
    } else {
        Ipopt::SmartPtr<bench::ReferenceScene> p = new bench::ReferenceScene();
        p->set_parameters(bench::kinova());
        fine = std::make_shared<ArmourBezierCurves>(1.0, 1000, 7, Uniform, VecX::Zero(7),
                                                    VecX::Zero(7), VecX::Zero(7));
        boxes = bench::ReferenceScene::boxes();
        settings = bench::reference_scene_settings("raptor");
        problem = GetRawPtr(p);
    }
    if (before) {
        settings.linear_solver = "mumps";
        if (scene == "main") {
            settings.mu_oracle = "quality-function";
            settings.bound_push = 0.01;
            settings.bound_frac = 0.01;
        }
    }
    problem->initial_guess = setup == "projected" ? project_start(start, *problem->traj) : start;
    Outcome out;
    out.status = problem->solve(settings, repair);
    out.iterations = problem->iterations_all_rounds;
    out.rounds = problem->repair_rounds;
    out.seconds = problem->solve_time_all_rounds;
    out.objective = problem->obj_value;
    out.fine_ok =
        problem->solution.size() == 7 && independent_check(fine, problem->solution, boxes);
    return out;
}

void report(const std::string& scene, const std::string& setup, const std::vector<Outcome>& runs) {
    int solved = 0, claimed = 0, false_successes = 0, rounds = 0;
    std::map<int, int> statuses;
    std::map<std::string, int> optima;
    std::vector<int> iterations;
    double seconds = 0.0;
    for (const Outcome& r : runs) {
        const bool success = r.status == Ipopt::Solve_Succeeded;
        claimed += success;
        solved += success && r.fine_ok;
        false_successes += success && !r.fine_ok;
        statuses[static_cast<int>(r.status)]++;
        iterations.push_back(r.iterations);
        seconds += r.seconds;
        rounds += r.rounds;
        if (success && r.fine_ok) {
            std::ostringstream key;
            key << std::setprecision(4) << r.objective;
            optima[key.str()]++;
        }
    }
    std::sort(iterations.begin(), iterations.end());
    double mean_iterations = 0.0;
    for (int it : iterations) {
        mean_iterations += it;
    }
    mean_iterations /= std::max<size_t>(1, iterations.size());
    std::cout << std::left << std::setw(10) << scene << std::setw(11) << setup << "solved "
              << std::setw(4) << solved << "claimed " << std::setw(4) << claimed
              << "false successes " << std::setw(4) << false_successes << "iterations mean "
              << std::setw(7) << std::setprecision(3) << mean_iterations << "median "
              << std::setw(5) << iterations[iterations.size() / 2] << "time mean " << std::setw(9)
              << std::setprecision(3) << 1e3 * seconds / runs.size() << "ms  repair rounds "
              << rounds << "\n    statuses:";
    for (const auto& [status, count] : statuses) {
        std::cout << " "
                  << describe_status(static_cast<Ipopt::ApplicationReturnStatus>(status))
                         .substr(
                             0, describe_status(static_cast<Ipopt::ApplicationReturnStatus>(status))
                                    .find(' '))
                  << " x" << count;
    }
    std::cout << "\n    distinct optima (objective x count):";
    for (const auto& [objective, count] : optima) {
        std::cout << " " << objective << " x" << count;
    }
    std::cout << "\n";
}

}  // namespace

int main(int argc, char** argv) {
    const int starts = argc > 1 ? std::max(1, std::atoi(argv[1])) : 100;
    const std::string which = argc > 2 ? argv[2] : "both";
    const std::vector<std::string> setups =
        bench::split(argc > 3 ? argv[3] : "before,defaults,repair,projected");
    try {
        for (const std::string scene : {"main", "reference"}) {
            if (which != "both" && which != scene) {
                continue;
            }
            std::mt19937 rng(2026);
            std::vector<VecX> guesses;
            for (int s = 0; s < starts; s++) {
                VecX z(7);
                for (int j = 0; j < 7; j++) {
                    double lo = -1.0, hi = 1.0;
                    if (scene == "main") {
                        lo = std::isfinite(Kinova::JOINT_LIMITS_LOWER[j])
                                 ? Kinova::JOINT_LIMITS_LOWER[j]
                                 : -M_PI;
                        hi = std::isfinite(Kinova::JOINT_LIMITS_UPPER[j])
                                 ? Kinova::JOINT_LIMITS_UPPER[j]
                                 : M_PI;
                    }
                    z(j) = std::uniform_real_distribution<double>(lo, hi)(rng);
                }
                guesses.push_back(z);
            }
            for (const std::string& setup : setups) {
                std::vector<Outcome> runs;
                for (const VecX& z : guesses) {
                    runs.push_back(run(scene, setup, z));
                }
                report(scene, setup, runs);
            }
        }
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
