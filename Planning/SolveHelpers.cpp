#include "SolveHelpers.h"

#include "Certify.h"

#include <cmath>
#include <filesystem>
#include <iostream>

namespace RAPTOR {

bool parse_linear_solver_flag(int argc, char** argv, int& k, SolverSettings& settings) {
    if (std::string(argv[k]) != "--linear-solver" || k + 1 >= argc) {
        return false;
    }
    settings.linear_solver = argv[++k];
    return true;
}

void write_viewer(const std::string& path, std::shared_ptr<const Model> model,
                  const ViewerSamples& samples, const FineGridLimits& limits,
                  const std::string& end_effector, const std::string& title) {
    ViewerScene scene;
    scene.model = std::move(model);
    scene.spheres = limits.spheres;
    scene.boxes = limits.boxes;
    scene.sphere_obstacles = limits.sphere_obstacles;
    scene.cylinders = limits.cylinders;
    scene.q_lower = limits.q_lower;
    scene.q_upper = limits.q_upper;
    scene.velocity = limits.velocity;
    scene.torque = limits.torque;
    scene.end_effector = end_effector;
    scene.title = title;
    const ViewerResult result = write_trajectory_html(path, scene, samples);
    if (result.written) {
        std::cout << "wrote " << path << " (open it in a browser: 3D view, time slider, curves)\n";
    } else {
        std::cout << "viewer skipped: " << result.skipped << "\n";
    }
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
    // What the fine-grid check could not look at, where people look (Optimizer::solve).
    const std::string gap = problem.unverified_summary();
    if (!gap.empty()) {
        std::cout << "WARNING: " << gap << "\n";
    }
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

bool write_solution_files(const std::string& folder, const std::string& name,
                          std::shared_ptr<const Model> model, std::shared_ptr<Trajectories> fine,
                          const VecX& z, const FineGridLimits& limits,
                          const std::string& end_effector, const std::string& title) {
    std::filesystem::create_directories(folder);
    const std::string base = folder + "/" + name;
    const FineGridReport report = evaluate_on_fine_grid(model, fine, z, limits, base + ".csv");
    print_fine_grid_report(report);
    const bool ok = fine_grid_ok(report);
    std::cout << "wrote " << base << ".csv\n";
    const std::string png = plot_with_gnuplot(base + ".csv", base + ".png", model->nv(), limits);
    if (!png.empty()) {
        std::cout << "wrote " << png << "\n";
    }
    // The fine trajectory was evaluated at z above: its samples are ready for the page.
    write_viewer(base + ".html", model, sample_trajectory(*fine, z), limits, end_effector, title);
    return ok;
}

int print_active_rows(const Optimizer& problem, double tolerance, int shown) {
    int total = 0;
    for (const auto& block : problem.constraints) {
        std::vector<std::string> active;
        for (int k = 0; k < block->m; k++) {
            const double lb = block->g_lb(k), ub = block->g_ub(k), g = block->g(k);
            if (lb == ub) {
                continue;  // an equality row is always at its bound
            }
            const bool at_lower = std::isfinite(lb) && g - lb <= tolerance * (1 + std::abs(lb));
            const bool at_upper = std::isfinite(ub) && ub - g <= tolerance * (1 + std::abs(ub));
            if (at_lower || at_upper) {
                active.push_back(block->row_description(k) +
                                 (at_upper ? " at upper" : " at lower"));
            }
        }
        if (active.empty()) {
            continue;
        }
        total += static_cast<int>(active.size());
        std::cout << "  " << block->name << ": " << active.size() << " of " << block->m
                  << " rows at a bound\n";
        for (int r = 0; r < static_cast<int>(active.size()) && r < shown; r++) {
            std::cout << "    " << active[r] << "\n";
        }
        if (static_cast<int>(active.size()) > shown) {
            std::cout << "    ... and " << active.size() - shown << " more\n";
        }
    }
    if (total == 0) {
        std::cout << "  no inequality row at a bound\n";
    }
    return total;
}

bool fine_grid_ok(const FineGridReport& report) {
    // Between the optimization's instances the spheres may come closer than the safety margin,
    // but must not touch an obstacle; limits must hold to the solver's tolerance.
    const bool ok = report.position_margin >= -1e-6 && report.velocity_margin >= -1e-6 &&
                    report.acceleration_margin >= -1e-6 && report.torque_margin >= -1e-6 &&
                    (!std::isfinite(report.min_clearance) || report.min_clearance >= 0.0);
    std::cout << "fine grid: "
              << (ok ? "inside all limits and clear of every obstacle" : "VIOLATED") << "\n";
    return ok;
}

void print_certification(const Optimizer& problem) {
    if (problem.certification) {
        std::cout << problem.certification->summary() << "\n";
        if (problem.certify_rounds > 0) {
            std::cout << "  (after " << problem.certify_rounds << " re-solve"
                      << (problem.certify_rounds == 1 ? "" : "s")
                      << " for certification: violated families' times added, margins tightened)\n";
        }
        return;
    }
    std::cout << certify(problem, problem.solution).summary() << "\n";
}

}  // namespace RAPTOR
