// Optimizer::solve verifies every solution on a fine grid and repairs it: the instants where a
// limit or a clearance fails between the optimization's instances join the grid (or, where the
// problem cannot take that grid, the failing blocks' bounds are tightened) and the problem is
// solved again from the last solution. The verdict is cross-checked with the examples' own
// fine-grid report (TrajectoryReport.h: RNEA and sphere distances computed apart from the
// constraint blocks).
#include <boost/test/unit_test.hpp>

#include "DynamicsFixtures.h"
#include "KinovaCollisionSpheres.h"
#include "KinovaConstants.h"
#include "KinovaTrajectoryOptimizer.h"
#include "OptimizerChecks.h"
#include "TrajectoryReport.h"

#include <limits>

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_Repair)

using namespace RAPTOR;

namespace {

Kinova::TrajectoryTask polynomial_task(int N) {
    Kinova::TrajectoryTask task = Kinova::TrajectoryTask::default_scene();
    task.polynomial = true;
    task.N = N;
    return task;
}

/// The examples' independent check of a solution: margins on 1000 uniform samples.
FineGridReport independent_check(const Kinova::TrajectoryOptimizer& problem) {
    const FineGridLimits limits = Kinova::fine_grid_limits(problem.task.boxes);
    return evaluate_on_fine_grid(problem.model,
                                 Kinova::make_trajectory(problem.task, 1000, Uniform),
                                 problem.solution, limits, "");
}

bool independent_ok(const FineGridReport& r) {
    return r.position_margin >= -1e-6 && r.velocity_margin >= -1e-6 && r.torque_margin >= -1e-6 &&
           r.min_clearance >= 0.0;
}

/// Refuses every grid but its own first one and uniform ones: the repair must tighten bounds.
class UniformGridsOnly : public Kinova::TrajectoryOptimizer {
  public:
    bool build_on_grid(const VecX& tspan) override {
        const VecX uniform = VecX::LinSpaced(tspan.size(), tspan(0), tspan(tspan.size() - 1));
        const bool own = first_grid.size() == tspan.size() && first_grid == tspan;
        if (!own && (tspan - uniform).cwiseAbs().maxCoeff() > 1e-12) {
            return false;
        }
        return Kinova::TrajectoryOptimizer::build_on_grid(tspan);
    }
    VecX first_grid;
};

/// Composed as the seed's coding manual teaches (set the trajectory, add blocks), without
/// build_on_grid: the library rebuilds it on other grids (Optimizer::build_on_grid's default).
class NoGrid : public Optimizer {
  public:
    NoGrid() {
        traj = std::make_shared<Polynomial>(1.0, 5, 1, Uniform, 3);
        add_constraint(
            std::make_shared<JointLimits>(traj, VecX::Constant(1, -1.0), VecX::Constant(1, 1.0)));
        add_cost(std::make_shared<TargetConfiguration>(traj, VecX::Constant(1, 0.5),
                                                       std::vector<int>{4}));
    }
};

/// The Kinova example problem, rebuilt on other grids by the library instead of by its own
/// build_on_grid (which calls set_parameters again).
class LibraryRebuild : public Kinova::TrajectoryOptimizer {
  public:
    bool build_on_grid(const VecX& tspan) override { return Optimizer::build_on_grid(tspan); }
};

/// Takes its own first grid and the fine check's, and on every refined grid builds a problem
/// with two contradicting rows (z(0) = 10 and z(0) <= -9): every re-solve fails, so solve()
/// must return the first round's solution.
class FailingResolves : public Kinova::TrajectoryOptimizer {
  public:
    bool build_on_grid(const VecX& tspan) override {
        Kinova::TrajectoryOptimizer::build_on_grid(tspan);
        if (tspan.size() != first_grid_size && tspan.size() != 1000) {
            MatX A = MatX::Zero(1, traj->varLength);
            A(0, 0) = 1.0;
            add_constraint(std::make_shared<LinearConstraints>(A, VecX::Constant(1, 10.0),
                                                               VecX::Constant(1, 10.0), "Ten"));
            add_constraint(std::make_shared<LinearConstraints>(
                A, VecX::Constant(1, -std::numeric_limits<double>::infinity()),
                VecX::Constant(1, -9.0), "BelowMinusNine"));
        }
        return true;
    }
    Eigen::Index first_grid_size = 0;
};

}  // namespace

