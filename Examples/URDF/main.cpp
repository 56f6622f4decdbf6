// A trajectory planner for any URDF arm, driven by a YAML task file.
//
//   urdf_planner TASK.yaml [--output DIR] [--N instances] [--duration T] [--threads T]
//                [--derivative-test] [--derivative-test-perturbation H] [--quiet] [--linear-solver
//                raptor|mumps]
//
// Reads the task (robot, end-effector frame, start state, goal configuration or pose,
// obstacles, T, N, trajectory type, limits; see README.md), solves it with Ipopt, prints the
// solve summary and the constraint table, checks the solution on a 1000-sample grid, and writes
// trajectory.csv (t, q, q_d, q_dd, tau) and, with gnuplot, trajectory.png. Mesh geometry in the
// URDF is ignored: dynamics come from <inertial>, collision from the task's spheres.
#include <IpIpoptApplication.hpp>
#include <filesystem>
#include <iostream>

#include "Planner.h"
#include "SolveHelpers.h"
#include "TrajectoryReport.h"

using namespace RAPTOR;

int main(int argc, char** argv) {
    std::string task_path, output;
    bool derivative_test = false, quiet = false;
    int instances = 0;           // 0: the task file's
    double duration = 0.0;       // 0: the task file's
    double perturbation = 1e-8;  // Ipopt's default step for the derivative checker
    int threads = 1;
    examples::SolverSettings settings;
    RepairSettings repair;
    for (int k = 1; k < argc; k++) {
        const std::string arg = argv[k];
        if (examples::parse_linear_solver_flag(argc, argv, k, settings)) {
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
        } else if (arg == "--output" && k + 1 < argc) {
            output = argv[++k];
        } else if (arg == "--derivative-test-perturbation" && k + 1 < argc) {
            perturbation = std::atof(argv[++k]);
        } else if (arg == "--threads" && k + 1 < argc) {
            threads = std::atoi(argv[++k]);
        } else if (arg == "--duration" && k + 1 < argc) {
            duration = std::atof(argv[++k]);
        } else if (arg == "--N" && k + 1 < argc) {
            instances = std::atoi(argv[++k]);
        } else if (task_path.empty() && arg.rfind("--", 0) != 0) {
            task_path = arg;
        } else {
            task_path.clear();
            break;
        }
    }
    if (task_path.empty()) {
        std::cerr << "usage: " << argv[0]
                  << " TASK.yaml [--output DIR] [--N instances] [--duration T] [--threads T]"
                     " [--derivative-test] [--derivative-test-perturbation H] [--quiet] "
                     "[--linear-solver raptor|mumps] [--no-repair]\n";
        return 2;
    }
    try {
        planner::PlannerTask task = planner::load_task(task_path);
        for (const std::string& warning : task.warnings) {
            std::cerr << "warning: " << task.urdf << ": " << warning << "\n";
        }
        if (instances >= 2) {
            task.instances = instances;
        }
        if (duration > 0.0) {
            task.duration = duration;
        }
        Ipopt::SmartPtr<planner::Planner> problem = new planner::Planner();
        problem->set_parameters(task);
        if (threads < 1) {
            throw RaptorError("--threads: " + std::to_string(threads) + ", expected >= 1");
        }
        problem->dynamics->set_num_threads(threads);
        if (problem->collision) {
            problem->collision->set_num_threads(threads);
        }
        const Model& model = *task.model;
        std::cout << "robot " << model.name() << " (" << task.urdf << "): " << model.nv()
                  << " joints, end effector " << task.end_effector << "\n"
                  << task.trajectory << " trajectory, T = "
                  << (task.free_duration ? "free in [" + to_string(task.duration_lower) + ", " +
                                               to_string(task.duration_upper) + "]"
                                         : to_string(task.duration))
                  << " s, N = " << task.instances << ", " << problem->traj->varLength
                  << " variables, " << problem->num_constraints() << " constraints, "
                  << task.spheres.size() << " collision spheres, "
                  << task.boxes.size() + task.sphere_obstacles.size() << " obstacles\n";
        if (task.goal_q && problem->collision) {
            examples::print_clearance(*problem->collision, problem->straight_motion(),
                                      "straight joint-space motion");
        }

        settings.quiet = quiet;
        settings.derivative_test = derivative_test;
        settings.derivative_test_perturbation = perturbation;
        // Solve, verify on a 1000-sample grid and repair (RepairSettings; --no-repair: off).
        repair.enabled = repair.enabled && !derivative_test;
        if (task.free_duration) {
            // A minimum-time motion rides its limits over whole stretches: the fine-grid repair
            // needs more rounds than for a fixed duration.
            repair.max_rounds = std::max(repair.max_rounds, 10);
        }
        const Ipopt::ApplicationReturnStatus status = problem->solve(settings, repair);
        if (examples::report_setup_failure(status)) {
            return 1;
        }
        if (derivative_test) {
            return 0;
        }
        examples::print_solve_summary(*problem, status);
        if (task.free_duration) {
            std::cout << "duration T = " << problem->solution(problem->traj->duration_index())
                      << " s\n";
        }
        problem->summarize_constraints();
        if (task.free_duration) {
            std::cout << "active limits (the rows that set T):\n";
            examples::print_active_rows(*problem);
        }
        problem->print_fine_grid_verdict();

        const std::string folder = output.empty() ? task.output : output;
        examples::FineGridLimits limits;
        limits.q_lower = task.position_lower;
        limits.q_upper = task.position_upper;
        limits.velocity = task.velocity_limit;
        limits.torque = task.torque_limit;
        limits.spheres = task.spheres;
        limits.boxes = task.boxes;
        limits.sphere_obstacles = task.sphere_obstacles;
        const bool fine_grid_ok = examples::write_solution_files(
            folder, "trajectory", task.model, problem->make_trajectory(1000, Uniform),
            problem->solution, limits, task.end_effector,
            model.name() + ": " + std::filesystem::path(task.file).filename().string());
        return status == Ipopt::Solve_Succeeded && problem->ifFeasible && fine_grid_ok ? 0 : 1;
    } catch (const RaptorError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
}
