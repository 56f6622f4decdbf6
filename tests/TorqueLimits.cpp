#include "TorqueLimits.h"
#include <boost/test/unit_test.hpp>

#include "ConstraintChecks.h"
#include "DynamicsFixtures.h"
#include "FourierCurves.h"
#include "Polynomial.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_TorqueLimits)

using namespace RAPTOR;

BOOST_AUTO_TEST_CASE(derivatives_for_polynomial_and_fourier) {
    const auto model = test::kinova();
    const VecX limit = VecX::Constant(7, 50.0);
    for (unsigned seed : {1u, 2u}) {
        std::mt19937 rng(seed);
        auto poly = std::make_shared<Polynomial>(1.0, 3, 7, Chebyshev, 3);
        TorqueLimits on_poly(std::make_shared<InverseDynamics>(model, poly), limit);
        test::check_constraint(on_poly, test::random_state(poly->varLength, rng, 1.0), 1e-6, seed);
        auto fourier = std::make_shared<FourierCurves>(1.0, 2, 7, Uniform, 1);
        VecX z = test::random_state(fourier->varLength, rng, 0.5);
        z(fourier->varLength - 1) = 2.0;
        TorqueLimits on_fourier(std::make_shared<InverseDynamics>(model, fourier), limit);
        test::check_constraint(on_fourier, z, 1e-6, seed);
    }
}

BOOST_AUTO_TEST_CASE(tree_pattern_follows_the_branches) {
    // On the tree robot, the branch joint's torque does not depend on the other branch.
    const auto model = test::tree_robot();
    auto traj = std::make_shared<Polynomial>(1.0, 3, 3, Uniform, 2);
    TorqueLimits limits(std::make_shared<InverseDynamics>(model, traj), VecX::Constant(3, 10.0));
    BOOST_TEST(model->coupled_dofs(0) == std::vector<int>{0});
    BOOST_TEST((model->coupled_dofs(1) == std::vector<int>{1, 2}));
    std::mt19937 rng(3);
    test::check_constraint(limits, test::random_state(traj->varLength, rng, 1.0));
    BOOST_TEST(limits.row_description(4) == "torque of tilted at time instance 1 (t = 0.5)");
}

BOOST_AUTO_TEST_CASE(deprecated_torque_support_is_coupled_dofs) {
    // 0.1's name, kept as a deprecated alias until 0.3 (CHANGELOG.md).
    const auto model = test::tree_robot();
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
    for (int j = 0; j < model->nv(); j++) {
        BOOST_TEST(torque_support(*model, j) == model->coupled_dofs(j));
    }
#pragma GCC diagnostic pop
}

BOOST_AUTO_TEST_SUITE_END()
