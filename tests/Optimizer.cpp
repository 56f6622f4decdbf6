#include "Optimizer.h"

#include <IpIpoptApplication.hpp>
#include <boost/test/unit_test.hpp>
#include <random>
#include <set>
#include <sstream>

#include "DynamicsFixtures.h"
#include "FiniteDifference.h"
#include "InverseKinematicsProblem.h"
#include "JointLimits.h"
#include "KinovaTrajectoryOptimizer.h"
#include "MinimumTorqueProblem.h"
#include "OptimizerChecks.h"
#include "Planner.h"
#include "Polynomial.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_Optimizer)

using namespace RAPTOR;
using Index = Ipopt::Index;

namespace {

Kinova::TrajectoryTask small_task(bool polynomial) {
    Kinova::TrajectoryTask task = Kinova::TrajectoryTask::default_scene();
    task.polynomial = polynomial;
    task.N = 5;
    return task;
}

}  // namespace

BOOST_AUTO_TEST_CASE(kinova_problems_assemble_exact_derivatives) {
    const auto model = test::kinova();
    for (bool polynomial : {false, true}) {
        Kinova::TrajectoryOptimizer nlp;
        nlp.set_parameters(model, small_task(polynomial));
        std::mt19937 rng(polynomial ? 2 : 1);
        // Near the straight motion, so that spheres meet the obstacles' faces, edges and corners.
        const VecX z = nlp.straight_motion() + test::random_state(nlp.traj->varLength, rng, 0.05);
        test::check_assembled_derivatives(nlp, z, 3);
    }
}

BOOST_AUTO_TEST_CASE(other_example_problems_assemble_exact_derivatives) {
    const auto model = test::kinova();
    const Kinova::TrajectoryTask scene = Kinova::TrajectoryTask::default_scene();
    std::mt19937 rng(7);
    {
        Kinova::InverseKinematicsProblem ik;
        ik.set_parameters(model, scene.q0, Eigen::Vector3d(0.35, -0.35, 0.42),
                          rpy_to_rotation(M_PI, 0, 0.3), scene.boxes);
        test::check_assembled_derivatives(ik, scene.q0 + test::random_state(7, rng, 0.2), 4);
    }
    {
        Kinova::MinimumTorqueProblem torque;
        const VecX q_end = (VecX(7) << 0.9, -0.4, 0.5, 0.6, -0.4, 0.8, 0.7).finished();
        torque.set_parameters(model, scene.q0, q_end, 4);
        test::check_assembled_derivatives(
            torque, torque.initial_guess + test::random_state(torque.traj->varLength, rng, 0.05),
            5);
    }
    for (const char* file : {"franka_panda.yaml", "kinova_gen3.yaml"}) {
        planner::PlannerTask task =
            planner::load_task(std::string(RAPTOR_EXAMPLES_DIR) + "/URDF/tasks/" + file);
        task.instances = 3;
        planner::Planner planner;
        planner.set_parameters(task);
        test::check_assembled_derivatives(
            planner,
            planner.straight_motion() + test::random_state(planner.traj->varLength, rng, 0.02), 6);
    }
}

BOOST_AUTO_TEST_CASE(new_x_evaluates_the_chain_once) {
    const auto model = test::kinova();
    Kinova::TrajectoryOptimizer nlp;
    nlp.set_parameters(model, small_task(false));
    Index n, m, nnz_jac, nnz_h;
    Ipopt::TNLP::IndexStyleEnum style;
    nlp.get_nlp_info(n, m, nnz_jac, nnz_h, style);
    VecX z = nlp.task.q0, g(m), grad(n);
    double f;
    nlp.eval_f(n, z.data(), true, f);
    nlp.eval_g(n, z.data(), false, m, g.data());
    nlp.eval_grad_f(n, z.data(), false, grad.data());
    // Same point, new_x = false: served from the blocks, so a changed block result would show.
    nlp.collision->g(0) += 1.0;
    VecX g2(m);
    nlp.eval_g(n, z.data(), false, m, g2.data());
    BOOST_TEST(g2(m - nlp.collision->m) == g(m - nlp.collision->m) + 1.0);
    // A new point re-evaluates every block.
    z(0) += 1e-3;
    nlp.eval_g(n, z.data(), true, m, g2.data());
    BOOST_TEST(std::abs(g2(m - nlp.collision->m) - g(m - nlp.collision->m)) < 0.1);
}

