#include "IpoptSetup.h"

#include <cstdlib>

#include "IpoptClock.h"
#include "Ma27Adapter.h"
#include "RaptorError.h"

namespace RAPTOR {

namespace {

/// Ipopt's Set*Value return false (and print to its journal only) for a value they refuse.
void require(bool accepted, const std::string& option, const std::string& value) {
    if (!accepted) {
        throw RaptorError("Ipopt option " + option + " = " + value + " was refused");
    }
}

void set(Ipopt::OptionsList& options, const std::string& name, const std::string& value) {
    require(options.SetStringValue(name, value), name, value);
}
void set(Ipopt::OptionsList& options, const std::string& name, double value) {
    require(options.SetNumericValue(name, value), name, std::to_string(value));
}
void set(Ipopt::OptionsList& options, const std::string& name, int value) {
    require(options.SetIntegerValue(name, value), name, std::to_string(value));
}

}  // namespace

std::string chosen_linear_solver(const SolverSettings& settings) {
    const char* environment = std::getenv("RAPTOR_LINEAR_SOLVER");
    if (environment != nullptr && *environment != '\0') {
        return environment;
    }
    return settings.linear_solver;
}

void set_linear_solver(Ipopt::IpoptApplication& app, const std::string& which) {
    if (which == "raptor") {
        if (!register_kkt_solver_with_ipopt()) {
            throw RaptorError(
                "linear solver 'raptor': this Ipopt has no HSL loader (HSLLoader.h) to register "
                "RAPTOR's KktSolver with; use linear_solver 'mumps'");
        }
        set(*app.Options(), "linear_solver", std::string("ma27"));
        // Ipopt's MA27 defaults: start at u = 1e-8, raise up to 1e-4 when it asks for accuracy.
        set(*app.Options(), "ma27_pivtol", 1e-8);
        set(*app.Options(), "ma27_pivtolmax", 1e-4);
        return;
    }
    if (!app.Options()->SetStringValue("linear_solver", which)) {
        throw RaptorError("linear solver '" + which +
                          "': Ipopt does not accept it (raptor, mumps, or one of Ipopt's "
                          "linear_solver values: ma27, ma57, ma77, ma86, ma97, pardiso, wsmp)");
    }
    if (which == "mumps") {
        set(*app.Options(), "mumps_mem_percent", 100);
    }
}

Ipopt::SmartPtr<Ipopt::IpoptApplication> make_ipopt(const SolverSettings& settings) {
    // Referenced here so that a static libraptor always links IpoptClock.cpp's definitions of
    // Ipopt's timers (nothing else names them).
    (void)ipopt_clock();
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    Ipopt::OptionsList& options = *app->Options();
    set(options, "tol", settings.tol);
    set(options, "constr_viol_tol", settings.tol);
    set(options, "max_cpu_time", settings.max_cpu_time);
    set(options, "max_iter", settings.max_iter);
    set(options, "hessian_approximation", "exact");
    set(options, "mu_strategy", settings.mu_strategy);
    if (settings.mu_strategy == "adaptive") {
        set(options, "mu_oracle", settings.mu_oracle);
    }
    set(options, "bound_push", settings.bound_push);
    set(options, "bound_frac", settings.bound_frac);
    set(options, "print_level", settings.quiet ? 0 : 5);
    set(options, "print_timing_statistics", settings.timing ? "yes" : "no");
    set_linear_solver(*app, chosen_linear_solver(settings));
    for (const auto& [name, value] : settings.string_options) {
        set(options, name, value);
    }
    for (const auto& [name, value] : settings.numeric_options) {
        set(options, name, value);
    }
    for (const auto& [name, value] : settings.integer_options) {
        set(options, name, value);
    }
    if (settings.derivative_test) {
        set(options, "derivative_test", "second-order");
        set(options, "derivative_test_perturbation", settings.derivative_test_perturbation);
        set(options, "point_perturbation_radius", 0.1);
        set(options, "max_iter", 0);
    }
    const Ipopt::ApplicationReturnStatus status = app->Initialize();
    if (status != Ipopt::Solve_Succeeded) {
        throw RaptorError("Ipopt failed to initialize: " + describe_status(status));
    }
    return app;
}

bool is_setup_failure(Ipopt::ApplicationReturnStatus status) {
    switch (status) {
        case Ipopt::Not_Enough_Degrees_Of_Freedom:
        case Ipopt::Invalid_Problem_Definition:
        case Ipopt::Invalid_Option:
        case Ipopt::Invalid_Number_Detected:
        case Ipopt::Unrecoverable_Exception:
        case Ipopt::NonIpopt_Exception_Thrown:
        case Ipopt::Insufficient_Memory:
        case Ipopt::Internal_Error:
            return true;
        default:
            return false;
    }
}

std::string describe_status(Ipopt::ApplicationReturnStatus status) {
    switch (status) {
        case Ipopt::Solve_Succeeded:
            return "Solve_Succeeded";
        case Ipopt::Solved_To_Acceptable_Level:
            return "Solved_To_Acceptable_Level";
        case Ipopt::Infeasible_Problem_Detected:
            return "Infeasible_Problem_Detected (converged to a point of locally minimal "
                   "constraint violation)";
        case Ipopt::Search_Direction_Becomes_Too_Small:
            return "Search_Direction_Becomes_Too_Small";
        case Ipopt::Diverging_Iterates:
            return "Diverging_Iterates";
        case Ipopt::User_Requested_Stop:
            return "User_Requested_Stop";
        case Ipopt::Feasible_Point_Found:
            return "Feasible_Point_Found";
        case Ipopt::Maximum_Iterations_Exceeded:
            return "Maximum_Iterations_Exceeded";
        case Ipopt::Restoration_Failed:
            return "Restoration_Failed";
        case Ipopt::Error_In_Step_Computation:
            return "Error_In_Step_Computation";
        case Ipopt::Maximum_CpuTime_Exceeded:
            return "Maximum_CpuTime_Exceeded";
        case Ipopt::Not_Enough_Degrees_Of_Freedom:
            return "Not_Enough_Degrees_Of_Freedom (more equality constraints than variables); "
                   "Ipopt stopped before its first iteration";
        case Ipopt::Invalid_Problem_Definition:
            return "Invalid_Problem_Definition (the problem's sizes, bounds or starting point "
                   "were refused, e.g. no variables or an initial guess of the wrong size); "
                   "Ipopt stopped before its first iteration";
        case Ipopt::Invalid_Option:
            return "Invalid_Option (an option value Ipopt does not accept, or a linear solver "
                   "it cannot load); Ipopt stopped before its first iteration";
        case Ipopt::Invalid_Number_Detected:
            return "Invalid_Number_Detected (NaN or infinity from a callback at the starting "
                   "point); Ipopt stopped before its first iteration";
        case Ipopt::Unrecoverable_Exception:
            return "Unrecoverable_Exception";
        case Ipopt::NonIpopt_Exception_Thrown:
            return "NonIpopt_Exception_Thrown";
        case Ipopt::Insufficient_Memory:
            return "Insufficient_Memory";
        case Ipopt::Internal_Error:
            return "Internal_Error";
    }
    return "status " + std::to_string(static_cast<int>(status));
}

}  // namespace RAPTOR
