#ifndef RAPTOR_EXAMPLES_SOLVE_HELPERS_H
#define RAPTOR_EXAMPLES_SOLVE_HELPERS_H

// The Ipopt set-up and the reports the example programs share.

#include <IpIpoptApplication.hpp>

#include "CollisionAvoidance.h"
#include "Optimizer.h"
#include "TrajectoryReport.h"

namespace RAPTOR {
namespace examples {

struct SolverSettings {
    double tol = 1e-6;  // tol and constr_viol_tol
    bool quiet = false;
    bool timing = false;           // Ipopt's print_timing_statistics
    bool derivative_test = false;  // second-order derivative checker at the start, no iterations
    double derivative_test_perturbation = 1e-8;  // Ipopt's default
};

/// An initialized Ipopt application: MUMPS, exact Hessian, adaptive barrier, max_cpu_time
/// 120 s (3.11 has no max_wall_time). Throws RaptorError when Ipopt does not initialize.
Ipopt::SmartPtr<Ipopt::IpoptApplication> make_ipopt(const SolverSettings& settings);

/// Status, iterations, time, objective, largest violation and where, feasibility.
void print_solve_summary(const Optimizer& problem, Ipopt::ApplicationReturnStatus status);

/// Prints and returns the smallest sphere clearance of a motion z (negative: it collides).
double print_clearance(CollisionAvoidance& collision, const VecX& z, const std::string& what);

/// Limits hold to 1e-6 on the fine grid and, when obstacles were checked, every clearance is
/// >= 0. Prints the verdict.
bool fine_grid_ok(const FineGridReport& report);

}  // namespace examples
}  // namespace RAPTOR

#endif
