#include "TrajectoryTerminalConstraints.h"
#include <boost/test/unit_test.hpp>

#include "ConstraintChecks.h"
#include "FourierCurves.h"
#include "LinearConstraints.h"
#include "Polynomial.h"
#include "TrajectoryChecks.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_TrajectoryTerminalConstraints)

using namespace RAPTOR;

BOOST_AUTO_TEST_CASE(terminal_state_rows) {
    auto traj = std::make_shared<Polynomial>(2.0, 5, 2, Uniform, 5);
    TrajectoryTerminalConstraints c(traj, Eigen::Vector2d(1, 2), Eigen::Vector2d(0, 0),
                                    Eigen::Vector2d(0, 0));
    BOOST_TEST(c.m == 6);
    const Eigen::VectorXd z = test::random_vector(traj->varLength, 1);
    c.compute(z);
    BOOST_TEST(c.g(1) == traj->q(4)(1));
    BOOST_TEST(c.g(2) == traj->q_d(4)(0));
    c.compute_bounds();
    BOOST_TEST(c.g_lb(1) == 2.0);
    BOOST_TEST(c.g_ub(1) == 2.0);
    BOOST_TEST(c.row_description(5) == "final acceleration of joint 1");
    test::check_constraint(c, z);
    TrajectoryTerminalConstraints position_and_acceleration(
        traj, Eigen::Vector2d(1, 2), Eigen::VectorXd(), Eigen::Vector2d(3, 4));
    position_and_acceleration.compute(z);
    BOOST_TEST(position_and_acceleration.g(3) == traj->q_dd(4)(1));
    BOOST_CHECK_THROW(TrajectoryTerminalConstraints(traj, Eigen::Vector3d(1, 2, 3)), RaptorError);
}

BOOST_AUTO_TEST_CASE(initial_state_rows) {
    auto traj = std::make_shared<Polynomial>(2.0, 5, 2, Uniform, 5);
    TrajectoryInitialConstraints c(traj, Eigen::Vector2d(1, 2), Eigen::Vector2d(0.5, 0));
    const Eigen::VectorXd z = test::random_vector(traj->varLength, 4);
    c.compute(z);
    BOOST_TEST(c.g(0) == z(0));  // q_0(0) is the constant coefficient
    BOOST_TEST(c.g(2) == z(1));  // q_d_0(0) is the linear one
    BOOST_TEST(c.row_description(3) == "initial velocity of joint 1");
    test::check_constraint(c, z);
}

BOOST_AUTO_TEST_CASE(terminal_on_fourier) {
    auto traj = std::make_shared<FourierCurves>(1.0, 4, 2, Uniform, 2);
    Eigen::VectorXd z = test::random_vector(traj->varLength, 2);
    z(traj->varLength - 1) = 2.5;
    TrajectoryTerminalConstraints c(traj, Eigen::Vector2d(1, 2), Eigen::Vector2d(0, 0));
    test::check_constraint(c, z);
}

BOOST_AUTO_TEST_CASE(linear_constraints) {
    Eigen::MatrixXd A(2, 4);
    A << 1, 0, 2, 0, 0, 0, 0, -1;
    LinearConstraints c(A, Eigen::Vector2d(-1, -2), Eigen::Vector2d(1, 2));
    BOOST_TEST(c.jacobian_pattern.size() == 3u);
    const Eigen::VectorXd z = test::random_vector(4, 3);
    test::check_constraint(c, z);
    c.compute(z);
    BOOST_TEST(std::abs(c.g(0) - (z(0) + 2 * z(2))) < 1e-15);
    BOOST_CHECK_THROW(LinearConstraints(A, Eigen::Vector3d::Zero(), Eigen::Vector2d::Zero()),
                      RaptorError);
    LinearConstraints crossed(A, Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 0));
    try {
        crossed.compute_bounds();
        BOOST_FAIL("no exception");
    } catch (const RaptorError& e) {
        BOOST_TEST(std::string(e.what()) ==
                   "LinearConstraints: row 0 (row 0) has lower bound 1 above upper bound 0");
    }
    LinearConstraints nan_bound(A, Eigen::Vector2d(std::nan(""), 0), Eigen::Vector2d(0, 0));
    BOOST_CHECK_THROW(nan_bound.compute_bounds(), RaptorError);
}

BOOST_AUTO_TEST_SUITE_END()
