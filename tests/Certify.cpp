// certify(problem, z): the main Kinova example's solution (Armour and Polynomial families), its
// limits, torques and clearances certified for all t (margins within 1e-3, 1 % of the limits and
// 1 mm of 1000 samples' figures), the end conditions undecided, user-style blocks, bad input.
#include "Certify.h"
#include <boost/test/unit_test.hpp>

#include "CertificationChecks.h"
#include "DynamicsFixtures.h"
#include "KinovaConstants.h"
#include "KinovaTrajectoryOptimizer.h"
#include "OptimizerChecks.h"
#include "Polynomial.h"
#include "Rnea.h"
#include "TargetConfiguration.h"
#include "TorqueLimits.h"
#include "TrajectoryTerminalConstraints.h"
#include "VelocityLimits.h"

BOOST_AUTO_TEST_SUITE(test_Certify)

using namespace RAPTOR;

namespace {

/// min over joints and 1000 uniform samples of the distance to [lower, upper].
double sampled_margin(Trajectories& traj, const VecX& z, double T, LimitedQuantity quantity,
                      const VecX& lower, const VecX& upper) {
    double margin = std::numeric_limits<double>::infinity();
    VecX q, q_d, q_dd;
    for (int k = 0; k < 1000; k++) {
        traj.compute(z, T * k / 999, q, q_d, q_dd);
        const VecX& x = quantity == LimitedQuantity::Position   ? q
                        : quantity == LimitedQuantity::Velocity ? q_d
                                                                : q_dd;
        for (int j = 0; j < x.size(); j++) {
            margin = std::min({margin, upper(j) - x(j), x(j) - lower(j)});
        }
    }
    return margin;
}

/// The problem's TorqueLimits block.
std::shared_ptr<Constraints> torques(const Optimizer& problem) {
    for (const auto& block : problem.constraints) {
        if (dynamic_cast<const TorqueLimits*>(block.get()) != nullptr) {
            return block;
        }
    }
    return nullptr;
}

/// min over joints and 1000 uniform samples of the torques' distance to their limits (rnea).
double sampled_torque_margin(const TorqueLimits& block, const VecX& z, double T) {
    double margin = std::numeric_limits<double>::infinity();
    VecX q, q_d, q_dd;
    for (int k = 0; k < 1000; k++) {
        block.dynamics->traj->compute(z, T * k / 999, q, q_d, q_dd);
        const VecX tau = rnea(block.dynamics->model, q, q_d, q_dd);
        for (int j = 0; j < tau.size(); j++) {
            margin = std::min({margin, block.upper(j) - tau(j), tau(j) - block.lower(j)});
        }
    }
    return margin;
}

/// A user's subclass of a library limit block: its rows may be computed otherwise.
class MyVelocityLimits : public VelocityLimits {
  public:
    using VelocityLimits::VelocityLimits;
};

}  // namespace

