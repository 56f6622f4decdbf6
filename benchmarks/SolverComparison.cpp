// MUMPS against RAPTOR's KKT solver, in one run, on every example problem: iterations,
// factorizations, Ipopt's own time, RAPTOR's callback time and the total; then the Kinova
// Polynomial problem at N = 8, 16, 32, 64 (time per iteration against N); and, with
// --options, the sweep of barrier and initial-point options the defaults were chosen from.
//
//   raptor_solver_comparison [--repeats R] [--problems a,b,...] [--scaling] [--options]
//
// Times are wall-clock seconds on a shared machine: each figure is the best of R solves (the
// ratios between solvers within one run are what to compare). Factorizations are counted in
// the KKT adapter and, for MUMPS, by interposing dmumps_c (job 2, 4, 5 or 6 factorizes).
#include <dlfcn.h>
#include <dmumps_c.h>

#include <algorithm>
#include <atomic>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "KinovaProblems.h"
#include "PlannerProblems.h"
#include "ReferenceScene.h"

using namespace RAPTOR;

namespace {
std::atomic<long> mumps_factorizations{0};
}

// Found before libdmumps_seq's own: libipopt resolves dmumps_c in the global scope, where the
// executable comes first.
extern "C" void dmumps_c(DMUMPS_STRUC_C* id) {
    using Function = void (*)(DMUMPS_STRUC_C*);
    static const Function real = reinterpret_cast<Function>(dlsym(RTLD_NEXT, "dmumps_c"));
    if (id->job == 2 || id->job == 4 || id->job == 5 || id->job == 6) {
        mumps_factorizations++;
    }
    real(id);
}

namespace {

struct Result {
    int status = 0, iterations = 0;
    long factorizations = 0;
    double total = 0.0, callbacks = 0.0, objective = 0.0, max_violation = 0.0;
    double dense_mean = 0.0;
    int dense_max = 0;
};

/// Builds the named problem and its settings (the example's own tolerance and options).
Ipopt::SmartPtr<Optimizer> build(const std::string& which, SolverSettings& settings, int N) {
    if (which == "panda_task" || which == "kinova_task") {
        return bench::planner_problem(which);
    }
    if (which == "polynomial" && N != 16) {
        Kinova::TrajectoryTask task = Kinova::TrajectoryTask::default_scene();
        task.polynomial = true;
        task.N = N;
        Ipopt::SmartPtr<Kinova::TrajectoryOptimizer> problem = new Kinova::TrajectoryOptimizer();
        problem->set_parameters(bench::kinova(), task);
        return Ipopt::SmartPtr<Optimizer>(GetRawPtr(problem));
    }
    double tol = 1e-6;
    Ipopt::SmartPtr<Optimizer> problem = bench::kinova_problem(which, bench::kinova(), tol);
    settings.tol = tol;
    return problem;
}

Result solve_once(const std::string& which, const std::string& solver, int N,
                  const SolverSettings& options) {
    SolverSettings settings = options;
    settings.quiet = true;
    // "mumps-defaults": the set-up before RAPTOR's solver, MUMPS with Ipopt's default options.
    const bool old_defaults = solver == "mumps-defaults";
    settings.linear_solver = old_defaults ? "mumps" : solver;
    if (old_defaults) {
        settings.mu_oracle = "quality-function";
        settings.bound_push = 0.01;
        settings.bound_frac = 0.01;
    }
    Ipopt::SmartPtr<Optimizer> problem;
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
    if (which == "reference_scene") {
        Ipopt::SmartPtr<bench::ReferenceScene> scene = new bench::ReferenceScene();
        scene->set_parameters(bench::kinova());
        problem = GetRawPtr(scene);
        app = bench::reference_scene_ipopt(settings.linear_solver);
    } else {
        problem = build(which, settings, N);
        app = make_ipopt(settings);
    }
    if (old_defaults) {
        app->Options()->SetIntegerValue("mumps_mem_percent", 1000);
    }
    reset_kkt_solver_counters();
    const long mumps_before = mumps_factorizations.load();
    Result r;
    r.status = static_cast<int>(app->OptimizeTNLP(problem));
    const KktSolverCounters counters = kkt_solver_counters();
    r.factorizations =
        solver == "raptor" ? counters.factorizations : mumps_factorizations.load() - mumps_before;
    if (solver == "raptor" && counters.factorizations > 0) {
        r.dense_mean = static_cast<double>(counters.dense_size_sum) / counters.factorizations;
        r.dense_max = counters.dense_size_max;
    }
    r.iterations = problem->iterations;
    r.total = problem->solve_time;
    for (const auto& entry : problem->timing) {
        r.callbacks += entry.seconds;
    }
    r.objective = problem->obj_value;
    r.max_violation = problem->max_violation;
    return r;
}

Result best_of(int repeats, const std::string& which, const std::string& solver, int N,
               const SolverSettings& options) {
    Result best = solve_once(which, solver, N, options);
    for (int k = 1; k < repeats; k++) {
        const Result r = solve_once(which, solver, N, options);
        if (r.total < best.total) {
            best = r;
        }
    }
    return best;
}

void print_header() {
    std::cout << std::left << std::setw(20) << "problem" << std::setw(11) << "solver"
              << std::setw(7) << "status" << std::setw(6) << "iter" << std::setw(7) << "fact"
              << std::setw(11) << "Ipopt (s)" << std::setw(13) << "callbacks" << std::setw(11)
              << "total (s)" << std::setw(15) << "objective"
              << "dense block (mean/max)\n";
}

void print_row(const std::string& which, const std::string& solver, const Result& r) {
    std::cout << std::left << std::setw(20) << which << std::setw(11) << solver << std::setw(7)
              << r.status << std::setw(6) << r.iterations << std::setw(7) << r.factorizations
              << std::setw(11) << std::setprecision(4) << r.total - r.callbacks << std::setw(13)
              << r.callbacks << std::setw(11) << r.total << std::setw(15) << std::setprecision(8)
              << r.objective;
    if (r.dense_max > 0) {
        std::cout << std::setprecision(3) << r.dense_mean << " / " << r.dense_max;
    }
    std::cout << "\n";
}

}  // namespace

