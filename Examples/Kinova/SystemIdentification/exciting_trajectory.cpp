// Kinova Gen3 exciting trajectory for system identification: FixedFrequencyFourierCurves over
// T = 10 s (5 harmonics, w = 2 pi / T) that minimize -log det of the base information matrix
// (or the log condition number of the stacked base regressor) on N = 128 instances, starting
// at rest at the home pose, within the user guide's position, velocity, acceleration and
// torque limits and with the arm's spheres 2 cm above the table.
//
//   kinova_exciting_trajectory [--criterion logdet|condition] [--compare] [--N 128]
//   [--harmonics 5] [--output DIR] [--derivative-test] [--derivative-test-order
//   first-order|only-second-order] [--quiet] [--linear-solver raptor|mumps]
//
// Prints the achieved condition number, -log det, the solve time and iterations, checks the
// limits on a 1000-sample grid, and writes DIR/excitation.txt (T, harmonics, z), which
// kinova_identification --simulate reads. --compare solves with both criteria and prints the
// condition number and log det each reaches.
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "KinovaIdentification.h"
#include "RAPTOR.h"
#include "SolveHelpers.h"

using namespace RAPTOR;

namespace {

struct Outcome {
    ExcitationCriterion criterion;
    Ipopt::ApplicationReturnStatus status;
    bool feasible = false;
    int iterations = 0;
    double solve_time = 0.0, condition = 0.0, log_det = 0.0;
    double initial_condition = 0.0, initial_log_det = 0.0;
    VecX z;
};

const char* name(ExcitationCriterion c) {
    return c == ExcitationCriterion::LogDeterminant ? "-log det" : "log condition";
}

Outcome solve(std::shared_ptr<const Model> model, std::shared_ptr<const BaseParameters> base,
              ExcitationSettings excitation, ExcitationCriterion criterion, SolverSettings settings,
              bool derivative_test, bool quiet) {
    excitation.criterion = criterion;
    Ipopt::SmartPtr<ExcitingTrajectoryProblem> problem =
        new ExcitingTrajectoryProblem(model, base, excitation);
    Outcome out;
    out.criterion = criterion;
    problem->excitation->conditioning(problem->initial_guess, out.initial_condition,
                                      out.initial_log_det);
    if (criterion == ExcitationCriterion::LogCondition) {
        // No Hessian for the condition number (ExcitationCost.h): quasi-Newton, as the peer.
        settings.string_options["hessian_approximation"] = "limited-memory";
    }
    settings.quiet = quiet;
    settings.derivative_test = derivative_test;
    settings.derivative_test_perturbation = 1e-7;
    settings.max_cpu_time = 1200.0;
    RepairSettings repair;
    repair.enabled = !derivative_test;
    out.status = problem->solve(settings, repair);
    if (derivative_test) {
        return out;
    }
    out.feasible = problem->ifFeasible && problem->fine_grid.ok;
    out.iterations = problem->iterations_all_rounds;
    out.solve_time = problem->solve_time_all_rounds;
    out.z = problem->solution;
    problem->excitation->conditioning(out.z, out.condition, out.log_det);
    if (!quiet) {
        print_solve_summary(*problem, out.status);
        problem->summarize_constraints();
        problem->print_fine_grid_verdict();
    }
    return out;
}

void print(const Outcome& o) {
    std::cout << std::setprecision(4) << name(o.criterion) << ": condition number "
              << o.initial_condition << " -> " << o.condition << ", log det(W^T W / rows) "
              << o.initial_log_det << " -> " << o.log_det << "; " << o.iterations << " iterations, "
              << o.solve_time << " s, "
              << (o.feasible ? "within every limit on the fine grid" : "NOT feasible") << "\n";
}

}  // namespace