BOOST_AUTO_TEST_CASE(jacobian_memory_serves_points_it_has_seen) {
    // jacobian_memory (what solve() turns on for Ipopt's derivative checker): a point seen
    // before gets the same values; the blocks themselves stay where they were last evaluated, and
    // every other callback still evaluates at its own point.
    const auto model = test::kinova();
    Kinova::TrajectoryOptimizer nlp, fresh;
    nlp.set_parameters(model, small_task(true));
    fresh.set_parameters(model, small_task(true));
    Index n, m, nnz_jac, nnz_h;
    Ipopt::TNLP::IndexStyleEnum style;
    nlp.get_nlp_info(n, m, nnz_jac, nnz_h, style);
    fresh.get_nlp_info(n, m, nnz_jac, nnz_h, style);
    nlp.jacobian_memory = 2;
    std::mt19937 rng(3);
    const VecX z1 = nlp.straight_motion(), z2 = z1 + 1e-3 * test::random_state(n, rng),
               z3 = z1 - 1e-3 * test::random_state(n, rng);
    std::vector<double> j1(nnz_jac), j2(nnz_jac), again(nnz_jac), reference(nnz_jac);
    nlp.eval_jac_g(n, z1.data(), true, m, nnz_jac, nullptr, nullptr, j1.data());
    nlp.eval_jac_g(n, z2.data(), true, m, nnz_jac, nullptr, nullptr, j2.data());
    nlp.collision->pg_pz.setZero();  // the blocks' results are not read for a remembered point
    nlp.eval_jac_g(n, z1.data(), true, m, nnz_jac, nullptr, nullptr, again.data());
    BOOST_TEST(again == j1);
    fresh.eval_jac_g(n, z1.data(), true, m, nnz_jac, nullptr, nullptr, reference.data());
    BOOST_TEST(j1 == reference);
    // eval_g at z1 evaluates there (the blocks were at z2).
    VecX g(m), g_fresh(m);
    nlp.eval_g(n, z1.data(), true, m, g.data());
    fresh.eval_g(n, z1.data(), true, m, g_fresh.data());
    BOOST_TEST((g - g_fresh).cwiseAbs().maxCoeff() == 0.0);
    // Two points kept: a third pushes out the first, which is evaluated again (and equal).
    nlp.eval_jac_g(n, z3.data(), true, m, nnz_jac, nullptr, nullptr, again.data());
    nlp.eval_jac_g(n, z1.data(), true, m, nnz_jac, nullptr, nullptr, again.data());
    BOOST_TEST(again == reference);
}

namespace {
/// A block that produces NaN at one row: the optimizer must refuse the point and say where.
class NanBlock : public Constraints {
  public:
    explicit NanBlock(int varLength) : Constraints("NanBlock", 3, varLength) {
        for (int k = 0; k < 3; k++) {
            declare_row(k, {0});
        }
        finish_pattern();
    }
    std::string row_description(int k) const override { return "test row " + std::to_string(k); }

  protected:
    void evaluate(const VecX& z, bool, bool) override {
        g = VecX::Constant(3, z(0));
        g(1) = std::nan("");
    }
    void fill_bounds() override {
        g_lb.setZero();
        g_ub.setOnes();
    }
};
}  // namespace

BOOST_AUTO_TEST_CASE(nan_makes_the_callback_fail_and_names_the_row) {
    Optimizer nlp;
    nlp.traj = std::make_shared<Polynomial>(1.0, 3, 1, Uniform, 1);
    nlp.add_constraint(std::make_shared<NanBlock>(2));
    Index n, m, nnz_jac, nnz_h;
    Ipopt::TNLP::IndexStyleEnum style;
    nlp.get_nlp_info(n, m, nnz_jac, nnz_h, style);
    std::stringstream captured;
    std::streambuf* old = std::cerr.rdbuf(captured.rdbuf());
    VecX z = VecX::Zero(2), g(3);
    const bool ok = nlp.eval_g(n, z.data(), true, m, g.data());
    std::cerr.rdbuf(old);
    BOOST_TEST(!ok);
    BOOST_TEST(
        captured.str().find("block NanBlock row 1 (test row 1) is not finite") != std::string::npos,
        captured.str());
}

BOOST_AUTO_TEST_CASE(infeasible_task_ends_with_a_clear_status) {
    // The goal puts the wrist inside a box: the Polynomial variant must reach the goal, so no
    // feasible trajectory exists.
    const auto model = test::kinova();
    Kinova::TrajectoryTask task = small_task(true);
    task.N = 8;
    BoxObstacle around_goal;
    around_goal.name = "box_around_goal";
    FrameKinematics wrist(model, "spherical_wrist_2_link");
    wrist.compute(task.q_goal, false);
    around_goal.center = wrist.position;
    around_goal.half_sizes = Eigen::Vector3d::Constant(0.1);
    task.boxes.push_back(around_goal);
    Ipopt::SmartPtr<Kinova::TrajectoryOptimizer> nlp = new Kinova::TrajectoryOptimizer();
    nlp->set_parameters(model, task);
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    app->Options()->SetIntegerValue("print_level", 0);
    app->Options()->SetIntegerValue("max_iter", 200);
    app->Options()->SetStringValue("linear_solver", "mumps");
    BOOST_REQUIRE(app->Initialize() == Ipopt::Solve_Succeeded);
    const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
    BOOST_TEST_MESSAGE("status " << static_cast<int>(status) << ", max violation "
                                 << nlp->max_violation << " in " << nlp->max_violation_block);
    BOOST_TEST(status != Ipopt::Solve_Succeeded);
    BOOST_TEST(!nlp->ifFeasible);
    BOOST_TEST(nlp->max_violation > 1e-3);
    // Ipopt's verdict comes from its restoration phase, whose iterations are counted apart.
    BOOST_TEST_MESSAGE("iterations " << nlp->iterations << ", restoration "
                                     << nlp->restoration_iterations);
    BOOST_TEST(nlp->restoration_iterations > 0);
    BOOST_TEST(nlp->restoration_iterations <= nlp->iterations);
    BOOST_TEST((nlp->max_violation_block == "CollisionAvoidance" ||
                nlp->max_violation_block == "TrajectoryTerminalConstraints"));
    std::stringstream table;
    std::streambuf* old = std::cout.rdbuf(table.rdbuf());
    nlp->summarize_constraints();
    std::cout.rdbuf(old);
    BOOST_TEST(table.str().find("constraint rows violated by more than") != std::string::npos,
               table.str());
    BOOST_TEST(table.str().find(nlp->max_violation_where) != std::string::npos, table.str());
}

