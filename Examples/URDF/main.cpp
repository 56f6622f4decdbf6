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

using namespace RAPTOR;

int main(int argc, char** argv) {
    std::string task_path, output;
    bool derivative_test = false;
    planner::PlanOptions options;
    for (int k = 1; k < argc; k++) {
        const std::string arg = argv[k];
        if (parse_linear_solver_flag(argc, argv, k, options.solver)) {
            continue;
        }
        if (arg == "--no-repair") {
            options.repair.enabled = false;
        } else if (arg == "--derivative-test") {
            derivative_test = true;
        } else if (arg == "--quiet") {
            options.solver.quiet = true;
        } else if (arg == "--output" && k + 1 < argc) {
            output = argv[++k];
        } else if (arg == "--derivative-test-perturbation" && k + 1 < argc) {
            options.solver.derivative_test_perturbation = std::atof(argv[++k]);
        } else if (arg == "--threads" && k + 1 < argc) {
            options.threads = std::atoi(argv[++k]);
        } else if (arg == "--duration" && k + 1 < argc) {
            options.duration = std::atof(argv[++k]);
        } else if (arg == "--N" && k + 1 < argc) {
            options.instances = std::atoi(argv[++k]);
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
        const planner::PlannerTask task = planner::load_task(task_path);
        for (const std::string& warning : task.warnings) {
            std::cerr << "warning: " << task.urdf << ": " << warning << "\n";
        }
        Ipopt::SmartPtr<planner::Planner> problem = planner::make_planner(task, options);
        const planner::PlannerTask& t = problem->task;  // with the options applied
        std::cout << "robot " << t.model->name() << " (" << t.urdf << "): " << t.model->nv()
                  << " joints, end effector " << t.end_effector << "\n"
                  << t.trajectory << " trajectory, T = "
                  << (t.free_duration ? "free in [" + to_string(t.duration_lower) + ", " +
                                            to_string(t.duration_upper) + "]"
                                      : to_string(t.duration))
                  << " s, N = " << t.instances << ", " << problem->traj->varLength << " variables, "
                  << problem->num_constraints() << " constraints, " << t.spheres.size()
                  << " collision spheres, " << t.boxes.size() + t.sphere_obstacles.size()
                  << " obstacles\n"
                  << "limits: positions, velocities, torques"
                  << (t.acceleration_limit.size() > 0
                          ? ", accelerations (from " + t.acceleration_source + ")"
                      : t.acceleration_source.empty() ? ""
                                                      : "; accelerations: " + t.acceleration_source)
                  << "; torques include "
                  << (t.model->armature().cwiseAbs().maxCoeff() > 0.0 ? "the model's armature"
                                                                      : "no armature")
                  << "\n";
        if (t.goal_q && problem->collision) {
            print_clearance(*problem->collision, problem->straight_motion(),
                            "straight joint-space motion");
        }
        options.solver.derivative_test = derivative_test;
        // Solve, verify on a 1000-sample grid and repair (--no-repair: off).
        options.repair.enabled = options.repair.enabled && !derivative_test;
        options.repair.certify = true;  // and certify it for every t (Certification/README.md)
        const Ipopt::ApplicationReturnStatus status = planner::solve_planner(*problem, options);
        if (report_setup_failure(status)) {
            return 1;
        }
        if (derivative_test) {
            return 0;
        }
        print_solve_summary(*problem, status);
        if (t.free_duration) {
            std::cout << "duration T = " << problem->solution(problem->traj->duration_index())
                      << " s\n";
        }
        problem->summarize_constraints();
        if (t.free_duration) {
            std::cout << "active limits (the rows that set T):\n";
            print_active_rows(*problem);
        }
        problem->print_fine_grid_verdict();
        print_certification(*problem);  // for every t, not only at the samples
        const bool fine_grid_ok = write_solution_files(
            output.empty() ? t.output : output, "trajectory", t.model,
            problem->make_trajectory(1000, Uniform), problem->solution,
            planner::fine_grid_limits(t), t.end_effector,
            t.model->name() + ": " + std::filesystem::path(t.file).filename().string());
        return status == Ipopt::Solve_Succeeded && problem->ifFeasible && fine_grid_ok ? 0 : 1;
    } catch (const RaptorError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
}
