#include <boost/test/unit_test.hpp>
#include "CostChecks.h"
#include "DynamicsFixtures.h"
#include "FourierCurves.h"
#include "MinimizeInitialAcceleration.h"
#include "MinimizeInitialVelocity.h"
#include "MinimizeJerk.h"
#include "MinimizePathLength.h"
#include "MinimizePower.h"
#include "MinimizeTorque.h"
#include "Polynomial.h"
#include "ProximityToReference.h"
#include "Regrid.h"
#include "TargetConfiguration.h"
#include "TargetPose.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_Costs)

using namespace RAPTOR;

namespace {

/// A Polynomial and a FourierCurves trajectory on the Gen3 with random decision vectors.
std::vector<std::pair<std::shared_ptr<Trajectories>, VecX>> trajectories(unsigned seed) {
    std::mt19937 rng(seed);
    auto poly = std::make_shared<Polynomial>(1.0, 4, 7, Chebyshev, 3);
    auto fourier = std::make_shared<FourierCurves>(1.0, 3, 7, Uniform, 1);
    VecX zf = test::random_state(fourier->varLength, rng, 0.5);
    zf(fourier->varLength - 1) = 2.0;
    return {{poly, test::random_state(poly->varLength, rng, 0.8)}, {fourier, zf}};
}

}  // namespace

BOOST_AUTO_TEST_CASE(dynamics_costs) {
    const auto model = test::kinova();
    for (unsigned seed : {1u, 2u}) {
        for (auto& [traj, z] : trajectories(seed)) {
            auto dynamics = std::make_shared<InverseDynamics>(model, traj);
            MinimizeTorque torque(dynamics);
            test::check_cost(torque, z);
            MinimizePower power(dynamics);
            test::check_cost(power, z);
        }
    }
}

BOOST_AUTO_TEST_CASE(trajectory_costs) {
    for (unsigned seed : {1u, 2u}) {
        for (auto& [traj, z] : trajectories(seed)) {
            MinimizeJerk jerk(traj);
            test::check_cost(jerk, z);
            MinimizePathLength path(traj);
            test::check_cost(path, z);
            MinimizeInitialVelocity velocity(traj);
            test::check_cost(velocity, z);
            MinimizeInitialAcceleration acceleration(traj);
            test::check_cost(acceleration, z);
            TargetConfiguration target(traj, VecX::Constant(7, 1.0), {1, traj->N - 1},
                                       VecX::LinSpaced(7, 0.5, 2.0));
            test::check_cost(target, z);
        }
    }
}

BOOST_AUTO_TEST_CASE(an_affine_trajectorys_hessian_is_kept_from_the_first_call) {
    // On a Polynomial (affine in z) TrajectorySquares keeps its Hessian from the first call that
    // asks for it: later points get the same matrix, which is still the finite-difference one.
    std::mt19937 rng(9);
    auto poly = std::make_shared<Polynomial>(1.0, 5, 7, Chebyshev, 3);
    const VecX z1 = test::random_state(poly->varLength, rng, 0.8);
    const VecX z2 = test::random_state(poly->varLength, rng, 0.8);
    MinimizeJerk jerk(poly);
    TargetConfiguration target(poly, VecX::Constant(7, 1.0), {1, poly->N - 1},
                               VecX::LinSpaced(7, 0.5, 2.0));
    for (Costs* cost : {static_cast<Costs*>(&jerk), static_cast<Costs*>(&target)}) {
        cost->compute(z1, true, true);
        const MatX first = cost->hess_f;
        BOOST_TEST(first.cwiseAbs().maxCoeff() > 0.0);
        cost->compute(z2, true, true);
        BOOST_TEST((cost->hess_f - first).cwiseAbs().maxCoeff() == 0.0);
        test::check_cost(*cost, z2);
    }
    // A user editing the residuals between calls: the kept Hessian follows the new weights.
    for (auto& residual : jerk.residuals) {
        residual.weight *= 3.0;
    }
    jerk.compute(z1, true, true);
    const MatX tripled = jerk.hess_f;
    test::check_cost(jerk, z2);
    MinimizeJerk fresh(poly);
    fresh.compute(z1, true, true);
    BOOST_TEST((tripled - 3.0 * fresh.hess_f).cwiseAbs().maxCoeff() <=
               1e-12 * fresh.hess_f.cwiseAbs().maxCoeff());
}

