#include "FourierCurves.h"
#include <boost/test/unit_test.hpp>

#include "TrajectoryChecks.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_FourierCurves)

using namespace RAPTOR;

namespace {
Eigen::VectorXd fourier_z(int varLength, unsigned seed, double w) {
    Eigen::VectorXd z = test::random_vector(varLength, seed);
    z(varLength - 1) = w;
    return z;
}
}  // namespace

BOOST_AUTO_TEST_CASE(values_follow_the_layout) {
    // One joint, two harmonics: q_d = a1 cos(wt) + b1 sin(wt) + a2 cos(2wt) + b2 sin(2wt).
    FourierCurves traj(2.0, 6, 1, Uniform, 2);
    BOOST_TEST(traj.varLength == 6);
    Eigen::VectorXd z(6);
    const double a1 = 0.3, b1 = -0.2, a2 = 0.1, b2 = 0.4, c = 0.7, w = 1.9;
    z << a1, b1, a2, b2, c, w;
    traj.compute(z);
    for (int i = 0; i < traj.N; i++) {
        const double t = traj.tspan(i);
        const double q = c + a1 / w * std::sin(w * t) - b1 / w * std::cos(w * t) +
                         a2 / (2 * w) * std::sin(2 * w * t) - b2 / (2 * w) * std::cos(2 * w * t);
        const double q_d = a1 * std::cos(w * t) + b1 * std::sin(w * t) + a2 * std::cos(2 * w * t) +
                           b2 * std::sin(2 * w * t);
        BOOST_TEST(std::abs(traj.q(i)(0) - q) < 1e-14);
        BOOST_TEST(std::abs(traj.q_d(i)(0) - q_d) < 1e-14);
    }
}

BOOST_AUTO_TEST_CASE(derivatives_match_finite_differences) {
    for (unsigned seed : {1u, 2u, 3u}) {
        FourierCurves traj(1.0, 6, 3, Chebyshev, 3);
        test::check_trajectory(traj, fourier_z(traj.varLength, seed, 1.5 + 0.5 * seed));
    }
    // The Hessians really are not zero: w couples with every coefficient.
    FourierCurves traj(1.0, 4, 2, Uniform, 2);
    traj.compute(fourier_z(traj.varLength, 9, 2.0), true, true);
    BOOST_TEST(traj.pq_pz_pz(1, 2).cwiseAbs().maxCoeff() > 1e-3);
    BOOST_TEST(!traj.hessian_is_zero());
}

BOOST_AUTO_TEST_CASE(fixed_frequency_is_linear) {
    for (unsigned seed : {1u, 2u}) {
        FixedFrequencyFourierCurves traj(1.0, 6, 3, Uniform, 3, 2.5);
        BOOST_TEST(traj.varLength == 3 * 7);
        test::check_trajectory(traj, test::random_vector(traj.varLength, seed));
    }
    // Same curve as FourierCurves with that w in z.
    FixedFrequencyFourierCurves fixed(1.0, 5, 2, Uniform, 2, 2.5);
    FourierCurves free(1.0, 5, 2, Uniform, 2);
    const Eigen::VectorXd z = test::random_vector(fixed.varLength, 4);
    Eigen::VectorXd z_free(free.varLength);
    z_free << z, 2.5;
    fixed.compute(z);
    free.compute(z_free);
    for (int i = 0; i < 5; i++) {
        BOOST_TEST((fixed.q(i) - free.q(i)).cwiseAbs().maxCoeff() < 1e-15);
        BOOST_TEST((fixed.q_dd(i) - free.q_dd(i)).cwiseAbs().maxCoeff() < 1e-15);
    }
}

BOOST_AUTO_TEST_CASE(bad_input_raises) {
    BOOST_CHECK_THROW(FourierCurves(1.0, 5, 2, Uniform, 0), RaptorError);
    BOOST_CHECK_THROW(FixedFrequencyFourierCurves(1.0, 5, 2, Uniform, 2, 0.0), RaptorError);
    FourierCurves traj(1.0, 5, 2, Uniform, 2);
    try {
        traj.compute(Eigen::VectorXd::Zero(traj.varLength));
        BOOST_FAIL("no exception for w = 0");
    } catch (const RaptorError& e) {
        BOOST_TEST(std::string(e.what()).find("z(10) = w = 0") != std::string::npos);
    }
}

BOOST_AUTO_TEST_SUITE_END()