BOOST_AUTO_TEST_CASE(a_collision_between_instances_is_repaired) {
    // N = 8: the solution on the instances goes 8 cm into the wall between them.
    for (bool repair_on : {false, true}) {
        Ipopt::SmartPtr<Kinova::TrajectoryOptimizer> problem = new Kinova::TrajectoryOptimizer();
        problem->set_parameters(test::kinova(), polynomial_task(8));
        RepairSettings repair;
        repair.enabled = repair_on;
        const auto status = problem->solve(test::quiet(), repair);
        BOOST_TEST(status == Ipopt::Solve_Succeeded);
        const FineGridReport report = independent_check(*problem);
        BOOST_TEST_MESSAGE("N = 8, repair " << repair_on << ": clearance " << report.min_clearance
                                            << ", rounds " << problem->repair_rounds << ", grid "
                                            << problem->final_grid_size);
        if (!repair_on) {
            BOOST_TEST(report.min_clearance < -0.05);
            BOOST_TEST(!problem->fine_grid.checked);
            // The verification alone finds it, and names the block.
            const FineGridVerdict verdict =
                problem->verify_on_fine_grid(problem->solution, RepairSettings());
            BOOST_TEST(verdict.checked);
            BOOST_TEST(!verdict.ok);
            BOOST_TEST(verdict.block_worst[3] > 0.05);  // CollisionAvoidance
            BOOST_TEST(!verdict.violation_times.empty());
            BOOST_TEST(problem->traj->N == 8);  // back on its own grid
        } else {
            BOOST_TEST(problem->fine_grid.checked);
            BOOST_TEST(problem->fine_grid.ok);
            BOOST_TEST(problem->repair_rounds >= 1);
            BOOST_TEST(problem->final_grid_size > 8);
            BOOST_TEST(problem->traj->N == problem->final_grid_size);
            BOOST_TEST(independent_ok(report));
            BOOST_TEST(problem->ifFeasible);
        }
    }
}

BOOST_AUTO_TEST_CASE(a_velocity_excess_between_instances_is_repaired) {
    Ipopt::SmartPtr<Kinova::TrajectoryOptimizer> problem = new Kinova::TrajectoryOptimizer();
    problem->set_parameters(test::kinova(), polynomial_task(32));
    BOOST_TEST(problem->solve(test::quiet()) == Ipopt::Solve_Succeeded);
    const FineGridReport report = independent_check(*problem);
    BOOST_TEST_MESSAGE("N = 32: velocity margin " << report.velocity_margin << ", rounds "
                                                  << problem->repair_rounds);
    BOOST_TEST(problem->fine_grid.ok);
    BOOST_TEST(problem->repair_rounds >= 1);
    BOOST_TEST(independent_ok(report));
    // The problem is left on its last grid with every block evaluated at the solution against
    // its bounds: the constraint table printed after a repaired solve agrees with the solve.
    for (const auto& block : problem->constraints) {
        BOOST_TEST(block->max_violation() <= problem->feasibility_tolerance, block->name);
    }
}

BOOST_AUTO_TEST_CASE(where_the_grid_cannot_grow_the_bounds_are_tightened) {
    Ipopt::SmartPtr<UniformGridsOnly> problem = new UniformGridsOnly();
    // 16 uniform instances: the velocity of joint_1 exceeds its limit by 0.0074 rad/s between
    // them.
    Kinova::TrajectoryTask task = polynomial_task(16);
    task.tspan = VecX::LinSpaced(16, 0.0, task.T);
    problem->first_grid = task.tspan;
    problem->set_parameters(test::kinova(), task);
    BOOST_TEST(problem->solve(test::quiet()) == Ipopt::Solve_Succeeded);
    BOOST_TEST_MESSAGE("uniform grids only: rounds " << problem->repair_rounds << ", worst "
                                                     << problem->fine_grid.worst);
    BOOST_TEST(problem->repair_rounds >= 1);
    BOOST_TEST(problem->final_grid_size == 16);
    double margin = 0.0;
    for (const auto& block : problem->constraints) {
        margin = std::max(margin, block->repair_margin);
    }
    BOOST_TEST(margin > 0.0);
    BOOST_TEST(problem->fine_grid.ok);
    BOOST_TEST(independent_ok(independent_check(*problem)));
}