BOOST_AUTO_TEST_CASE(the_main_kinova_example_is_certified_where_it_can_be) {
    for (bool polynomial : {false, true}) {
        Ipopt::SmartPtr<Kinova::TrajectoryOptimizer> problem = new Kinova::TrajectoryOptimizer();
        Kinova::TrajectoryTask task = Kinova::TrajectoryTask::default_scene();
        task.polynomial = polynomial;
        problem->set_parameters(test::kinova(), task);
        BOOST_REQUIRE(problem->solve(test::quiet()) == Ipopt::Solve_Succeeded);
        const VecX z = problem->solution;
        const CertificationReport report = certify(*problem, z);
        BOOST_TEST_MESSAGE(report.summary());
        BOOST_TEST_CONTEXT((polynomial ? "Polynomial" : "Armour") << ": " << report.summary()) {
            BOOST_REQUIRE(report.families.size() == problem->constraints.size());
            int certified = 0;
            for (size_t b = 0; b < problem->constraints.size(); b++) {
                const FamilyCertificate& f = report.families[b];
                const auto* limits =
                    dynamic_cast<const TrajectoryLimits*>(problem->constraints[b].get());
                if (problem->constraints[b] == problem->collision) {
                    // Contact-free for every t: the rigorous smallest clearance lies below
                    // every one of 1000 samples, and within 1 mm of them.
                    BOOST_TEST(f.verdict == Verdict::Certified, f.describe());
                    const double sampled =
                        test::sampled_clearance(*problem->collision, z, report.duration);
                    BOOST_TEST(f.worst.margin <= sampled + 1e-12);
                    BOOST_TEST(sampled - f.worst.margin < 1e-3);
                    BOOST_TEST(f.worst.margin_attained >= f.worst.margin);
                    certified++;
                    continue;
                }
                if (problem->constraints[b] == torques(*problem)) {
                    // Every torque within its limit for every t (interval RNEA): the rigorous
                    // margin below the 1000 samples' and within 1 % of it.
                    BOOST_TEST(f.verdict == Verdict::Certified, f.describe());
                    const auto& block = static_cast<const TorqueLimits&>(*problem->constraints[b]);
                    const double sampled = sampled_torque_margin(block, z, report.duration);
                    BOOST_TEST(f.worst.margin <= sampled + 1e-9);
                    BOOST_TEST(sampled - f.worst.margin < 0.01 * sampled,
                               "rigorous " << f.worst.margin << ", sampled " << sampled);
                    certified++;
                    continue;
                }
                if (limits == nullptr) {
                    // The end conditions (rows at fixed instants): no interval method.
                    BOOST_TEST(f.verdict == Verdict::Undecided);
                    BOOST_TEST(f.reason.find("no interval method") != std::string::npos);
                    continue;
                }
                BOOST_TEST(f.verdict == Verdict::Certified, f.describe());
                certified++;
                // Tightness: the rigorous margin is below the sampled one, within 1e-3.
                const double sampled =
                    sampled_margin(*limits->traj, z, report.duration, limits->quantity,
                                   limits->lower, limits->upper);
                BOOST_TEST(f.worst.margin <= sampled + 1e-12);
                BOOST_TEST(sampled - f.worst.margin < 1e-3);
                BOOST_TEST(f.worst.margin_attained >= f.worst.margin);
            }
            BOOST_TEST(certified == 4);  // the limits, the torques, the clearances
            BOOST_TEST(report.summary().find("JointLimits position, VelocityLimits velocity, "
                                             "TorqueLimits torque, CollisionAvoidance "
                                             "clearance") != std::string::npos);
            BOOST_TEST(report.summary().find("for all t in [0, 1] s") != std::string::npos);
            BOOST_TEST(report.subintervals > 0);
        }
    }
}

BOOST_AUTO_TEST_CASE(user_blocks_and_bad_input) {
    Optimizer problem;
    auto traj = std::make_shared<Polynomial>(1.0, 5, 2, Uniform, 5);
    problem.traj = traj;
    const VecX limit = VecX::Constant(2, 2.0);
    problem.add_constraint(
        std::make_shared<test::FirstCoefficientRow>("UserRow", traj->varLength, -1e19, 1.0));
    problem.add_constraint(std::make_shared<MyVelocityLimits>(traj, -limit, limit));
    problem.add_constraint(std::make_shared<VelocityLimits>(traj, -limit, limit));
    VecX z = VecX::Zero(traj->varLength);
    z(1) = 1.0;  // q_1 = t: velocity 1
    const CertificationReport report = certify(problem, z);
    BOOST_REQUIRE(report.families.size() == 3);
    BOOST_TEST(report.families[0].block == "UserRow");
    BOOST_TEST(report.families[0].verdict == Verdict::Undecided);
    BOOST_TEST(report.families[1].verdict == Verdict::Undecided);  // a subclass: not assumed
    BOOST_TEST(report.families[2].verdict == Verdict::Certified);
    BOOST_TEST(std::abs(report.families[2].worst.margin - 1.0) < 1e-9);
    BOOST_TEST(!report.certified());
    BOOST_TEST(report.count(Verdict::Undecided) == 2);
    BOOST_CHECK_THROW(certify(problem, VecX::Zero(3)), RaptorError);
    // Violated between the instances: velocity 3 > 2 everywhere.
    z(1) = 3.0;
    const CertificationReport violated = certify(problem, z);
    BOOST_TEST(violated.families[2].verdict == Verdict::Violated);
    BOOST_TEST(violated.summary().find("VelocityLimits velocity: violated at t = ") !=
               std::string::npos);
}

