#include "KinematicsConstraints.h"
#include <boost/test/unit_test.hpp>

#include "ConstraintChecks.h"
#include "DynamicsFixtures.h"
#include "FourierCurves.h"
#include "Polynomial.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_KinematicsConstraints)

using namespace RAPTOR;

BOOST_AUTO_TEST_CASE(rotation_log_matches_angle_axis) {
    std::mt19937 rng(1);
    for (int trial = 0; trial < 50; trial++) {
        const Eigen::Vector3d axis = test::random_state(3, rng, 1.0).normalized();
        const double angle = trial < 10 ? 1e-5 * trial : 3.0 * (trial - 10) / 40.0;
        const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
        RotationLog log;
        log.compute(R, true, true);
        BOOST_TEST((log.phi - angle * axis).norm() < 1e-12);
        // Derivatives w.r.t. the entries, against central differences (entries independent).
        const auto phi_of = [&](const VecX& r) {
            RotationLog other;
            other.compute(Eigen::Map<const Eigen::Matrix3d>(r.data()), false);
            return VecX(other.phi);
        };
        const VecX r = Eigen::Map<const VecX>(R.data(), 9);
        if (angle > 1e-3) {  // finite differences of acos need room away from theta = 0
            BOOST_TEST(relative_max_error(log.jacobian, central_difference_jacobian(phi_of, r)) <
                       1e-7);
            const MatX H_fd = central_difference_jacobian(
                [&](const VecX& x) {
                    RotationLog other;
                    other.compute(Eigen::Map<const Eigen::Matrix3d>(x.data()), true);
                    return VecX(Eigen::Map<const VecX>(other.jacobian.data(), 27));
                },
                r);
            for (int k = 0; k < 3; k++) {
                MatX Hk(9, 9);
                for (int e = 0; e < 9; e++) {
                    Hk.row(e) = H_fd.row(k + 3 * e);
                }
                BOOST_TEST(relative_max_error(log.hessian[k], Hk) < 1e-6);
            }
        }
    }
}

BOOST_AUTO_TEST_CASE(derivatives_for_polynomial_and_fourier) {
    const auto model = test::kinova();
    const Eigen::Vector3d target_p(0.3, 0.2, 0.5);
    const Eigen::Matrix3d target_R = rpy_to_rotation(0.3, -0.2, 1.0);
    for (unsigned seed : {1u, 2u}) {
        std::mt19937 rng(seed);
        auto poly = std::make_shared<Polynomial>(1.0, 4, 7, Chebyshev, 3);
        KinematicsConstraints both(model, poly, "end_effector_link", {1, 3}, target_p, target_R,
                                   0.01, 0.05);
        test::check_constraint(both, test::random_state(poly->varLength, rng, 0.5), 1e-6, seed);
        auto fourier = std::make_shared<FourierCurves>(1.0, 3, 7, Uniform, 1);
        VecX z = test::random_state(fourier->varLength, rng, 0.5);
        z(fourier->varLength - 1) = 2.0;
        KinematicsConstraints rotation_only(model, fourier, "camera_link", {2}, std::nullopt,
                                            target_R);
        test::check_constraint(rotation_only, z, 1e-6, seed);
        KinematicsConstraints position_only(model, fourier, "forearm_link", {0, 2}, target_p,
                                            std::nullopt);
        test::check_constraint(position_only, z, 1e-6, seed);
    }
}

BOOST_AUTO_TEST_CASE(bounds_and_bad_input) {
    const auto model = test::kinova();
    auto traj = std::make_shared<Polynomial>(1.0, 4, 7, Chebyshev, 3);
    KinematicsConstraints c(model, traj, "end_effector_link", {3}, Eigen::Vector3d(0, 0, 1),
                            Eigen::Matrix3d::Identity(), 0.01, 0.1);
    c.compute_bounds();
    BOOST_TEST(c.g_ub(0) == 0.01);
    BOOST_TEST(c.g_lb(4) == -0.1);
    BOOST_CHECK_THROW(KinematicsConstraints(model, traj, "end_effector_link", {4},
                                            Eigen::Vector3d::Zero(), std::nullopt),
                      RaptorError);
    BOOST_CHECK_THROW(
        KinematicsConstraints(model, traj, "nowhere", {1}, Eigen::Vector3d::Zero(), std::nullopt),
        RaptorError);
    BOOST_CHECK_THROW(KinematicsConstraints(model, traj, "end_effector_link", {1}, std::nullopt,
                                            Eigen::Matrix3d::Constant(0.5)),
                      RaptorError);
}

BOOST_AUTO_TEST_SUITE_END()
