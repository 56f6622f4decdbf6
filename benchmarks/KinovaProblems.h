// The Kinova example problems as the benchmarks build and solve them (shared by
// raptor_benchmarks and raptor_instruction_counts).
#ifndef RAPTOR_BENCHMARKS_KINOVA_PROBLEMS_H
#define RAPTOR_BENCHMARKS_KINOVA_PROBLEMS_H

#include <IpIpoptApplication.hpp>

#include <string>

#include "BenchmarkHelpers.h"
#include "InverseKinematicsProblem.h"
#include "KinovaTrajectoryOptimizer.h"
#include "MinimumTorqueProblem.h"
#include "RAPTOR.h"

namespace RAPTOR {
namespace bench {

/// "armour", "polynomial" (the trajectory example), "inverse_kinematics", "minimum_torque"; with
/// the tolerance each example solves to. Throws RaptorError for another name.
inline Ipopt::SmartPtr<Optimizer> kinova_problem(const std::string& which,
                                                 std::shared_ptr<const Model> model, double& tol) {
    const Kinova::TrajectoryTask scene = Kinova::TrajectoryTask::default_scene();
    if (which == "armour" || which == "polynomial") {
        Kinova::TrajectoryTask task = scene;
        task.polynomial = which == "polynomial";
        Ipopt::SmartPtr<Kinova::TrajectoryOptimizer> problem = new Kinova::TrajectoryOptimizer();
        problem->set_parameters(model, task);
        tol = 1e-6;
        return Ipopt::SmartPtr<Optimizer>(GetRawPtr(problem));
    }
    if (which == "inverse_kinematics") {
        Ipopt::SmartPtr<Kinova::InverseKinematicsProblem> problem =
            new Kinova::InverseKinematicsProblem();
        problem->set_parameters(model, scene.q0, Kinova::inverse_kinematics_target_position(),
                                Kinova::inverse_kinematics_target_rotation(), scene.boxes);
        tol = 1e-8;
        return Ipopt::SmartPtr<Optimizer>(GetRawPtr(problem));
    }
    if (which == "minimum_torque") {
        Ipopt::SmartPtr<Kinova::MinimumTorqueProblem> problem = new Kinova::MinimumTorqueProblem();
        problem->set_parameters(model, Kinova::minimum_torque_start(), Kinova::minimum_torque_end(),
                                24);
        tol = 1e-7;
        return Ipopt::SmartPtr<Optimizer>(GetRawPtr(problem));
    }
    throw RaptorError("kinova_problem: unknown problem '" + which + "'");
}

/// Solves with the examples' options (MUMPS, adaptive barrier, exact Hessian), silently.
inline void solve(Ipopt::SmartPtr<Optimizer> problem, double tol) {
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    app->Options()->SetNumericValue("tol", tol);
    app->Options()->SetNumericValue("constr_viol_tol", tol);
    app->Options()->SetStringValue("linear_solver", "mumps");
    app->Options()->SetStringValue("mu_strategy", "adaptive");
    app->Options()->SetIntegerValue("print_level", 0);
    app->Initialize();
    app->OptimizeTNLP(problem);
}

}  // namespace bench
}  // namespace RAPTOR

#endif
