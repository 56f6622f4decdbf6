// Kinova Gen3 inverse kinematics: a configuration whose end effector reaches a given pose
// (position and orientation), inside the joint limits and clear of box obstacles.
//
//   kinova_collision_avoidance_inverse_kinematics [--urdf PATH] [--output DIR] [--derivative-test]
//   [--quiet]
//   [--linear-solver raptor|mumps] [--no-repair]
//
// The decision vector is the configuration itself (Plain trajectory, one instance). Rows:
// JointLimits (joints 2, 4, 6), CollisionAvoidance (24 spheres x 3 boxes, >= 1 cm) and
// KinematicsConstraints on end_effector_link (3 position rows, 3 orientation rows through the
// rotation's logarithm, all equal to zero within 1e-6). Cost: stay near the start
// configuration, |q - q_start|^2. Prints the solve summary, the pose error and the clearance.
#include <IpIpoptApplication.hpp>
#include <filesystem>
#include <iostream>

#include "InverseKinematicsProblem.h"
#include "KinovaCollisionSpheres.h"
#include "KinovaConstants.h"
#include "KinovaTrajectoryOptimizer.h"
#include "SolveHelpers.h"

using namespace RAPTOR;

using Kinova::InverseKinematicsProblem;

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
        if (arg == "--output" && k + 1 < argc) {
            output = argv[++k];
            continue;
        }
        if (arg == "--derivative-test") {
            derivative_test = true;
        } else if (arg == "--quiet") {
            quiet = true;
        } else if (arg == "--urdf" && k + 1 < argc) {
            urdf = argv[++k];
        } else {
            std::cerr
                << "usage: " << argv[0]
                << " [--urdf PATH] [--output DIR] [--derivative-test] [--quiet] [--linear-solver "
                   "raptor|mumps] [--no-repair]\n";
            return 2;
        }
    }
    try {
        const auto model = std::make_shared<const Model>(Model::from_urdf(urdf));
        const Kinova::TrajectoryTask scene = Kinova::TrajectoryTask::default_scene();
        const Eigen::Vector3d p_target = Kinova::inverse_kinematics_target_position();
        const Eigen::Matrix3d R_target = Kinova::inverse_kinematics_target_rotation();
        Ipopt::SmartPtr<InverseKinematicsProblem> problem = new InverseKinematicsProblem();
        problem->set_parameters(model, scene.q0, p_target, R_target, scene.boxes);
        std::cout << "Kinova Gen3 inverse kinematics: end_effector_link to ("
                  << p_target.transpose() << "), pointing down, around " << scene.boxes.size()
                  << " boxes; " << problem->num_constraints() << " constraints\n";

        settings.tol = 1e-8;
        settings.quiet = quiet;
        settings.derivative_test = derivative_test;
        // Solve, verify on a 1000-sample grid and repair (RepairSettings; --no-repair: off).
        repair.enabled = repair.enabled && !derivative_test;
        const Ipopt::ApplicationReturnStatus status = problem->solve(settings, repair);
        if (report_setup_failure(status)) {
            return 1;
        }
        if (derivative_test) {
            return 0;
        }
        std::cout << "Ipopt status " << static_cast<int>(status) << " (" << describe_status(status)
                  << "), " << problem->iterations << " iterations, " << problem->solve_time
                  << " s\nq = " << problem->solution.transpose() << "\n";
        problem->pose->compute(problem->solution, false);
        problem->collision->compute(problem->solution, false);
        std::cout << "position error " << problem->pose->g.head(3).norm()
                  << " m, orientation error " << problem->pose->g.tail(3).norm()
                  << " rad, smallest clearance " << problem->collision->g.minCoeff()
                  << " m (safety margin 0.01 m)\n";
        problem->summarize_constraints();

        // The start and the solution, one second apart, in the viewer.
        std::filesystem::create_directories(output);
        ViewerSamples samples;
        samples.t = Eigen::Vector2d(0.0, 1.0);
        samples.q = {scene.q0, problem->solution};
        const FineGridLimits limits = Kinova::fine_grid_limits(scene.boxes);
        write_viewer(output + "/inverse_kinematics.html", model, samples, limits,
                     "end_effector_link",
                     "Kinova Gen3 inverse kinematics: start (t = 0) and solution (t = 1)");
        return status == Ipopt::Solve_Succeeded && problem->ifFeasible ? 0 : 1;
    } catch (const RaptorError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
}