BOOST_AUTO_TEST_CASE(a_problem_without_build_on_grid_is_verified_by_the_library) {
    Ipopt::SmartPtr<NoGrid> problem = new NoGrid();
    BOOST_TEST(problem->solve(test::quiet()) == Ipopt::Solve_Succeeded);
    BOOST_TEST(problem->fine_grid.checked, problem->fine_grid.not_checked);
    BOOST_TEST(problem->fine_grid.ok);
    BOOST_TEST(problem->fine_grid.samples == 1000);
    BOOST_TEST(problem->fine_grid.unverified.empty());
    BOOST_TEST(problem->unverified_summary().empty());
}

BOOST_AUTO_TEST_CASE(the_library_rebuild_repairs_as_the_problems_own_builder_does) {
    // N = 8 goes 8 cm into the wall between the instances; rebuilt by the library (every block's
    // on_grid) the repair follows the same rounds to the same solution as with the example's own
    // build_on_grid, and the independent check agrees.
    Ipopt::SmartPtr<Kinova::TrajectoryOptimizer> own = new Kinova::TrajectoryOptimizer();
    own->set_parameters(test::kinova(), polynomial_task(8));
    Ipopt::SmartPtr<LibraryRebuild> library = new LibraryRebuild();
    library->set_parameters(test::kinova(), polynomial_task(8));
    BOOST_TEST(own->solve(test::quiet()) == Ipopt::Solve_Succeeded);
    BOOST_TEST(library->solve(test::quiet()) == Ipopt::Solve_Succeeded);
    BOOST_TEST(library->repair_rounds >= 1);
    BOOST_TEST(library->repair_rounds == own->repair_rounds);
    BOOST_TEST(library->final_grid_size == own->final_grid_size);
    BOOST_TEST(library->fine_grid.checked);
    BOOST_TEST(library->fine_grid.ok);
    BOOST_TEST(library->fine_grid.unverified.empty());
    BOOST_TEST((library->solution - own->solution).cwiseAbs().maxCoeff() < 1e-10);
    BOOST_TEST(independent_ok(independent_check(*library)));
    // The first solve did violate between the instances: verified on its own, it fails.
    Ipopt::SmartPtr<LibraryRebuild> unrepaired = new LibraryRebuild();
    unrepaired->set_parameters(test::kinova(), polynomial_task(8));
    RepairSettings off;
    off.enabled = false;
    BOOST_TEST(unrepaired->solve(test::quiet(), off) == Ipopt::Solve_Succeeded);
    const std::shared_ptr<Constraints> collision = unrepaired->constraints[3];
    const FineGridVerdict verdict =
        unrepaired->verify_on_fine_grid(unrepaired->solution, RepairSettings());
    BOOST_TEST(verdict.checked);
    BOOST_TEST(!verdict.ok);
    BOOST_TEST(verdict.block_worst[3] > 0.05);  // CollisionAvoidance
    // Verified from the problem's own blocks: the same objects are back afterwards.
    BOOST_TEST(unrepaired->constraints[3] == collision);
    BOOST_TEST(unrepaired->traj->N == 8);
}

