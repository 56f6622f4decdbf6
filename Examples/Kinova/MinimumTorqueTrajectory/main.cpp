// Kinova Gen3 minimum-torque rest-to-rest motion: a degree-6 Polynomial trajectory over 1 s
// from one configuration at rest to another at rest (TrajectoryInitialConstraints and
// TrajectoryTerminalConstraints), minimizing the sum of squared torques on the grid (plus a
// little jerk), under the user-guide position, velocity and torque limits (position and velocity
// tightened by 0.02 rad and 0.05 rad/s at the instances, so that they hold between them).
//
//   kinova_minimum_torque_trajectory [--urdf PATH] [--output DIR] [--derivative-test] [--quiet]
//   [--linear-solver raptor|mumps] [--no-repair]
//
// Prints the solve summary and the torque cost against the quintic straight-line motion that
// starts the solve, checks the solution on a 1000-sample grid and writes DIR/minimum_torque.csv
// (and .png with gnuplot).
#include <IpIpoptApplication.hpp>
#include <filesystem>
#include <iostream>

#include "KinovaConstants.h"
#include "MinimumTorqueProblem.h"
#include "RAPTOR.h"
#include "SolveHelpers.h"
#include "TrajectoryReport.h"

using namespace RAPTOR;

using Kinova::MINIMUM_TORQUE_DEGREE;
using Kinova::MINIMUM_TORQUE_DURATION;
using Kinova::MinimumTorqueProblem;

int main(int argc, char** argv) {
    std::string urdf = std::string(RAPTOR_ROBOTS_DIR) + "/kinova-gen3/gen3.urdf";
    std::string output = ".";
    bool derivative_test = false, quiet = false;
    SolverSettings settings;
    RepairSettings repair;
    for (int k = 1; k < argc; k++) {
        const std::string arg = argv[k];
        if (parse_linear_solver_flag(argc, argv, k, settings)) {
            continue;
        }
        if (arg == "--no-repair") {
            repair.enabled = false;
            continue;
        }
        if (arg == "--derivative-test") {
            derivative_test = true;
        } else if (arg == "--quiet") {
            quiet = true;
        } else if ((arg == "--urdf" || arg == "--output") && k + 1 < argc) {
            (arg == "--urdf" ? urdf : output) = argv[++k];
        } else {
            std::cerr << "usage: " << argv[0]
                      << " [--urdf PATH] [--output DIR] [--derivative-test] [--quiet] "
                         "[--linear-solver raptor|mumps] [--no-repair]\n";
            return 2;
        }
    }
    try {
        const auto model = std::make_shared<const Model>(Model::from_urdf(urdf));
        const VecX q_start = Kinova::minimum_torque_start(), q_end = Kinova::minimum_torque_end();
        Ipopt::SmartPtr<MinimumTorqueProblem> problem = new MinimumTorqueProblem();
        problem->set_parameters(model, q_start, q_end, derivative_test ? 6 : 24);
        problem->torque->compute(problem->initial_guess, false);
        const double straight_cost = problem->torque->f / problem->traj->N;
        std::cout << "Kinova Gen3 minimum-torque motion over " << MINIMUM_TORQUE_DURATION
                  << " s, degree-" << MINIMUM_TORQUE_DEGREE << " polynomials, "
                  << problem->traj->varLength << " variables\nstraight-line quintic motion: mean "
                  << "squared torque " << straight_cost << " (N m)^2\n";

        settings.tol = 1e-7;
        settings.quiet = quiet;
        settings.derivative_test = derivative_test;
        // Solve, verify on a 1000-sample grid and repair (RepairSettings; --no-repair: off).
        repair.enabled = repair.enabled && !derivative_test;
        repair.certify = true;  // and certify it for every t (Certification/README.md)
        const Ipopt::ApplicationReturnStatus status = problem->solve(settings, repair);
        if (report_setup_failure(status)) {
            return 1;
        }
        if (derivative_test) {
            return 0;
        }
        problem->torque->compute(problem->solution, false);
        const double optimized_cost = problem->torque->f / problem->traj->N;
        std::cout << "Ipopt status " << static_cast<int>(status) << " (" << describe_status(status)
                  << "), " << problem->iterations << " iterations, " << problem->solve_time
                  << " s, objective " << problem->obj_value << "\nmean squared torque "
                  << optimized_cost << " (N m)^2, "
                  << 100.0 * (1.0 - optimized_cost / straight_cost)
                  << "% below the straight-line motion\n";
        problem->summarize_constraints();
        problem->print_fine_grid_verdict();
        print_certification(*problem);  // for every t, not only at the samples

        FineGridLimits limits;
        limits.q_lower = Eigen::Map<const VecX>(Kinova::JOINT_LIMITS_LOWER, 7);
        limits.q_upper = Eigen::Map<const VecX>(Kinova::JOINT_LIMITS_UPPER, 7);
        limits.velocity = Eigen::Map<const VecX>(Kinova::VELOCITY_LIMITS, 7);
        limits.torque = Eigen::Map<const VecX>(Kinova::TORQUE_LIMITS, 7);
        const auto fine = std::make_shared<Polynomial>(MINIMUM_TORQUE_DURATION, 1000, 7, Uniform,
                                                       MINIMUM_TORQUE_DEGREE);
        const bool fine_grid_ok =
            write_solution_files(output, "minimum_torque", model, fine, problem->solution, limits,
                                 "end_effector_link", "Kinova Gen3, minimum-torque motion");
        return status == Ipopt::Solve_Succeeded && problem->ifFeasible && fine_grid_ok ? 0 : 1;
    } catch (const RaptorError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
}