int main(int argc, char** argv) {
    int repeats = 3;
    bool scaling = false, options_sweep = false;
    std::vector<std::string> problems = {"reference_scene",    "armour",         "polynomial",
                                         "inverse_kinematics", "minimum_torque", "panda_task",
                                         "kinova_task"};
    for (int k = 1; k < argc; k++) {
        const std::string arg = argv[k];
        if (arg == "--repeats" && k + 1 < argc) {
            repeats = std::max(1, std::atoi(argv[++k]));
        } else if (arg == "--problems" && k + 1 < argc) {
            problems = bench::split(argv[++k]);
        } else if (arg == "--scaling") {
            scaling = true;
        } else if (arg == "--options") {
            options_sweep = true;
        } else {
            std::cerr << "usage: " << argv[0]
                      << " [--repeats R] [--problems a,b,...] [--scaling] [--options]\n";
            return 2;
        }
    }
    try {
        const SolverSettings defaults;
        std::cout << "MUMPS (mumps_mem_percent 100) against RAPTOR's KKT solver, best of "
                  << repeats << ", the library's default options\n";
        std::cout << "(mumps-old: MUMPS with Ipopt's default options, as before)\n";
        print_header();
        for (const std::string& which : problems) {
            const Result old = best_of(repeats, which, "mumps-defaults", 16, defaults);
            const Result mumps = best_of(repeats, which, "mumps", 16, defaults);
            const Result raptor = best_of(repeats, which, "raptor", 16, defaults);
            print_row(which, "mumps-old", old);
            print_row(which, "mumps", mumps);
            print_row(which, "raptor", raptor);
            auto ipopt = [](const Result& r) { return r.total - r.callbacks; };
            std::cout << std::left << std::setw(20) << "" << std::setprecision(3)
                      << "raptor vs mumps: Ipopt time " << ipopt(mumps) / ipopt(raptor)
                      << "x, total " << mumps.total / raptor.total
                      << "x; vs mumps-old: " << ipopt(old) / ipopt(raptor) << "x, total "
                      << old.total / raptor.total << "x\n";
        }
        if (scaling) {
            std::cout << "\nKinova Polynomial problem against N: Ipopt time per iteration (ms)\n"
                      << std::left << std::setw(6) << "N" << std::setw(8) << "rows" << std::setw(22)
                      << "mumps (iter, ms/it)"
                      << "raptor (iter, ms/it)\n";
            for (int N : {8, 16, 32, 64}) {
                SolverSettings settings = defaults;
                const Ipopt::SmartPtr<Optimizer> sizing = build("polynomial", settings, N);
                const Result mumps = best_of(repeats, "polynomial", "mumps", N, defaults);
                const Result raptor = best_of(repeats, "polynomial", "raptor", N, defaults);
                auto per_iteration = [](const Result& r) {
                    return 1e3 * (r.total - r.callbacks) / std::max(1, r.iterations);
                };
                std::ostringstream m, r;
                m << mumps.iterations << ", " << std::setprecision(3) << per_iteration(mumps);
                r << raptor.iterations << ", " << std::setprecision(3) << per_iteration(raptor);
                std::cout << std::left << std::setw(6) << N << std::setw(8)
                          << sizing->num_constraints() << std::setw(22) << m.str() << r.str()
                          << "\n";
            }
        }
        if (options_sweep) {
            std::cout << "\nOptions sweep with RAPTOR's solver (iterations / total s per "
                         "problem; sum over the examples)\n";
            struct Variant {
                std::string name, oracle;
                double push;
            };
            const std::vector<Variant> variants = {
                {"quality-function, push 0.01", "quality-function", 0.01},
                {"quality-function, push 0.1", "quality-function", 0.1},
                {"loqo, push 0.01", "loqo", 0.01},
                {"loqo, push 0.1", "loqo", 0.1},
                {"probing, push 0.01", "probing", 0.01},
                {"probing, push 0.1", "probing", 0.1},
            };
            std::vector<std::string> examples;
            for (const auto& p : problems) {
                if (p != "reference_scene") {
                    examples.push_back(p);
                }
            }
            for (const Variant& v : variants) {
                SolverSettings settings = defaults;
                settings.mu_oracle = v.oracle;
                settings.bound_push = v.push;
                settings.bound_frac = v.push;
                int iterations = 0, failures = 0;
                double total = 0.0;
                std::ostringstream line;
                for (const auto& which : examples) {
                    const Result r = best_of(repeats, which, "raptor", 16, settings);
                    iterations += r.iterations;
                    total += r.total;
                    failures += r.status != 0;
                    line << "\n    " << std::left << std::setw(20) << which << std::setw(5)
                         << r.iterations << std::setw(10) << std::setprecision(3) << r.total
                         << "objective " << std::setprecision(8) << r.objective
                         << (r.status != 0 ? " (status " + std::to_string(r.status) + ")" : "");
                }
                std::cout << std::left << std::setw(30) << v.name << " sum " << iterations
                          << " it, " << std::setprecision(3) << total << " s, " << failures
                          << " not solved:" << line.str() << "\n";
            }
        }
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
