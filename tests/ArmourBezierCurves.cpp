#define BOOST_TEST_MODULE ArmourBezierCurves
#include "ArmourBezierCurves.h"

#include "TrajectoryChecks.h"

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
