#include "Plain.h"
#include <boost/test/unit_test.hpp>

#include "TrajectoryChecks.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_Plain)

using namespace RAPTOR;

BOOST_AUTO_TEST_CASE(z_is_the_configuration) {
    Plain traj(7);
    BOOST_TEST(traj.N == 1);
    BOOST_TEST(traj.varLength == 7);
    const Eigen::VectorXd z = test::random_vector(7, 1, -3, 3);
    traj.compute(z);
    BOOST_TEST((traj.q(0) - z).cwiseAbs().maxCoeff() == 0.0);
    BOOST_TEST(traj.q_d(0).cwiseAbs().maxCoeff() == 0.0);
    BOOST_TEST(traj.q_dd(0).cwiseAbs().maxCoeff() == 0.0);
    BOOST_TEST((traj.pq_pz(0) - Eigen::MatrixXd::Identity(7, 7)).cwiseAbs().maxCoeff() == 0.0);
    BOOST_TEST(traj.pq_d_pz(0).cwiseAbs().maxCoeff() == 0.0);
    test::check_trajectory(traj, z);
    BOOST_CHECK_THROW(Plain(0), RaptorError);
}

BOOST_AUTO_TEST_SUITE_END()
