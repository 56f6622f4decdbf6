#include "LogCholesky.h"

#include <boost/test/unit_test.hpp>
#include <random>

#include "FiniteDifference.h"
#include "PayloadIdentification.h"
#include "Regressor.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_LogCholesky)

using namespace RAPTOR;

BOOST_AUTO_TEST_CASE(round_trip_and_consistency) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 20; trial++) {
        VecX theta(10);
        for (int k = 0; k < 10; k++) {
            theta(k) = u(rng);
        }
        const VecX pi = log_cholesky_to_parameters(theta);
        BOOST_TEST(pseudo_inertia_min_eigenvalue(pi) > 0.0);  // every theta is a body
        const RigidBodyInertia body = inertia_from_parameters(pi);
        const Eigen::Vector3d moments =
            Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(body.inertia_com).eigenvalues();
        BOOST_TEST(moments(0) + moments(1) >= moments(2) * (1 - 1e-12));  // triangle inequality
        BOOST_TEST((parameters_to_log_cholesky(pi) - theta).cwiseAbs().maxCoeff() < 1e-10);
    }
    // A body whose moments break the triangle inequality is refused.
    RigidBodyInertia bad;
    bad.mass = 1.0;
    bad.inertia_com = Eigen::Vector3d(0.01, 0.01, 0.05).asDiagonal();
    BOOST_CHECK_EXCEPTION(
        parameters_to_log_cholesky(body_parameters(bad)), RaptorError, [](const RaptorError& e) {
            return std::string(e.what()).find("not physically consistent") != std::string::npos;
        });
}

BOOST_AUTO_TEST_CASE(jacobian_and_hessians_match_finite_differences) {
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 3; trial++) {
        VecX theta(10);
        for (int k = 0; k < 10; k++) {
            theta(k) = u(rng);
        }
        MatX J;
        std::vector<MatX> H;
        log_cholesky_to_parameters(theta, &J, &H);
        const MatX fd = central_difference_jacobian(
            [](const VecX& x) { return log_cholesky_to_parameters(x); }, theta);
        BOOST_TEST(relative_max_error(J, fd) < 1e-8);
        for (int k = 0; k < 10; k++) {
            const MatX fd_h = central_difference_jacobian(
                [k](const VecX& x) {
                    MatX Jx;
                    log_cholesky_to_parameters(x, &Jx);
                    return VecX(Jx.row(k).transpose());
                },
                theta);
            BOOST_TEST(relative_max_error(H[k], fd_h) < 1e-8, "pi_" << k);
        }
    }
}

BOOST_AUTO_TEST_CASE(least_squares_cost_derivatives) {
    // f = 1/2 |C u - r|^2 through the map, with 3 linear unknowns after the 10.
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    MatX C(40, 13);
    VecX r(40), z(13);
    for (int i = 0; i < C.size(); i++) {
        C.data()[i] = u(rng);
    }
    for (int i = 0; i < 40; i++) {
        r(i) = u(rng);
    }
    for (int i = 0; i < 13; i++) {
        z(i) = 0.5 * u(rng);
    }
    LogCholeskyLeastSquares cost(C, r);
    cost.compute(z, true, true);
    VecX w = z;
    w.head<10>() = log_cholesky_to_parameters(z.head<10>());
    BOOST_TEST(std::abs(cost.f - 0.5 * (C * w - r).squaredNorm()) < 1e-10);
    const VecX grad = cost.grad_f;
    const MatX hess = cost.hess_f;
    const MatX fd_g = central_difference_jacobian(
        [&](const VecX& x) {
            cost.compute(x, false);
            return VecX::Constant(1, cost.f);
        },
        z);
    BOOST_TEST(relative_max_error(grad.transpose(), fd_g) < 1e-7);
    const MatX fd_h = central_difference_jacobian(
        [&](const VecX& x) {
            cost.compute(x, true);
            return VecX(cost.grad_f);
        },
        z);
    BOOST_TEST(relative_max_error(hess, fd_h) < 1e-7);
}

BOOST_AUTO_TEST_SUITE_END()
