#include "Polynomial.h"
#include <boost/test/unit_test.hpp>

#include "TrajectoryChecks.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_Polynomial)

using namespace RAPTOR;

BOOST_AUTO_TEST_CASE(values_follow_the_layout) {
    // Joint 1 of 2: q = 1 - 2 t + 3 t^2 + 0.5 t^3.
    Polynomial traj(2.0, 4, 2, Uniform, 3);
    Eigen::VectorXd z = Eigen::VectorXd::Zero(8);
    z.segment(4, 4) << 1.0, -2.0, 3.0, 0.5;
    traj.compute(z);
    for (int i = 0; i < traj.N; i++) {
        const double t = traj.tspan(i);
        BOOST_TEST(std::abs(traj.q(i)(1) - (1 - 2 * t + 3 * t * t + 0.5 * t * t * t)) < 1e-14);
        BOOST_TEST(std::abs(traj.q_d(i)(1) - (-2 + 6 * t + 1.5 * t * t)) < 1e-14);
        BOOST_TEST(std::abs(traj.q_dd(i)(1) - (6 + 3 * t)) < 1e-14);
        BOOST_TEST(traj.q(i)(0) == 0.0);
    }
    // Joint 1 depends on its own slice only.
    BOOST_TEST(traj.pq_pz(2).row(1).head(4).cwiseAbs().maxCoeff() == 0.0);
}

BOOST_AUTO_TEST_CASE(derivatives_match_finite_differences) {
    for (unsigned seed : {1u, 2u, 3u}) {
        Polynomial traj(1.3, 7, 3, Chebyshev, 5);
        test::check_trajectory(traj, test::random_vector(traj.varLength, seed));
    }
    Polynomial constant(1.0, 3, 2, Uniform, 0);
    test::check_trajectory(constant, test::random_vector(constant.varLength, 4));
    Eigen::VectorXd tspan(3);
    tspan << 0.1, 0.4, 0.45;
    Polynomial custom(tspan, 2, 4);
    test::check_trajectory(custom, test::random_vector(custom.varLength, 5));
}

BOOST_AUTO_TEST_SUITE_END()