BOOST_AUTO_TEST_CASE(a_warm_start_resumes_from_the_last_multipliers) {
    // Solved once, then again from its own solution and multipliers (Ipopt's warm start): the
    // second solve starts at the optimum and needs only a few iterations; a cold start from the
    // same point re-centres and takes more.
    const auto model = test::kinova();
    Ipopt::SmartPtr<Kinova::TrajectoryOptimizer> nlp = new Kinova::TrajectoryOptimizer();
    nlp->set_parameters(model, small_task(true));
    SolverSettings settings;
    settings.quiet = true;
    settings.tol = 1e-8;
    RepairSettings no_repair;
    no_repair.enabled = false;
    no_repair.warn_unverified = false;
    BOOST_REQUIRE(nlp->solve(settings, no_repair) == Ipopt::Solve_Succeeded);
    const int first = nlp->iterations;
    const VecX solution = nlp->solution;
    BOOST_TEST(nlp->lambda.size() == nlp->num_constraints());
    BOOST_TEST(nlp->z_L.size() == solution.size());
    BOOST_TEST(nlp->z_U.size() == solution.size());
    BOOST_TEST(nlp->lambda.cwiseAbs().maxCoeff() > 0.0);  // some row is active

    nlp->initial_guess = solution;
    BOOST_REQUIRE(nlp->solve(settings, no_repair) == Ipopt::Solve_Succeeded);
    const int cold = nlp->iterations;

    SolverSettings warm = settings;
    warm.string_options["warm_start_init_point"] = "yes";
    for (const char* option :
         {"warm_start_bound_push", "warm_start_bound_frac", "warm_start_slack_bound_push",
          "warm_start_slack_bound_frac", "warm_start_mult_bound_push"}) {
        warm.numeric_options[option] = 1e-9;
    }
    warm.numeric_options["mu_init"] = 1e-9;
    nlp->initial_guess = solution;
    nlp->initial_lambda = nlp->lambda;
    nlp->initial_z_L = nlp->z_L;
    nlp->initial_z_U = nlp->z_U;
    BOOST_REQUIRE(nlp->solve(warm, no_repair) == Ipopt::Solve_Succeeded);
    BOOST_TEST_MESSAGE("iterations: first " << first << ", cold from the solution " << cold
                                            << ", warm " << nlp->iterations);
    BOOST_TEST(nlp->iterations < cold);
    BOOST_TEST((nlp->solution - solution).cwiseAbs().maxCoeff() < 1e-4);

    // Multipliers of the wrong size: the solve does not start, and the message says which.
    nlp->initial_lambda = VecX::Zero(nlp->num_constraints() + 1);
    std::stringstream err;
    std::streambuf* old = std::cerr.rdbuf(err.rdbuf());
    const Ipopt::ApplicationReturnStatus status = nlp->solve(warm, no_repair);
    std::cerr.rdbuf(old);
    BOOST_TEST(status != Ipopt::Solve_Succeeded);
    BOOST_TEST(err.str().find("initial_lambda has size") != std::string::npos, err.str());
}

BOOST_AUTO_TEST_CASE(limited_memory_hessian_still_works) {
    // With hessian_approximation = limited-memory Ipopt never calls eval_h; the same problem
    // still solves.
    const auto model = test::kinova();
    Ipopt::SmartPtr<Kinova::TrajectoryOptimizer> nlp = new Kinova::TrajectoryOptimizer();
    nlp->set_parameters(model, small_task(false));
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    app->Options()->SetIntegerValue("print_level", 0);
    app->Options()->SetStringValue("linear_solver", "mumps");
    app->Options()->SetStringValue("hessian_approximation", "limited-memory");
    app->Options()->SetIntegerValue("max_iter", 300);
    BOOST_REQUIRE(app->Initialize() == Ipopt::Solve_Succeeded);
    const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
    BOOST_TEST(status == Ipopt::Solve_Succeeded);
    BOOST_TEST(nlp->ifFeasible);
    BOOST_TEST(nlp->timing[4].calls == 0);  // eval_h never ran
}

BOOST_AUTO_TEST_SUITE_END()
