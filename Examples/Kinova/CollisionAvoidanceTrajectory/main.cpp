// Kinova Gen3: a collision-free 1 s trajectory around box obstacles.
//
//   kinova_collision_avoidance_trajectory [--polynomial] [--urdf PATH] [--output DIR] [--N
//   instances]
//                                         [--derivative-test] [--timing] [--quiet]
//
// Prints the scene, shows that the straight joint-space motion collides, solves with Ipopt
// (exact sparse Jacobian and Hessian, MUMPS), prints the solve summary and the constraint table,
// checks the solution on a 1000-sample grid, and writes trajectory.csv (t, q, q_d, q_dd, tau)
// and, when gnuplot is installed, trajectory.png into the output folder.
#include <IpIpoptApplication.hpp>
#include <filesystem>
#include <iostream>

#include "KinovaCollisionSpheres.h"
#include "KinovaConstants.h"
#include "KinovaTrajectoryOptimizer.h"
#include "TrajectoryReport.h"

using namespace RAPTOR;

int main(int argc, char** argv) {
    std::string urdf = std::string(RAPTOR_ROBOTS_DIR) + "/kinova-gen3/gen3.urdf";
    std::string output = ".";
    bool polynomial = false, derivative_test = false, timing = false, quiet = false;
    int N = 16;
    for (int k = 1; k < argc; k++) {
        const std::string arg = argv[k];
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
        } else {
            std::cerr << "unknown argument '" << arg << "'\n"
                      << "usage: " << argv[0]
                      << " [--polynomial] [--urdf PATH] [--output DIR] [--derivative-test] "
                         "[--timing] [--quiet]\n";
            return 2;
        }
    }
    try {
        const auto model = std::make_shared<const Model>(Model::from_urdf(urdf));
        Kinova::TrajectoryTask task = Kinova::TrajectoryTask::default_scene();
        task.polynomial = polynomial;
        task.N = N;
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
        problem->collision->compute(problem->straight_motion(), false);
        int row = 0;
        const double clearance = problem->collision->g.minCoeff(&row);
        std::cout << "straight joint-space motion: smallest clearance " << clearance << " m ("
                  << problem->collision->row_description(row)
                  << "): " << (clearance < 0.0 ? "it collides" : "collision-free") << "\n\n";

        Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
        app->Options()->SetNumericValue("tol", 1e-6);
        app->Options()->SetNumericValue("constr_viol_tol", 1e-6);
        app->Options()->SetNumericValue("max_cpu_time", 120.0);
        app->Options()->SetIntegerValue("max_iter", 500);
        app->Options()->SetStringValue("linear_solver", "mumps");
        app->Options()->SetStringValue("hessian_approximation", "exact");
        app->Options()->SetStringValue("mu_strategy", "adaptive");
        app->Options()->SetIntegerValue("print_level", quiet ? 0 : 5);
        app->Options()->SetStringValue("print_timing_statistics", timing ? "yes" : "no");
        if (derivative_test) {
            app->Options()->SetStringValue("derivative_test", "second-order");
            app->Options()->SetNumericValue("derivative_test_perturbation", 1e-7);
            app->Options()->SetNumericValue("point_perturbation_radius", 0.1);
            app->Options()->SetIntegerValue("max_iter", 0);
        }
        if (app->Initialize() != Ipopt::Solve_Succeeded) {
            std::cerr << "Ipopt failed to initialize\n";
            return 1;
        }
        const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(problem);
        if (derivative_test) {
            return 0;
        }

        std::cout << "\nIpopt status " << static_cast<int>(status) << " ("
                  << (status == Ipopt::Solve_Succeeded ? "success" : "not solved") << "), "
                  << problem->iterations << " iterations, " << problem->solve_time
                  << " s, objective " << problem->obj_value << "\n";
        std::cout << "max constraint violation " << problem->max_violation
                  << (problem->max_violation_block.empty()
                          ? ""
                          : " in " + problem->max_violation_block + " (" +
                                problem->max_violation_where + ")")
                  << ", feasible: " << (problem->ifFeasible ? "yes" : "no") << "\n";
        std::cout << "solution z = " << problem->solution.transpose() << "\n\n";
        problem->summarize_constraints();
        if (timing) {
            std::cout << "\n";
            problem->print_timing_table();
        }

        std::filesystem::create_directories(output);
        const std::string csv = output + "/trajectory.csv";
        examples::FineGridLimits limits;
        limits.q_lower = Eigen::Map<const VecX>(Kinova::JOINT_LIMITS_LOWER, 7);
        limits.q_upper = Eigen::Map<const VecX>(Kinova::JOINT_LIMITS_UPPER, 7);
        limits.velocity = Eigen::Map<const VecX>(Kinova::VELOCITY_LIMITS, 7);
        limits.torque = Eigen::Map<const VecX>(Kinova::TORQUE_LIMITS, 7);
        limits.spheres = Kinova::collision_spheres();
        limits.boxes = task.boxes;
        const auto fine = Kinova::make_trajectory(task, 1000, Uniform);
        std::cout << "\n";
        const examples::FineGridReport report =
            examples::evaluate_on_fine_grid(model, fine, problem->solution, limits, csv);
        examples::print_report(report);
        // Between the optimization's instances the spheres may come closer than the safety
        // margin, but must not touch an obstacle; limits must hold to the solver's tolerance.
        const bool fine_grid_ok = report.position_margin >= -1e-6 &&
                                  report.velocity_margin >= -1e-6 &&
                                  report.torque_margin >= -1e-6 && report.min_clearance >= 0.0;
        std::cout << "fine grid: "
                  << (fine_grid_ok ? "inside all limits and clear of every obstacle" : "VIOLATED")
                  << "\n";
        std::cout << "wrote " << csv << "\n";
        const std::string png =
            examples::plot_with_gnuplot(csv, output + "/trajectory.png", 7, limits);
        if (!png.empty()) {
            std::cout << "wrote " << png << "\n";
        }
        return status == Ipopt::Solve_Succeeded && problem->ifFeasible && fine_grid_ok ? 0 : 1;
    } catch (const RaptorError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
}
