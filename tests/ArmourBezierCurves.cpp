#include "ArmourBezierCurves.h"
#include <boost/test/unit_test.hpp>

#include <limits>

#include "TrajectoryChecks.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_ArmourBezierCurves)

using namespace RAPTOR;

BOOST_AUTO_TEST_CASE(boundary_conditions_hold_exactly) {
    const int Nact = 7;
    for (unsigned seed : {1u, 2u, 3u}) {
        const Eigen::VectorXd q0 = test::random_vector(Nact, seed, -3, 3);
        const Eigen::VectorXd q_d0 = test::random_vector(Nact, seed + 10, -2, 2);
        const Eigen::VectorXd q_dd0 = test::random_vector(Nact, seed + 20, -5, 5);
        ArmourBezierCurves traj(1.5, 9, Nact, Chebyshev, q0, q_d0, q_dd0);
        const Eigen::VectorXd z = test::random_vector(Nact, seed + 30, -3, 3);
        traj.compute(z);
        BOOST_TEST((traj.q(0) - q0).cwiseAbs().maxCoeff() < 1e-14);
        BOOST_TEST((traj.q_d(0) - q_d0).cwiseAbs().maxCoeff() < 1e-13);
        BOOST_TEST((traj.q_dd(0) - q_dd0).cwiseAbs().maxCoeff() < 1e-12);
        BOOST_TEST((traj.q(8) - z).cwiseAbs().maxCoeff() < 1e-14);
        BOOST_TEST(traj.q_d(8).cwiseAbs().maxCoeff() < 1e-13);
        BOOST_TEST(traj.q_dd(8).cwiseAbs().maxCoeff() < 1e-12);
        // Each joint's end point drives only that joint.
        BOOST_TEST((traj.pq_pz(4) - Eigen::MatrixXd(traj.pq_pz(4).diagonal().asDiagonal()))
                       .cwiseAbs()
                       .maxCoeff() == 0.0);
    }
}

BOOST_AUTO_TEST_CASE(derivatives_match_finite_differences) {
    const int Nact = 4;
    for (unsigned seed : {1u, 2u, 3u}) {
        ArmourBezierCurves traj(1.0, 7, Nact, Uniform, test::random_vector(Nact, seed),
                                test::random_vector(Nact, seed + 1),
                                test::random_vector(Nact, seed + 2));
        test::check_trajectory(traj, test::random_vector(Nact, seed + 3));
    }
}

BOOST_AUTO_TEST_CASE(initial_state_sizes_are_checked) {
    const Eigen::VectorXd ok = Eigen::VectorXd::Zero(7), bad = Eigen::VectorXd::Zero(6);
    BOOST_CHECK_THROW(ArmourBezierCurves(1.0, 5, 7, Uniform, bad, ok, ok), RaptorError);
    BOOST_CHECK_THROW(ArmourBezierCurves(1.0, 5, 7, Uniform, ok, bad, ok), RaptorError);
    BOOST_CHECK_THROW(ArmourBezierCurves(1.0, 5, 7, Uniform, ok, ok, bad), RaptorError);
    try {
        ArmourBezierCurves(1.0, 5, 7, Uniform, ok, bad, ok);
    } catch (const RaptorError& e) {
        BOOST_TEST(std::string(e.what()) == "ArmourBezierCurves: q_d0 has size 6, expected 7");
    }
}

BOOST_AUTO_TEST_CASE(limit_box_holds_the_limits_at_every_instant) {
    // From rest the smoothstep peaks at 1.875 (z - q0) / T at t = T/2 (sample 500 of 1001).
    const Eigen::Vector3d q0(0.1, -0.2, 0.3), rest = Eigen::Vector3d::Zero();
    const Eigen::Vector3d lower(-1.0, -5.0, -std::numeric_limits<double>::infinity());
    const Eigen::Vector3d upper(1.0, 5.0, std::numeric_limits<double>::infinity());
    const Eigen::Vector3d velocity(1.0, 0.5, 2.0);
    ArmourBezierCurves traj(2.0, 5, 3, Uniform, q0, rest, rest);
    const auto [zl, zu] = traj.limit_box(lower, upper, velocity, 1001);
    for (int j = 0; j < 3; j++) {
        const double reach = velocity(j) * 2.0 / 1.875;
        BOOST_TEST(std::abs(zu(j) - std::min(q0(j) + reach, upper(j))) < 1e-12);
        BOOST_TEST(std::abs(zl(j) - std::max(q0(j) - reach, lower(j))) < 1e-12);
    }
    // Moving: the box is narrower on the side the start velocity pushes towards, and the
    // corners keep every limit on a fine grid while a step outside breaks one.
    const Eigen::Vector3d q_d0(0.3, -0.2, 0.5), q_dd0(0.4, 0.1, -0.3);
    ArmourBezierCurves moving(1.0, 5, 3, Uniform, q0, q_d0, q_dd0);
    const auto [ml, mu] = moving.limit_box(lower, upper, velocity, 2001);
    auto worst_excess = [&](const Eigen::VectorXd& z) {
        ArmourBezierCurves fine(1.0, 4001, 3, Uniform, q0, q_d0, q_dd0);
        fine.compute(z, false);
        double worst = -1.0;
        for (int i = 0; i < fine.N; i++) {
            worst = std::max(worst, (fine.q_d(i).cwiseAbs() - velocity).maxCoeff());
            worst = std::max(worst, (fine.q(i) - upper).maxCoeff());
            worst = std::max(worst, (lower - fine.q(i)).maxCoeff());
        }
        return worst;
    };
    BOOST_TEST(worst_excess(mu) < 1e-6);
    BOOST_TEST(worst_excess(ml) < 1e-6);
    BOOST_TEST(worst_excess(mu + Eigen::Vector3d(0.01, 0.0, 0.0)) > 0.0);
    BOOST_TEST(worst_excess(ml - Eigen::Vector3d(0.0, 0.0, 0.01)) > 0.0);
}

BOOST_AUTO_TEST_SUITE_END()
