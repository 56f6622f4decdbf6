#include "SolveHelpers.h"

#include <cmath>
#include <iostream>

namespace RAPTOR {
namespace examples {

Ipopt::SmartPtr<Ipopt::IpoptApplication> make_ipopt(const SolverSettings& settings) {
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    app->Options()->SetNumericValue("tol", settings.tol);
    app->Options()->SetNumericValue("constr_viol_tol", settings.tol);
    app->Options()->SetNumericValue("max_cpu_time", 120.0);
    app->Options()->SetIntegerValue("max_iter", 500);
    app->Options()->SetStringValue("linear_solver", "mumps");
    app->Options()->SetStringValue("hessian_approximation", "exact");
    app->Options()->SetStringValue("mu_strategy", "adaptive");
    app->Options()->SetIntegerValue("print_level", settings.quiet ? 0 : 5);
    app->Options()->SetStringValue("print_timing_statistics", settings.timing ? "yes" : "no");
    if (settings.derivative_test) {
        app->Options()->SetStringValue("derivative_test", "second-order");
        app->Options()->SetNumericValue("derivative_test_perturbation",
                                        settings.derivative_test_perturbation);
        app->Options()->SetNumericValue("point_perturbation_radius", 0.1);
        app->Options()->SetIntegerValue("max_iter", 0);
    }
    if (app->Initialize() != Ipopt::Solve_Succeeded) {
        throw RaptorError("Ipopt failed to initialize");
    }
    return app;
}

void print_solve_summary(const Optimizer& problem, Ipopt::ApplicationReturnStatus status) {
    std::cout << "\nIpopt status " << static_cast<int>(status) << " ("
              << (status == Ipopt::Solve_Succeeded ? "success" : "not solved") << "), "
              << problem.iterations << " iterations, " << problem.solve_time << " s, objective "
              << problem.obj_value << "\nmax constraint violation " << problem.max_violation
              << (problem.max_violation_block.empty()
                      ? ""
                      : " in " + problem.max_violation_block + " (" + problem.max_violation_where +
                            ")")
              << ", feasible: " << (problem.ifFeasible ? "yes" : "no") << "\n";
}

double print_clearance(CollisionAvoidance& collision, const VecX& z, const std::string& what) {
    collision.compute(z, false);
    int row = 0;
    const double clearance = collision.g.minCoeff(&row);
    std::cout << what << ": smallest clearance " << clearance << " m ("
              << collision.row_description(row)
              << "): " << (clearance < 0.0 ? "it collides" : "collision-free") << "\n";
    return clearance;
}

bool fine_grid_ok(const FineGridReport& report) {
    // Between the optimization's instances the spheres may come closer than the safety margin,
    // but must not touch an obstacle; limits must hold to the solver's tolerance.
    const bool ok = report.position_margin >= -1e-6 && report.velocity_margin >= -1e-6 &&
                    report.torque_margin >= -1e-6 &&
                    (!std::isfinite(report.min_clearance) || report.min_clearance >= 0.0);
    std::cout << "fine grid: "
              << (ok ? "inside all limits and clear of every obstacle" : "VIOLATED") << "\n";
    return ok;
}

}  // namespace examples
}  // namespace RAPTOR
