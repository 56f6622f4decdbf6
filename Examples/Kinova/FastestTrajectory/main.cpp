// Kinova Gen3: the fastest collision-free motion of the main scene within the joint position,
// velocity and torque limits. The duration T is a decision variable (TimeScaled).
//
//   kinova_fastest_trajectory [--effort-weight W] [--degree D] [--N instances] [--urdf PATH]
//                             [--output DIR] [--derivative-test] [--timing] [--quiet] [--no-repair]
//                             [--linear-solver raptor|mumps]
//
// Prints the scene, solves min T (or T + W * integral |tau|^2 dt), prints T, the constraint
// table, which limits are active where, the fine-grid verdict, and writes trajectory.csv (t, q,
// q_d, q_dd, tau), trajectory.png (gnuplot) and trajectory.html (the 3D viewer).
#include <IpIpoptApplication.hpp>
#include <filesystem>
#include <iostream>

#include "FastestTrajectoryProblem.h"
#include "SolveHelpers.h"
#include "TrajectoryReport.h"

using namespace RAPTOR;

int main(int argc, char** argv) {
    std::string urdf = std::string(RAPTOR_ROBOTS_DIR) + "/kinova-gen3/gen3.urdf";
    std::string output = ".";
    bool derivative_test = false, quiet = false, timing = false, with_armature = false;
    Kinova::FastestTask task;
    SolverSettings settings;
    RepairSettings repair;
    // A minimum-time motion rides its limits over whole stretches, so the fine-grid repair
    // usually needs more rounds than a fixed-duration plan.
    repair.max_rounds = 10;
    for (int k = 1; k < argc; k++) {
        const std::string arg = argv[k];
        if (parse_linear_solver_flag(argc, argv, k, settings)) {
            continue;
        }
        if (arg == "--no-repair") {
            repair.enabled = false;
        } else if (arg == "--derivative-test") {
            derivative_test = true;
        } else if (arg == "--timing") {
            timing = true;
        } else if (arg == "--quiet") {
            quiet = true;
        } else if ((arg == "--urdf" || arg == "--output") && k + 1 < argc) {
            (arg == "--urdf" ? urdf : output) = argv[++k];
        } else if (arg == "--N" && k + 1 < argc) {
            task.N = std::atoi(argv[++k]);
        } else if (arg == "--repair-rounds" && k + 1 < argc) {
            repair.max_rounds = std::atoi(argv[++k]);
        } else if (arg == "--uniform") {
            task.grid = Uniform;
        } else if (arg == "--T-guess" && k + 1 < argc) {
            task.T_guess = std::atof(argv[++k]);
        } else if (arg == "--degree" && k + 1 < argc) {
            task.degree = std::atoi(argv[++k]);
        } else if (arg == "--no-acceleration-limits") {
            task.acceleration_limits = false;
        } else if (arg == "--armature") {
            with_armature = true;
        } else if (arg == "--effort-weight" && k + 1 < argc) {
            task.effort_weight = std::atof(argv[++k]);
        } else {
            std::cerr
                << "unknown argument '" << arg << "'\n"
                << "usage: " << argv[0]
                << " [--effort-weight W] [--degree D] [--N instances] [--uniform] [--T-guess T] "
                   "[--repair-rounds K] [--no-acceleration-limits] [--armature] [--urdf PATH] "
                   "[--output DIR] [--derivative-test] [--timing] [--quiet] [--no-repair] "
                   "[--linear-solver raptor|mumps]\n";
            return 2;
        }
    }
    try {
        // The URDF has no armature; --armature adds the project's estimate (KinovaConstants.h),
        // so that the torque limits hold with the motors' own inertia.
        const Model loaded = Model::from_urdf(urdf);
        const auto model = std::make_shared<const Model>(
            with_armature
                ? loaded.with_armature(Eigen::Map<const VecX>(Kinova::ARMATURE_ESTIMATE, 7))
                : loaded);
        Ipopt::SmartPtr<Kinova::FastestTrajectoryProblem> problem =
            new Kinova::FastestTrajectoryProblem();
        problem->set_parameters(model, task);
        std::cout << "Kinova Gen3, fastest motion: TimeScaled(Polynomial degree " << task.degree
                  << "), N = " << task.N << " Chebyshev instances, T in [" << task.T_lower << ", "
                  << task.T_upper << "] s, " << problem->traj->varLength << " variables, "
                  << problem->num_constraints() << " constraints, cost "
                  << (task.effort_weight > 0.0
                          ? "T + " + to_string(task.effort_weight) + " * integral |tau|^2 dt"
                          : std::string("T"))
                  << "\n"
                  << "limits: user-guide positions, velocities, "
                  << (task.acceleration_limits ? "accelerations, " : "(accelerations off), ")
                  << "torques; torques with "
                  << (with_armature ? "the armature estimate (0.43 / 0.24 kg m^2)"
                                    : "no armature (the URDF's)")
                  << "\n";
        std::cout << "start q0 = " << task.scene.q0.transpose()
                  << "\ngoal      = " << task.scene.q_goal.transpose() << "\n";
        print_clearance(*problem->collision, problem->straight_motion(),
                        "straight joint-space motion");

        // Start from the collision-free 1 s motion (a first, fixed-duration solve).
        problem->initial_guess = problem->feasible_start(settings);
        std::cout << "start: the collision-free T = "
                  << problem->scaled->duration(problem->initial_guess)
                  << " s motion of the fixed-duration problem\n";
        settings.quiet = quiet;
        settings.timing = timing;
        settings.derivative_test = derivative_test;
        settings.derivative_test_perturbation = 1e-7;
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
        const double T = problem->scaled->duration(problem->solution);
        std::cout << "fastest duration T = " << T << " s\n\n";
        problem->summarize_constraints();
        std::cout << "\nactive limits (the rows that set T):\n";
        print_active_rows(*problem);
        problem->print_fine_grid_verdict();
        print_certification(*problem);  // for every t, not only at the samples
        if (timing) {
            std::cout << "\n";
            problem->print_timing_table();
        }

        std::cout << "\n";
        FineGridLimits limits = Kinova::fine_grid_limits(task.scene.boxes);
        if (task.acceleration_limits) {
            limits.acceleration = Eigen::Map<const VecX>(Kinova::ACCELERATION_LIMITS, 7);
        }
        const bool fine_grid_ok = write_solution_files(
            output, "trajectory", model,
            std::make_shared<TimeScaled>(
                std::make_shared<Polynomial>(1.0, 1000, 7, Uniform, task.degree), T),
            problem->solution, limits, "end_effector_link",
            "Kinova Gen3, the fastest motion around the boxes (T = " + to_string(T) + " s)");
        return status == Ipopt::Solve_Succeeded && problem->ifFeasible && fine_grid_ok ? 0 : 1;
    } catch (const RaptorError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
}
