#ifndef RAPTOR_SOLVE_HELPERS_H
#define RAPTOR_SOLVE_HELPERS_H

// What a planning program does around a solve: the command-line solver flag, the solve summary,
// the clearance and active-row reports, and the solution files (CSV, plot, viewer page). The
// URDF planner (Planner.h), the examples and the Python module's plan() use them.

#include <IpIpoptApplication.hpp>

#include "CollisionAvoidance.h"
#include "IpoptSetup.h"
#include "Optimizer.h"
#include "TrajectoryReport.h"
#include "TrajectoryViewer.h"

namespace RAPTOR {

/// Reads "--linear-solver NAME" at argv[k] (advancing k); false when argv[k] is another flag.
bool parse_linear_solver_flag(int argc, char** argv, int& k, SolverSettings& settings);

/// When Ipopt stopped before its first iteration (an invalid option, a linear solver it could
/// not load, a refused problem), prints its status and reason and returns true: the caller
/// stops there instead of reporting on a solution that does not exist.
bool report_setup_failure(Ipopt::ApplicationReturnStatus status);

/// Writes the 3D viewer page (Visualization/TrajectoryViewer.h) with the limits, spheres and
/// obstacles of `limits`, and prints "wrote PATH" (open it in any browser) or why it was skipped.
void write_viewer(const std::string& path, std::shared_ptr<const Model> model,
                  const ViewerSamples& samples, const FineGridLimits& limits,
                  const std::string& end_effector, const std::string& title);

/// What every planning example does after its solve, in one place: in `folder` (created),
/// `<name>.csv` from the fine-grid evaluation of `fine` at z (evaluate_on_fine_grid, with its
/// report printed), `<name>.png` when gnuplot is installed, and the viewer `<name>.html`.
/// Prints what it wrote; returns the fine-grid verdict (fine_grid_ok).
bool write_solution_files(const std::string& folder, const std::string& name,
                          std::shared_ptr<const Model> model, std::shared_ptr<Trajectories> fine,
                          const VecX& z, const FineGridLimits& limits,
                          const std::string& end_effector, const std::string& title);

/// Status, iterations, time, objective, largest violation and where, feasibility; and a WARNING
/// line when something was left unverified between the instances (Optimizer::unverified_summary).
void print_solve_summary(const Optimizer& problem, Ipopt::ApplicationReturnStatus status);

/// The solution's certification for every t (Certification/README.md): the report solve()
/// made (RepairSettings::certify), with its re-solves, or one made now.
void print_certification(const Optimizer& problem);

/// Prints and returns the smallest sphere clearance of a motion z (negative: it collides).
double print_clearance(CollisionAvoidance& collision, const VecX& z, const std::string& what);

/// The inequality rows that sit at a bound at the problem's last evaluation (within
/// tolerance (1 + |bound|)), block by block: how many, and the first `shown` of them (which
/// limit is active where). Equality blocks are skipped. Returns the number of active rows.
int print_active_rows(const Optimizer& problem, double tolerance = 1e-4, int shown = 6);

/// Limits hold to 1e-6 on the fine grid and, when obstacles were checked, every clearance is
/// >= 0. Prints the verdict.
bool fine_grid_ok(const FineGridReport& report);

}  // namespace RAPTOR

#endif