BOOST_AUTO_TEST_CASE(a_user_block_without_on_grid_is_named_and_the_rest_is_verified) {
    // The N = 8 collision again, with a user block that has no on_grid: the rest is verified and
    // repaired, the user block is kept as it is (the same object) and named.
    Ipopt::SmartPtr<LibraryRebuild> problem = new LibraryRebuild();
    problem->set_parameters(test::kinova(), polynomial_task(8));
    auto user = std::make_shared<test::FirstCoefficientRow>(
        "FirstCoefficientAbove", problem->traj->varLength, -10.0,
        std::numeric_limits<double>::infinity());
    problem->add_constraint(user);
    BOOST_TEST(problem->solve(test::quiet()) == Ipopt::Solve_Succeeded);
    BOOST_TEST(problem->fine_grid.checked);
    BOOST_TEST(problem->fine_grid.ok);
    BOOST_TEST(problem->repair_rounds >= 1);
    BOOST_TEST(problem->fine_grid.unverified == std::vector<std::string>{"FirstCoefficientAbove"});
    BOOST_TEST(problem->constraints.back() == std::shared_ptr<Constraints>(user));
    BOOST_TEST(problem->unverified_summary().find("FirstCoefficientAbove") != std::string::npos);
    BOOST_TEST(independent_ok(independent_check(*problem)));
}

BOOST_AUTO_TEST_CASE(a_repair_never_returns_something_worse_than_it_started_with) {
    // Round 0 converges but collides between the instances; every re-solve is infeasible (its
    // problem holds two contradicting rows). The best candidate is round 0's: it is returned,
    // on its own grid, with its own verdict and status.
    Ipopt::SmartPtr<FailingResolves> problem = new FailingResolves();
    problem->set_parameters(test::kinova(), polynomial_task(8));
    problem->first_grid_size = problem->traj->tspan.size();
    Ipopt::SmartPtr<Kinova::TrajectoryOptimizer> first = new Kinova::TrajectoryOptimizer();
    first->set_parameters(test::kinova(), polynomial_task(8));
    RepairSettings off;
    off.enabled = false;
    BOOST_TEST(first->solve(test::quiet(), off) == Ipopt::Solve_Succeeded);
    SolverSettings settings = test::quiet();
    settings.integer_options["max_iter"] = 200;
    const auto status = problem->solve(settings);
    BOOST_TEST_MESSAGE("rounds " << problem->repair_rounds << ", best " << problem->best_round);
    BOOST_TEST(problem->repair_rounds >= 1);
    BOOST_TEST(problem->best_round == 0);
    BOOST_TEST(status == Ipopt::Solve_Succeeded);
    BOOST_TEST(problem->solve_status == Ipopt::Solve_Succeeded);
    BOOST_TEST(problem->traj->N == 8);
    BOOST_TEST(problem->final_grid_size == 8);
    BOOST_TEST(problem->constraints.size() == first->constraints.size());  // no Impossible rows
    BOOST_TEST((problem->solution - first->solution).cwiseAbs().maxCoeff() < 1e-10);
    BOOST_TEST(problem->fine_grid.checked);
    BOOST_TEST(!problem->fine_grid.ok);                    // round 0's verdict, honestly
    BOOST_TEST(problem->fine_grid.block_worst[3] > 0.05);  // CollisionAvoidance
    BOOST_TEST(problem->ifFeasible);
    for (const auto& block : problem->constraints) {
        BOOST_TEST(block->max_violation() <= problem->feasibility_tolerance, block->name);
    }
}

BOOST_AUTO_TEST_CASE(solve_needs_a_problem_held_by_a_smart_pointer) {
    NoGrid on_the_stack;
    BOOST_CHECK_THROW(on_the_stack.solve(test::quiet()), RaptorError);
}

BOOST_AUTO_TEST_CASE(repair_margins_tighten_only_rows_with_an_instance) {
    auto traj = std::make_shared<Polynomial>(1.0, 3, 2, Uniform, 2);
    JointLimits limits(traj, VecX::Constant(2, -1.0), VecX::Constant(2, 1.0));
    limits.repair_margin = 0.25;
    limits.compute_bounds();
    BOOST_TEST(limits.g_lb.maxCoeff() == -0.75);
    BOOST_TEST(limits.g_ub.minCoeff() == 0.75);
    limits.repair_margin = 5.0;  // more than the width: both bounds meet in the middle
    limits.compute_bounds();
    BOOST_TEST(limits.g_lb.cwiseAbs().maxCoeff() == 0.0);
    BOOST_TEST(limits.g_ub.cwiseAbs().maxCoeff() == 0.0);
}

BOOST_AUTO_TEST_SUITE_END()
