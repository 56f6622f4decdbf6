// A trajectory planner for any URDF arm, driven by a YAML task file.
//
//   urdf_planner TASK.yaml [--output DIR] [--N instances] [--derivative-test] [--quiet]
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
#include "TrajectoryReport.h"

using namespace RAPTOR;

int main(int argc, char** argv) {
    std::string task_path, output;
    bool derivative_test = false, quiet = false;
    int instances = 0;  // 0: the task file's
    for (int k = 1; k < argc; k++) {
        const std::string arg = argv[k];
        if (arg == "--derivative-test") {
            derivative_test = true;
        } else if (arg == "--quiet") {
            quiet = true;
        } else if (arg == "--output" && k + 1 < argc) {
            output = argv[++k];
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
                  << " TASK.yaml [--output DIR] [--N instances] [--derivative-test] [--quiet]\n";
        return 2;
    }
    try {
        planner::PlannerTask task = planner::load_task(task_path);
        if (instances >= 2) {
            task.instances = instances;
        }
        Ipopt::SmartPtr<planner::Planner> problem = new planner::Planner();
        problem->set_parameters(task);
        const Model& model = *task.model;
        std::cout << "robot " << model.name() << " (" << task.urdf << "): " << model.nv()
                  << " joints, end effector " << task.end_effector << "\n"
                  << task.trajectory << " trajectory, T = " << task.duration
                  << " s, N = " << task.instances << ", " << problem->traj->varLength
                  << " variables, " << problem->num_constraints() << " constraints, "
                  << task.spheres.size() << " collision spheres, "
                  << task.boxes.size() + task.sphere_obstacles.size() << " obstacles\n";
        if (task.goal_q && problem->collision) {
            problem->collision->compute(problem->straight_motion(), false);
            int row = 0;
            const double clearance = problem->collision->g.minCoeff(&row);
            std::cout << "straight joint-space motion: smallest clearance " << clearance << " m ("
                      << problem->collision->row_description(row)
                      << "): " << (clearance < 0.0 ? "it collides" : "collision-free") << "\n";
        }

        Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
        app->Options()->SetNumericValue("tol", 1e-6);
        app->Options()->SetNumericValue("constr_viol_tol", 1e-6);
        app->Options()->SetNumericValue("max_cpu_time", 120.0);
        app->Options()->SetIntegerValue("max_iter", 500);
        app->Options()->SetStringValue("linear_solver", "mumps");
        app->Options()->SetStringValue("mu_strategy", "adaptive");
        app->Options()->SetIntegerValue("print_level", quiet ? 0 : 5);
        if (derivative_test) {
            app->Options()->SetStringValue("derivative_test", "second-order");
            app->Options()->SetNumericValue("point_perturbation_radius", 0.1);
            app->Options()->SetIntegerValue("max_iter", 0);
        }
        if (app->Initialize() != Ipopt::Solve_Succeeded) {
            return 1;
        }
        const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(problem);
        if (derivative_test) {
            return 0;
        }
        std::cout << "Ipopt status " << static_cast<int>(status) << " ("
                  << (status == Ipopt::Solve_Succeeded ? "success" : "not solved") << "), "
                  << problem->iterations << " iterations, " << problem->solve_time
                  << " s, objective " << problem->obj_value << "\nmax constraint violation "
                  << problem->max_violation
                  << (problem->max_violation_block.empty()
                          ? ""
                          : " in " + problem->max_violation_block + " (" +
                                problem->max_violation_where + ")")
                  << ", feasible: " << (problem->ifFeasible ? "yes" : "no") << "\n";
        problem->summarize_constraints();

        const std::string folder = output.empty() ? task.output : output;
        std::filesystem::create_directories(folder);
        examples::FineGridLimits limits;
        limits.q_lower = task.position_lower;
        limits.q_upper = task.position_upper;
        limits.velocity = task.velocity_limit;
        limits.torque = task.torque_limit;
        limits.spheres = task.spheres;
        limits.boxes = task.boxes;
        limits.sphere_obstacles = task.sphere_obstacles;
        const std::string csv = folder + "/trajectory.csv";
        const examples::FineGridReport report = examples::evaluate_on_fine_grid(
            task.model, problem->make_trajectory(1000, Uniform), problem->solution, limits, csv);
        examples::print_report(report);
        const bool fine_grid_ok = report.position_margin >= -1e-6 &&
                                  report.velocity_margin >= -1e-6 &&
                                  report.torque_margin >= -1e-6 && report.min_clearance >= 0.0;
        std::cout << "fine grid: "
                  << (fine_grid_ok ? "inside all limits and clear of every obstacle" : "VIOLATED")
                  << "\nwrote " << csv << "\n";
        const std::string png =
            examples::plot_with_gnuplot(csv, folder + "/trajectory.png", model.nv(), limits);
        if (!png.empty()) {
            std::cout << "wrote " << png << "\n";
        }
        return status == Ipopt::Solve_Succeeded && problem->ifFeasible && fine_grid_ok ? 0 : 1;
    } catch (const RaptorError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
}
