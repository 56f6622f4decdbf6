#include "ExcitationCost.h"

#include <boost/test/unit_test.hpp>

#include "DynamicsFixtures.h"
#include "FiniteDifference.h"
#include "FourierCurves.h"
#include "SystemIdentificationFixtures.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_ExcitationCost)

using namespace RAPTOR;

namespace {

double value(ExcitationCost& cost, const VecX& z) {
    cost.compute(z, false, false);
    return cost.f;
}

/// Gradient against central differences of f, Hessian against central differences of the
/// gradient (step hessian_step: small enough that no instance's velocity changes sign, which
/// flips the Coulomb column, large enough for rounding to stay under the tolerance).
void check_derivatives(ExcitationCost& cost, const VecX& z, bool hessian, double tolerance,
                       double hessian_step = 1e-5) {
    cost.compute(z, true, hessian);
    const VecX grad = cost.grad_f;
    const MatX hess = cost.hess_f;
    const MatX fd_grad = central_difference_jacobian(
        [&](const VecX& x) { return VecX::Constant(1, value(cost, x)); }, z, 1e-6);
    const double grad_error = relative_max_error(grad.transpose(), fd_grad);
    BOOST_TEST_MESSAGE(cost.traj->name() << ": gradient error " << grad_error);
    BOOST_TEST(grad_error < tolerance);
    if (hessian) {
        const MatX fd_hess = central_difference_jacobian(
            [&](const VecX& x) {
                cost.compute(x, true, false);
                return VecX(cost.grad_f);
            },
            z, hessian_step);
        const double hess_error = relative_max_error(hess, fd_hess);
        Eigen::Index r, col;
        (hess - fd_hess).cwiseAbs().maxCoeff(&r, &col);
        BOOST_TEST_MESSAGE(cost.traj->name()
                           << ": Hessian error " << hess_error << " at (" << r << ", " << col
                           << "): " << hess(r, col) << " vs " << fd_hess(r, col) << ", max "
                           << hess.cwiseAbs().maxCoeff());
        BOOST_TEST(hess_error < tolerance);
        BOOST_TEST((hess - hess.transpose()).cwiseAbs().maxCoeff() <
                   1e-12 * hess.cwiseAbs().maxCoeff());
    }
}

}  // namespace

BOOST_AUTO_TEST_CASE(log_determinant_derivatives_on_the_gen3) {
    const auto base = std::make_shared<const BaseParameters>(test::kinova(), 200, 1, 1e-5);
    const double T = 10.0;
    auto traj = std::make_shared<FixedFrequencyFourierCurves>(T, 16, 7, Uniform, 2, 2 * M_PI / T);
    ExcitationCost cost(traj, base);
    for (unsigned seed : {1u, 2u}) {
        check_derivatives(cost, test::excitation_coefficients(seed, 7, 2), true, 1e-6);
    }
}

BOOST_AUTO_TEST_CASE(log_determinant_derivatives_with_frequency_in_z_and_mimic_joints) {
    // FourierCurves carries w in z: its Hessians are not zero. The 8-DOF mimic Panda.
    const auto model =
        test::load(std::string(RAPTOR_ROBOTS_DIR) + "/franka-panda/panda_mimic.urdf");
    const auto base = std::make_shared<const BaseParameters>(model, 200, 1, 1e-5);
    auto traj = std::make_shared<FourierCurves>(6.0, 14, 8, Uniform, 2);
    ExcitationCost cost(traj, base);
    VecX z(traj->varLength);
    z.head(traj->varLength - 1) = test::excitation_coefficients(4, 8, 2);
    z(traj->varLength - 1) = 2 * M_PI / 6.0;
    check_derivatives(cost, z, true, 1e-6, 6e-6);
}

BOOST_AUTO_TEST_CASE(log_condition_gradient_and_values) {
    const auto base = std::make_shared<const BaseParameters>(test::kinova(), 200, 1, 1e-5);
    const double T = 10.0;
    auto traj = std::make_shared<FixedFrequencyFourierCurves>(T, 16, 7, Uniform, 2, 2 * M_PI / T);
    ExcitationCost cost(traj, base, ExcitationCriterion::LogCondition, 0.0);  // sign(v)
    const VecX z = test::excitation_coefficients(5, 7, 2);
    check_derivatives(cost, z, false, 1e-6);
    BOOST_TEST(std::abs(std::exp(cost.f) - cost.condition_number) < 1e-9 * cost.condition_number);
    // Against an SVD of the base regressor stacked here.
    Regressor regressor(base->model);
    MatX W(16 * 7, base->num_base());
    for (int i = 0; i < 16; i++) {
        regressor.compute(traj->q(i), traj->q_d(i), traj->q_dd(i));
        W.middleRows(7 * i, 7) = base->base_regressor(regressor.Y);
    }
    const VecX s = Eigen::JacobiSVD<MatX>(W).singularValues();
    BOOST_TEST(std::abs(cost.condition_number - s(0) / s(s.size() - 1)) <
               1e-8 * cost.condition_number);
    BOOST_CHECK_THROW(cost.compute(z, true, true), RaptorError);
}

BOOST_AUTO_TEST_CASE(refusals) {
    const auto base = std::make_shared<const BaseParameters>(test::kinova(), 200, 1, 1e-5);
    auto few = std::make_shared<FixedFrequencyFourierCurves>(1.0, 4, 7, Uniform, 2, 1.0);
    BOOST_CHECK_THROW(ExcitationCost(few, base), RaptorError);  // 28 rows < 72 parameters
    auto wrong = std::make_shared<FixedFrequencyFourierCurves>(1.0, 40, 6, Uniform, 2, 1.0);
    BOOST_CHECK_THROW(ExcitationCost(wrong, base), RaptorError);
}

BOOST_AUTO_TEST_SUITE_END()
