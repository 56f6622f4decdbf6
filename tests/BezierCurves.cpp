#include "BezierCurves.h"
#include <boost/test/unit_test.hpp>

#include "TrajectoryChecks.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_BezierCurves)

using namespace RAPTOR;

BOOST_AUTO_TEST_CASE(bernstein_basis_properties) {
    for (int n = 0; n <= 9; n++) {
        for (double s : {0.0, 0.13, 0.5, 0.77, 1.0}) {
            BasisVector b, b_s, b_ss;
            bernstein_basis(n, s, b, b_s, b_ss);
            BOOST_REQUIRE(b.size() == n + 1);
            // Partition of unity, so the derivatives sum to zero.
            BOOST_TEST(std::abs(b.sum() - 1.0) < 1e-14);
            BOOST_TEST(std::abs(b_s.sum()) < 1e-11);
            BOOST_TEST(std::abs(b_ss.sum()) < 1e-10);
            // Against the closed form C(n,k) s^k (1-s)^(n-k).
            for (int k = 0; k <= n; k++) {
                double binomial = 1.0;
                for (int i = 1; i <= k; i++) {
                    binomial = binomial * (n - k + i) / i;
                }
                const double exact = binomial * std::pow(s, k) * std::pow(1 - s, n - k);
                BOOST_TEST(std::abs(b(k) - exact) < 1e-14);
            }
        }
    }
}

BOOST_AUTO_TEST_CASE(curve_starts_and_ends_at_its_end_control_points) {
    BezierCurves traj(2.0, 5, 3, Uniform, 4);
    const Eigen::VectorXd z = test::random_vector(traj.varLength, 11);
    traj.compute(z);
    for (int j = 0; j < 3; j++) {
        BOOST_TEST(std::abs(traj.q(0)(j) - z(j * 5)) < 1e-15);
        BOOST_TEST(std::abs(traj.q(4)(j) - z(j * 5 + 4)) < 1e-15);
        // Velocity at the start is degree (P1 - P0) / T.
        BOOST_TEST(std::abs(traj.q_d(0)(j) - 4 * (z(j * 5 + 1) - z(j * 5)) / 2.0) < 1e-14);
    }
}

BOOST_AUTO_TEST_CASE(derivatives_match_finite_differences) {
    for (unsigned seed : {1u, 2u, 3u}) {
        BezierCurves traj(1.7, 8, 3, Chebyshev, 6);
        test::check_trajectory(traj, test::random_vector(traj.varLength, seed));
    }
    for (int degree : {0, 1, 2}) {
        BezierCurves low(1.0, 4, 2, Uniform, degree);
        test::check_trajectory(low, test::random_vector(low.varLength, 10 + degree));
    }
}

BOOST_AUTO_TEST_SUITE_END()
