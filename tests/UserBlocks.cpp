// Blocks written the way a user writes them: by subclassing Constraints and Costs and, as the
// headers allow, adding into the derivative arrays (+=) instead of assigning them. The
// contracts the headers state (what is zeroed before evaluate) must hold for them too, at
// every evaluation, not only the first.
#include <boost/test/unit_test.hpp>
#include <limits>
#include <random>

#include "ConstraintChecks.h"
#include "CostChecks.h"
#include "OptimizerChecks.h"
#include "Polynomial.h"
#include "Regrid.h"
#include "TargetConfiguration.h"
#include "TrajectoryTerminalConstraints.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_UserBlocks)

using namespace RAPTOR;

namespace {

/// Row k = sum over the terms t of c_kt * prod(z_a, z_b) + d_k sin(z_k): each term's value,
/// gradient and Hessian are added in turn.
class SumOfTermsConstraint : public Constraints {
  public:
    explicit SumOfTermsConstraint(int varLength) : Constraints("SumOfTerms", 3, varLength) {
        for (int k = 0; k < m; k++) {
            declare_row(k, {k, (k + 1) % varLength, (k + 2) % varLength});
        }
        finish_pattern();
    }

  protected:
    void evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) override {
        const int n = varLength;
        for (int k = 0; k < m; k++) {
            const int a = k, b = (k + 1) % n, c = (k + 2) % n;
            g(k) = z(a) * z(b) + 0.5 * z(b) * z(c) + std::sin(z(a));
            if (compute_derivatives) {
                // term 1: z_a z_b
                pg_pz(k, a) += z(b);
                pg_pz(k, b) += z(a);
                // term 2: z_b z_c / 2
                pg_pz(k, b) += 0.5 * z(c);
                pg_pz(k, c) += 0.5 * z(b);
                // term 3: sin z_a
                pg_pz(k, a) += std::cos(z(a));
            }
            if (compute_hessian) {
                pg_pz_pz(k)(a, b) += 1.0;
                pg_pz_pz(k)(b, a) += 1.0;
                pg_pz_pz(k)(b, c) += 0.5;
                pg_pz_pz(k)(c, b) += 0.5;
                pg_pz_pz(k)(a, a) += -std::sin(z(a));
            }
        }
    }
    void fill_bounds() override {
        g_lb = VecX::Constant(m, -1.0);
        g_ub = VecX::Constant(m, 1.0);
    }
};

/// f = sum_k (z_k^2 + z_k z_{k+1})^... summed term by term into grad_f and hess_f.
class SumOfTermsCost : public Costs {
  public:
    explicit SumOfTermsCost(int varLength) : Costs("SumOfTermsCost", varLength) {}

  protected:
    void evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) override {
        f = 1.0;
        for (int k = 0; k + 1 < varLength; k++) {
            f += z(k) * z(k) * z(k + 1) * z(k + 1);
            if (compute_derivatives) {
                grad_f(k) += 2.0 * z(k) * z(k + 1) * z(k + 1);
                grad_f(k + 1) += 2.0 * z(k) * z(k) * z(k + 1);
            }
            if (compute_hessian) {
                hess_f(k, k) += 2.0 * z(k + 1) * z(k + 1);
                hess_f(k + 1, k + 1) += 2.0 * z(k) * z(k);
                hess_f(k, k + 1) += 4.0 * z(k) * z(k + 1);
                hess_f(k + 1, k) += 4.0 * z(k) * z(k + 1);
            }
        }
    }
};

class UserProblem : public Optimizer {
  public:
    void set_parameters() {
        traj = std::make_shared<Polynomial>(1.0, 4, 2, Uniform, 2);  // varLength 6
        add_constraint(std::make_shared<SumOfTermsConstraint>(traj->varLength));
        add_cost(std::make_shared<SumOfTermsCost>(traj->varLength), 0.8);
    }
};

VecX random_point(int n, unsigned seed) {
    std::mt19937 rng(seed);
    return test::random_state(n, rng, 1.0);
}

/// A path constraint a user writes on a trajectory: the sum of the joint positions at every
/// instance stays at most `ceiling`. It joins the fine-grid verification and the repairs through
/// on_grid (the same block on the counterpart trajectory) and places its rows in time with
/// row_instance.
class PositionSumBelow : public Constraints {
  public:
    PositionSumBelow(std::shared_ptr<Trajectories> traj_in, double ceiling_in)
        : Constraints("PositionSumBelow", traj_in->N, traj_in->varLength),
          traj(std::move(traj_in)),
          ceiling(ceiling_in) {
        std::vector<int> columns;
        for (int j = 0; j < traj->Nact; j++) {
            for (int c : traj->joint_dependencies(j)) {
                columns.push_back(c);
            }
        }
        for (int k = 0; k < m; k++) {
            declare_row(k, columns);
        }
        finish_pattern();
    }
    std::shared_ptr<Constraints> on_grid(Regrid& grid) const override {
        std::shared_ptr<Trajectories> moved = grid.trajectory(traj);
        return moved ? std::make_shared<PositionSumBelow>(moved, ceiling) : nullptr;
    }
    int row_instance(int k) const override { return k; }

    std::shared_ptr<Trajectories> traj;
    double ceiling;

