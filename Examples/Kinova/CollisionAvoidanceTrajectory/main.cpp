// Kinova Gen3: a collision-free 1 s trajectory around box obstacles.
//
//   kinova_collision_avoidance_trajectory [--polynomial] [--urdf PATH] [--output DIR] [--N
//   instances]
//                                         [--derivative-test] [--timing] [--quiet] [--linear-solver
//                                         raptor|mumps]
//
// Prints the scene, shows that the straight joint-space motion collides, solves with Ipopt
// (exact sparse Jacobian and Hessian, RAPTOR's KKT solver), prints the solve summary and the
// constraint table, checks the solution on a 1000-sample grid, certifies what it can for every t
// (Certification/README.md), and writes trajectory.csv (t, q,
// q_d, q_dd, tau) and, when gnuplot is installed, trajectory.png into the output folder.
#include <IpIpoptApplication.hpp>
#include <filesystem>
#include <iostream>

#include "KinovaCollisionSpheres.h"
#include "KinovaConstants.h"
#include "KinovaTrajectoryOptimizer.h"
#include "SolveHelpers.h"
#include "TrajectoryReport.h"

using namespace RAPTOR;

int main(int argc, char** argv) {
    std::string urdf = std::string(RAPTOR_ROBOTS_DIR) + "/kinova-gen3/gen3.urdf";
    std::string output = ".";
    bool polynomial = false, derivative_test = false, timing = false, quiet = false;
    int N = 16, threads = 1;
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
        if (arg == "--polynomial") {
            polynomial = true;
        } else if (arg == "--derivative-test") {
            derivative_test = true;
        } else if (arg == "--timing") {
            timing = true;
        } else if (arg == "--quiet") {
            quiet = true;
        } else if ((arg == "--urdf" || arg == "--output") && k + 1 < argc) {
            (arg == "--urdf" ? urdf : output) = argv[++k];
        } else if (arg == "--N" && k + 1 < argc) {
            N = std::atoi(argv[++k]);
        } else if (arg == "--threads" && k + 1 < argc) {
            threads = std::atoi(argv[++k]);
        } else {
            std::cerr << "unknown argument '" << arg << "'\n"
                      << "usage: " << argv[0]
                      << " [--polynomial] [--urdf PATH] [--output DIR] [--derivative-test] "
                         "[--timing] [--quiet] [--linear-solver raptor|mumps] [--no-repair]\n";
            return 2;
        }
    }
    try {
        const auto model = std::make_shared<const Model>(Model::from_urdf(urdf));
        Kinova::TrajectoryTask task = Kinova::TrajectoryTask::default_scene();
        task.polynomial = polynomial;
        task.N = N;
        task.threads = threads;
        Ipopt::SmartPtr<Kinova::TrajectoryOptimizer> problem = new Kinova::TrajectoryOptimizer();
        problem->set_parameters(model, task);
        std::cout << "Kinova Gen3, "
                  << (polynomial ? "Polynomial (degree 7)" : "ArmourBezierCurves")
                  << " trajectory, T = " << task.T << " s, N = " << task.N
                  << " Chebyshev instances, " << problem->traj->varLength << " variables, "
                  << problem->num_constraints() << " constraints\n";
        std::cout << "start q0 = " << task.q0.transpose()
                  << "\ngoal      = " << task.q_goal.transpose() << "\n";
        for (const auto& box : task.boxes) {
            std::cout << "obstacle " << box.name << ": centre (" << box.center.transpose()
                      << "), half-sizes (" << box.half_sizes.transpose() << ")\n";
        }

        // The straight joint-space motion runs into the obstacles: its smallest sphere clearance.
        print_clearance(*problem->collision, problem->straight_motion(),
                        "straight joint-space motion");

        settings.quiet = quiet;
        settings.timing = timing;
        settings.derivative_test = derivative_test;
        settings.derivative_test_perturbation = 1e-7;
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

        print_solve_summary(*problem, status);
        std::cout << "solution z = " << problem->solution.transpose() << "\n\n";
        problem->summarize_constraints();
        problem->print_fine_grid_verdict();
        print_certification(*problem);  // for every t, not only at the samples
        if (timing) {
            std::cout << "\n";
            problem->print_timing_table();
        }

        std::cout << "\n";
        const bool fine_grid_ok = write_solution_files(
            output, "trajectory", model, Kinova::make_trajectory(task, 1000, Uniform),
            problem->solution, Kinova::fine_grid_limits(task.boxes), "end_effector_link",
            std::string("Kinova Gen3, ") + (polynomial ? "Polynomial" : "ArmourBezierCurves") +
                " trajectory around the boxes");
        return status == Ipopt::Solve_Succeeded && problem->ifFeasible && fine_grid_ok ? 0 : 1;
    } catch (const RaptorError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
}
