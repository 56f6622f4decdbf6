#ifndef RAPTOR_IPOPT_SETUP_H
#define RAPTOR_IPOPT_SETUP_H

#include <IpIpoptApplication.hpp>
#include <map>
#include <string>

namespace RAPTOR {

/// The Ipopt options RAPTOR's examples and benchmarks solve with; a user may start from them.
struct SolverSettings {
    double tol = 1e-6;  // tol and constr_viol_tol
    int max_iter = 500;
    double max_cpu_time = 120.0;  // wall seconds with RAPTOR's default clock (IpoptClock.h)
    bool quiet = false;
    bool timing = false;           // Ipopt's print_timing_statistics
    bool derivative_test = false;  // second-order derivative checker at the start, no iterations
    double derivative_test_perturbation = 1e-8;  // Ipopt's default
    /// "raptor": RAPTOR's KktSolver inside Ipopt (the default; see Optimizer/README.md);
    /// "mumps": Ipopt's MUMPS; any other name is passed to Ipopt's linear_solver as it is.
    /// The environment variable RAPTOR_LINEAR_SOLVER, when set, overrides this field.
    std::string linear_solver = "raptor";
    /// Barrier and initial-point options, chosen by measurement over all examples
    /// (benchmarks/README.md, "Solver options").
    std::string mu_strategy = "adaptive";
    std::string mu_oracle = "probing";
    double bound_push = 0.1;
    double bound_frac = 0.1;
    /// Any other Ipopt options, by type (Ipopt's option names; set after the fields above, so
    /// they may also override them). A name or value Ipopt refuses is a RaptorError.
    std::map<std::string, std::string> string_options;
    std::map<std::string, double> numeric_options;
    std::map<std::string, int> integer_options;
};

/// The linear solver `settings.linear_solver` names (after RAPTOR_LINEAR_SOLVER), as Ipopt
/// will be told: "raptor" or an Ipopt name.
std::string chosen_linear_solver(const SolverSettings& settings);

/// Selects the linear solver on app's options: "raptor" registers KktSolver (Ma27Adapter.h)
/// and sets linear_solver ma27 with its pivot tolerances; "mumps" also sets
/// mumps_mem_percent 100 (Ipopt's 1000 reallocates 11x MUMPS's estimate at every
/// factorization). Throws RaptorError when "raptor" is asked for and this Ipopt cannot take it.
void set_linear_solver(Ipopt::IpoptApplication& app, const std::string& which);

/// An initialized Ipopt application with these settings (exact Hessian). Throws RaptorError,
/// with Ipopt's status, when Ipopt does not initialize (an invalid option value).
Ipopt::SmartPtr<Ipopt::IpoptApplication> make_ipopt(const SolverSettings& settings);

/// Ipopt's return status in words: "Solve_Succeeded", "Invalid_Option (an option value Ipopt
/// does not accept)", ... and whether it stopped before its first iteration.
std::string describe_status(Ipopt::ApplicationReturnStatus status);
/// True for the statuses Ipopt returns when it never started iterating (setup failures).
bool is_setup_failure(Ipopt::ApplicationReturnStatus status);

}  // namespace RAPTOR

#endif
