#include "SolveHelpers.h"

#include <cmath>
#include <iostream>

namespace RAPTOR {
namespace examples {

bool parse_linear_solver_flag(int argc, char** argv, int& k, SolverSettings& settings) {
    if (std::string(argv[k]) != "--linear-solver" || k + 1 >= argc) {
        return false;
    }
    settings.linear_solver = argv[++k];
    return true;
}

bool report_setup_failure(Ipopt::ApplicationReturnStatus status) {
    if (!is_setup_failure(status)) {
        return false;
    }
    std::cerr << "Ipopt did not solve: " << describe_status(status) << "\n";
    return true;
}

void print_solve_summary(const Optimizer& problem, Ipopt::ApplicationReturnStatus status) {
    std::cout << "\nIpopt status " << static_cast<int>(status) << " (" << describe_status(status)
              << "), " << problem.iterations << " iterations, " << problem.solve_time
              << " s, objective " << problem.obj_value << "\nmax constraint violation "
              << problem.max_violation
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
