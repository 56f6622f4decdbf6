#define BOOST_TEST_MODULE Plain
#include "Plain.h"

#include "TrajectoryChecks.h"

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