  protected:
    void evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) override {
        traj->compute(z, compute_derivatives, compute_hessian);
        for (int i = 0; i < m; i++) {
            g(i) = traj->q(i).sum();
            if (compute_derivatives) {
                pg_pz.row(i) += traj->pq_pz(i).colwise().sum();  // added into: zeroed before
            }
        }
    }
    void fill_bounds() override {
        g_lb = VecX::Constant(m, -std::numeric_limits<double>::infinity());
        g_ub = VecX::Constant(m, ceiling);
    }
};

/// Two joints from rest at 0, pulled towards 2 at the interior instances, under the user's
/// ceiling: at the instances the sum sits at the ceiling, between them it bulges over it.
class BulgingProblem : public Optimizer {
  public:
    BulgingProblem() {
        traj = std::make_shared<Polynomial>(1.0, 4, 2, Uniform, 5);
        user = std::make_shared<PositionSumBelow>(traj, 1.0);
        add_constraint(user);
        add_constraint(std::make_shared<TrajectoryInitialConstraints>(
            traj, VecX::Zero(2), VecX::Zero(2), VecX::Zero(2)));
        add_cost(std::make_shared<TargetConfiguration>(traj, VecX::Constant(2, 2.0),
                                                       std::vector<int>{1, 2, 3}));
    }
    std::shared_ptr<PositionSumBelow> user;
};

}  // namespace

BOOST_AUTO_TEST_CASE(a_user_block_with_on_grid_is_verified_and_repaired) {
    SolverSettings quiet;
    quiet.quiet = true;
    RepairSettings off;
    off.enabled = false;
    Ipopt::SmartPtr<BulgingProblem> first = new BulgingProblem();
    BOOST_TEST(first->solve(quiet, off) == Ipopt::Solve_Succeeded);
    const FineGridVerdict between = first->verify_on_fine_grid(first->solution, RepairSettings());
    BOOST_TEST(between.checked);
    BOOST_TEST(!between.ok);
    BOOST_TEST(between.worst_block == "PositionSumBelow");
    BOOST_TEST(between.unverified.empty());
    BOOST_TEST(first->constraints[0] == std::shared_ptr<Constraints>(first->user));  // back

    Ipopt::SmartPtr<BulgingProblem> repaired = new BulgingProblem();
    RepairSettings repair;
    repair.max_rounds = 10;
    BOOST_TEST(repaired->solve(quiet, repair) == Ipopt::Solve_Succeeded);
    BOOST_TEST_MESSAGE("user block: " << repaired->repair_rounds << " rounds, grid "
                                      << repaired->final_grid_size);
    BOOST_TEST(repaired->fine_grid.checked);
    BOOST_TEST(repaired->fine_grid.ok);
    BOOST_TEST(repaired->repair_rounds >= 1);
    // Independently, on the verification's claim (1000 uniform samples; between them a sample
    // check cannot speak: that is certification's job): the sum at the returned solution.
    Polynomial fine(1.0, 1000, 2, Uniform, 5);
    fine.compute(repaired->solution, false);
    double worst = -1e9;
    for (int i = 0; i < fine.N; i++) {
        worst = std::max(worst, fine.q(i).sum());
    }
    BOOST_TEST(worst <= 1.0 + 1e-6);
}

BOOST_AUTO_TEST_CASE(a_block_that_adds_into_its_derivatives_is_right_at_every_evaluation) {
    SumOfTermsConstraint block(6);
    // check_constraint evaluates the Hessians, then many Jacobians, then the weighted Hessian;
    // the second and third points find the arrays holding the previous point's values.
    for (unsigned seed : {1u, 2u, 3u}) {
        test::check_constraint(block, random_point(6, seed), 1e-7, seed);
    }
    // The default weighted_hessian (what eval_h uses) at two points in a row, against the
    // per-row Hessians of a block that has never been evaluated before.
    const VecX z1 = random_point(6, 4), z2 = random_point(6, 5), lambda = random_point(3, 6);
    MatX H = MatX::Zero(6, 6);
    block.weighted_hessian(z1, lambda, H);
    H.setZero();
    block.weighted_hessian(z2, lambda, H);
    SumOfTermsConstraint fresh(6);
    fresh.compute(z2, true, true);
    MatX expected = MatX::Zero(6, 6);
    for (int k = 0; k < 3; k++) {
        expected += lambda(k) * fresh.pg_pz_pz(k);
    }
    BOOST_TEST(relative_max_error(H, expected) < 1e-14);
    BOOST_TEST(relative_max_error(block.pg_pz, fresh.pg_pz) < 1e-14);
}

BOOST_AUTO_TEST_CASE(a_cost_that_adds_into_its_derivatives_is_right_at_every_evaluation) {
    SumOfTermsCost cost(6);
    for (unsigned seed : {1u, 2u, 3u}) {
        test::check_cost(cost, random_point(6, seed), 1e-7);
    }
}

BOOST_AUTO_TEST_CASE(the_optimizer_assembles_user_blocks_exactly_at_successive_points) {
    UserProblem nlp;
    nlp.set_parameters();
    for (unsigned seed : {7u, 8u, 9u}) {
        test::check_assembled_derivatives(nlp, random_point(6, seed), seed);
    }
}

BOOST_AUTO_TEST_SUITE_END()