namespace {

/// One joint pulled as far as it can go in 1 s at |q_d| <= 1 from rest, solved with `repair`.
Ipopt::SmartPtr<Optimizer> riding_its_velocity_limit(const RepairSettings& repair) {
    Ipopt::SmartPtr<Optimizer> problem = new Optimizer();
    auto traj = std::make_shared<Polynomial>(1.0, 8, 1, Chebyshev, 6);
    problem->traj = traj;
    const VecX one = VecX::Ones(1), zero = VecX::Zero(1);
    problem->add_constraint(std::make_shared<VelocityLimits>(traj, -one, one));
    problem->add_constraint(std::make_shared<TrajectoryInitialConstraints>(traj, zero, zero, zero));
    problem->add_cost(
        std::make_shared<TargetConfiguration>(traj, VecX::Constant(1, 5.0), std::vector<int>{7}));
    BOOST_REQUIRE(problem->solve(test::quiet(), repair) == Ipopt::Solve_Succeeded);
    return problem;
}

}  // namespace

BOOST_AUTO_TEST_CASE(solve_with_certify_repairs_what_the_samples_allow) {
    // One joint pulled as far as it can go in 1 s at |q_d| <= 1 from rest: the optimum rides
    // the velocity limit, and Ipopt's tolerance leaves it a little over between (and at) the
    // instances, within the fine grid's 1e-6 allowance. RepairSettings::certify re-solves with
    // the times added and the margin tightened: certified.
    auto build = [](bool certify) {
        RepairSettings repair;
        repair.certify = certify;
        return riding_its_velocity_limit(repair);
    };
    Ipopt::SmartPtr<Optimizer> plain = build(false);
    BOOST_TEST(!plain->certification);
    const CertificationReport before = certify(*plain, plain->solution);
    BOOST_TEST_MESSAGE(before.summary());
    Ipopt::SmartPtr<Optimizer> certified = build(true);
    BOOST_REQUIRE(certified->certification);
    BOOST_TEST_MESSAGE(certified->certification->summary()
                       << " after " << certified->certify_rounds << " re-solves");
    BOOST_TEST(certified->certification->families[0].verdict == Verdict::Certified);
    BOOST_TEST(certified->fine_grid.ok);
    if (before.families[0].verdict == Verdict::Violated) {
        BOOST_TEST(certified->certify_rounds >= 1);
    }
}

BOOST_AUTO_TEST_CASE(solve_with_certify_repairs_an_undecided_family) {
    // The same limit-riding joint certified with a shallow subdivision (max_depth 3): the hull of
    // a piece that straddles the limit cannot be split further, so the family is undecided
    // rather than violated. The repair adds that interval's midpoint, tightens the block by the
    // possible excess and re-solves until the shallow certificate holds.
    auto build = [](bool certify) {
        RepairSettings repair;
        repair.certify = certify;
        repair.certification.max_depth = 3;
        return std::make_pair(riding_its_velocity_limit(repair), repair);
    };
    auto [plain, shallow] = build(false);
    const CertificationReport before = certify(*plain, plain->solution, shallow.certification);
    BOOST_TEST_MESSAGE(before.summary());
    auto [repaired, settings] = build(true);
    BOOST_REQUIRE(repaired->certification);
    BOOST_TEST_MESSAGE(repaired->certification->summary()
                       << " after " << repaired->certify_rounds << " re-solves");
    BOOST_TEST(before.families[0].verdict == Verdict::Undecided);
    BOOST_TEST(before.families[0].reason.empty());
    BOOST_TEST(before.families[0].worst.shortfall > 0.0);
    BOOST_TEST(repaired->certification->families[0].verdict == Verdict::Certified);
    BOOST_TEST(repaired->fine_grid.ok);
    BOOST_TEST(repaired->constraints[0]->repair_margin >= settings.certify_undecided_margin);
    // The end conditions (no interval method) stay undecided and cause no re-solve of their own.
    BOOST_TEST(repaired->certification->families[1].verdict == Verdict::Undecided);
    BOOST_TEST(repaired->certify_rounds == 1);
}

BOOST_AUTO_TEST_SUITE_END()