BOOST_AUTO_TEST_CASE(pose_cost) {
    const auto model = test::kinova();
    for (unsigned seed : {1u, 2u}) {
        for (auto& [traj, z] : trajectories(seed)) {
            TargetPose pose(model, traj, "end_effector_link", {traj->N - 1},
                            Eigen::Vector3d(0.4, 0.1, 0.3), rpy_to_rotation(0.1, 0.2, 0.3), 2.0,
                            0.5);
            test::check_cost(pose, z);
        }
    }
}

BOOST_AUTO_TEST_CASE(values_by_hand) {
    // q_j(t) = z_j0 + z_j1 t on [0, 2]: q_d = z_j1 everywhere.
    auto traj = std::make_shared<Polynomial>(2.0, 3, 2, Uniform, 1);
    VecX z(4);
    z << 1.0, 0.5, -1.0, 2.0;
    MinimizeInitialVelocity velocity(traj);
    velocity.compute(z);
    BOOST_TEST(std::abs(velocity.f - (0.25 + 4.0)) < 1e-14);
    MinimizePathLength path(traj);
    path.compute(z);  // two steps of dt = 1: |(0.5, 2)|^2 each
    BOOST_TEST(std::abs(path.f - 2 * 4.25) < 1e-14);
    TargetConfiguration target(traj, Eigen::Vector2d(2.0, 3.0), {2}, Eigen::Vector2d(1.0, 10.0));
    target.compute(z);  // q(2) = (2, 3): exactly on target
    BOOST_TEST(std::abs(target.f) < 1e-14);
    MinimizeJerk jerk(traj);
    jerk.compute(z);
    BOOST_TEST(jerk.f == 0.0);
    BOOST_CHECK_THROW(TargetConfiguration(traj, Eigen::Vector3d(1, 2, 3), {2}), RaptorError);
    BOOST_CHECK_THROW(TargetConfiguration(traj, Eigen::Vector2d(1, 2), {3}), RaptorError);
}

BOOST_AUTO_TEST_CASE(proximity_to_a_reference) {
    // f = sum_k w_k (z_k - r_k)^2 with some weights zero (free entries, like TimeScaled's T).
    std::mt19937 rng(17);
    const int n = 23;
    const VecX reference = test::random_state(n, rng, 1.0);
    VecX weights = test::random_state(n, rng, 1.0).cwiseAbs();
    weights(3) = weights(n - 1) = 0.0;
    ProximityToReference cost(reference, weights);
    for (int trial = 0; trial < 3; trial++) {
        test::check_cost(cost, test::random_state(n, rng, 2.0));
    }
    cost.compute(reference, true, true);
    BOOST_TEST(cost.f == 0.0);
    BOOST_TEST(cost.grad_f.cwiseAbs().maxCoeff() == 0.0);
    VecX z = reference;
    z(0) += 2.0;
    z(3) += 5.0;  // a free entry: no cost
    cost.compute(z, true, true);
    BOOST_TEST(std::abs(cost.f - 4.0 * weights(0)) < 1e-14);
    BOOST_TEST(cost.grad_f(3) == 0.0);
    BOOST_TEST(std::abs(cost.grad_f(0) - 4.0 * weights(0)) < 1e-14);
    // The Hessian is diag(2 w), nothing off the diagonal (hess_f is zeroed before each call).
    BOOST_TEST((cost.hess_f - MatX(2.0 * weights.asDiagonal())).cwiseAbs().maxCoeff() == 0.0);
    // On another grid: the same function of z.
    Regrid regrid(make_time_grid(1.0, 9, Uniform));
    const std::shared_ptr<Costs> moved = cost.on_grid(regrid);
    BOOST_REQUIRE(moved != nullptr);
    moved->compute(z, false);
    BOOST_TEST(moved->f == cost.f);
    // Bad input names the entry or the sizes.
    auto message = [](const std::function<void()>& make) {
        try {
            make();
        } catch (const RaptorError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    BOOST_TEST(message([&] {
                   ProximityToReference(reference, VecX::Ones(n - 1));
               }).find("weights dim 22") != std::string::npos);
    VecX negative = weights;
    negative(5) = -1.0;
    BOOST_TEST(message([&] { ProximityToReference(reference, negative); }).find("entry 5") !=
               std::string::npos);
    VecX not_finite = reference;
    not_finite(7) = NAN;
    BOOST_TEST(message([&] { ProximityToReference(not_finite, weights); }).find("entry 7") !=
               std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()