int main(int argc, char** argv) {
    std::string urdf = std::string(RAPTOR_ROBOTS_DIR) + "/kinova-gen3/gen3.urdf";
    std::string output = ".";
    ExcitationCriterion criterion = ExcitationCriterion::LogDeterminant;
    bool compare = false, derivative_test = false, quiet = false;
    int N = 128, harmonics = 5;
    SolverSettings settings;
    // Measured on this problem (N = 64): the adaptive barrier update, the library's default,
    // drops mu to 1e-11 in a few iterations and then crawls with step sizes of 1e-3..1e-6
    // (500 iterations without converging); the monotone update converges (README).
    settings.mu_strategy = "monotone";
    // An experiment needs a good design, not the optimum to 1e-6: a looser tolerance saves
    // hundreds of iterations on this nonconvex cost (README).
    settings.tol = 1e-4;
    for (int k = 1; k < argc; k++) {
        const std::string arg = argv[k];
        if (parse_linear_solver_flag(argc, argv, k, settings)) {
            continue;
        }
        if (arg == "--criterion" && k + 1 < argc) {
            const std::string c = argv[++k];
            if (c == "logdet") {
                criterion = ExcitationCriterion::LogDeterminant;
            } else if (c == "condition") {
                criterion = ExcitationCriterion::LogCondition;
            } else {
                std::cerr << "error: --criterion takes logdet or condition, got '" << c << "'\n";
                return 2;
            }
        } else if (arg == "--mu-strategy" && k + 1 < argc) {
            settings.mu_strategy = argv[++k];
        } else if (arg == "--tol" && k + 1 < argc) {
            settings.tol = std::atof(argv[++k]);
        } else if (arg == "--max-iter" && k + 1 < argc) {
            settings.max_iter = std::atoi(argv[++k]);
        } else if (arg == "--compare") {
            compare = true;
        } else if (arg == "--N" && k + 1 < argc) {
            N = std::atoi(argv[++k]);
        } else if (arg == "--harmonics" && k + 1 < argc) {
            harmonics = std::atoi(argv[++k]);
        } else if (arg == "--urdf" && k + 1 < argc) {
            urdf = argv[++k];
        } else if (arg == "--output" && k + 1 < argc) {
            output = argv[++k];
        } else if (arg == "--derivative-test") {
            derivative_test = true;

        } else if (arg == "--quiet") {
            quiet = true;
        } else {
            std::cerr << "usage: " << argv[0]
                      << " [--criterion logdet|condition] [--compare] [--N 128] [--harmonics 5]"
                         " [--urdf PATH] [--output DIR] [--derivative-test] [--quiet]"
                         " [--linear-solver raptor|mumps]\n";
            return 2;
        }
    }
    try {
        const auto model = std::make_shared<const Model>(Model::from_urdf(urdf));
        const auto base =
            std::make_shared<const BaseParameters>(model, 200, 1, Kinova::BASE_THRESHOLD);
        const ExcitationSettings excitation = Kinova::excitation_settings(N, harmonics);
        std::cout << model->name() << ": " << base->num_base() << " base parameters of "
                  << base->num_parameters() << "; exciting trajectory T = " << excitation.duration
                  << " s, N = " << N << ", " << harmonics << " harmonics\n";
        if (derivative_test) {
            solve(model, base, excitation, criterion, settings, true, quiet);
            return 0;
        }
        std::vector<Outcome> outcomes;
        if (compare) {
            for (ExcitationCriterion c :
                 {ExcitationCriterion::LogDeterminant, ExcitationCriterion::LogCondition}) {
                outcomes.push_back(solve(model, base, excitation, c, settings, false, true));
            }
        } else {
            outcomes.push_back(solve(model, base, excitation, criterion, settings, false, quiet));
        }
        std::cout << "\n";
        for (const Outcome& o : outcomes) {
            print(o);
        }
        const Outcome& first = outcomes.front();
        std::filesystem::create_directories(output);
        const std::string path = output + "/excitation.txt";
        Kinova::write_excitation(path, excitation.duration, harmonics, first.z);
        std::cout << "wrote " << path << " (" << name(first.criterion) << ")\n";
        bool ok = true;
        for (const Outcome& o : outcomes) {
            ok = ok && o.feasible &&
                 (o.status == Ipopt::Solve_Succeeded ||
                  o.status == Ipopt::Solved_To_Acceptable_Level);
        }
        return ok ? 0 : 1;
    } catch (const RaptorError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
}
