#include <boost/test/unit_test.hpp>
#include "AccelerationLimits.h"
#include "ConstraintChecks.h"
#include "FourierCurves.h"
#include "JointLimits.h"
#include "Polynomial.h"
#include "TrajectoryChecks.h"
#include "VelocityLimits.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_TrajectoryLimits)

using namespace RAPTOR;

namespace {
const double inf = std::numeric_limits<double>::infinity();
}

BOOST_AUTO_TEST_CASE(rows_skip_unbounded_joints) {
    auto traj = std::make_shared<Polynomial>(1.0, 5, 3, Uniform, 3);
    const Eigen::Vector3d lower(-inf, -1.0, -2.0), upper(inf, 1.0, inf);
    JointLimits limits(traj, lower, upper, {"a", "b", "c"});
    BOOST_TEST(limits.m == 10);  // joints b and c at 5 instances
    limits.compute_bounds();
    BOOST_TEST(limits.g_lb(1) == -2.0);
    BOOST_TEST(std::isinf(limits.g_ub(1)));
    BOOST_TEST(limits.row_description(3) == "position of c at time instance 1 (t = 0.25)");
}

BOOST_AUTO_TEST_CASE(derivatives_for_polynomial_and_fourier) {
    const Eigen::Vector3d lower(-1, -2, -3), upper(1, 2, 3);
    for (unsigned seed : {1u, 2u}) {
        auto poly = std::make_shared<Polynomial>(1.0, 4, 3, Chebyshev, 4);
        const Eigen::VectorXd zp = test::random_vector(poly->varLength, seed);
        auto fourier = std::make_shared<FourierCurves>(1.0, 4, 3, Uniform, 2);
        Eigen::VectorXd zf = test::random_vector(fourier->varLength, seed);
        zf(fourier->varLength - 1) = 1.7;
        for (auto [traj, z] : {std::make_pair(std::shared_ptr<Trajectories>(poly), zp),
                               std::make_pair(std::shared_ptr<Trajectories>(fourier), zf)}) {
            JointLimits q(traj, lower, upper);
            VelocityLimits v(traj, lower, upper);
            AccelerationLimits a(traj, lower, upper);
            test::check_constraint(q, z);
            test::check_constraint(v, z);
            test::check_constraint(a, z);
        }
    }
}

BOOST_AUTO_TEST_CASE(bad_bounds_raise) {
    auto traj = std::make_shared<Polynomial>(1.0, 5, 3, Uniform, 3);
    BOOST_CHECK_THROW(JointLimits(traj, Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 1)),
                      RaptorError);
    BOOST_CHECK_THROW(JointLimits(traj, Eigen::Vector2d(0, 0), Eigen::Vector3d(0, 1, 1)),
                      RaptorError);
    BOOST_CHECK_THROW(
        VelocityLimits(traj, Eigen::Vector3d(std::nan(""), 0, 0), Eigen::Vector3d(1, 1, 1)),
        RaptorError);
    try {
        AccelerationLimits(traj, Eigen::Vector3d(0, 2, 0), Eigen::Vector3d(1, 1, 1));
    } catch (const RaptorError& e) {
        BOOST_TEST(std::string(e.what()) ==
                   "AccelerationLimits: joint 1 has lower bound 2 above upper bound 1");
    }
}

BOOST_AUTO_TEST_SUITE_END()
