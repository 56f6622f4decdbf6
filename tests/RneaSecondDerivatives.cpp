#include "RneaSecondDerivatives.h"

#include <boost/test/unit_test.hpp>

#include "DynamicsFixtures.h"
#include "FiniteDifference.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_RneaSecondDerivatives)

using namespace RAPTOR;

namespace {

/// Column-stacked dtau/dq, dtau/dv, dtau/da: the finite differences of this give every
/// second-order block.
VecX stacked_first_derivatives(RneaDerivatives& solver, const VecX& q, const VecX& v,
                               const VecX& a) {
    solver.compute(q, v, a);
    const int n = static_cast<int>(q.size());
    VecX out(3 * n * n);
    out << Eigen::Map<const VecX>(solver.dtau_dq.data(), n * n),
        Eigen::Map<const VecX>(solver.dtau_dv.data(), n * n),
        Eigen::Map<const VecX>(solver.dtau_da.data(), n * n);
    return out;
}

void check_second_derivatives(std::shared_ptr<const Model> model, unsigned seed) {
    std::mt19937 rng(seed);
    const int n = model->nv();
    const VecX q = test::random_state(n, rng, 2.0), v = test::random_state(n, rng, 2.0),
               a = test::random_state(n, rng, 3.0), lambda = test::random_state(n, rng, 1.0);
    RneaSecondDerivatives solver(model);
    solver.compute(q, v, a);
    const auto tensors =
        std::make_tuple(solver.d2tau_dq2, solver.d2tau_dqdv, solver.d2tau_dv2, solver.d2tau_dqda);

    RneaDerivatives first(model);
    // d/dq of column-stacked dtau/dq: entry (j + n*m, k) = d2 tau_j / dq_m dq_k.
    const MatX fd_q = central_difference_jacobian(
        [&](const VecX& x) { return stacked_first_derivatives(first, x, v, a); }, q);
    const MatX fd_v = central_difference_jacobian(
        [&](const VecX& x) { return stacked_first_derivatives(first, q, x, a); }, v);
    const MatX fd_a = central_difference_jacobian(
        [&](const VecX& x) { return stacked_first_derivatives(first, q, v, x); }, a);
    double err_qq = 0, err_qv = 0, err_vq = 0, err_vv = 0, err_qa = 0, zero_blocks = 0, scale = 1;
    for (int j = 0; j < n; j++) {
        for (int k = 0; k < n; k++) {
            for (int m = 0; m < n; m++) {
                const int row_q = j + n * m, row_v = n * n + j + n * m,
                          row_a = 2 * n * n + j + n * m;
                scale = std::max(scale, std::abs(fd_q(row_q, k)));
                err_qq = std::max(err_qq, std::abs(std::get<0>(tensors)[j](k, m) - fd_q(row_q, k)));
                // d/dq_k of dtau_j/dv_m, and d/dv_m of dtau_j/dq_k: both are d2tau_dqdv(k, m).
                err_qv = std::max(err_qv, std::abs(std::get<1>(tensors)[j](k, m) - fd_q(row_v, k)));
                err_vq =
                    std::max(err_vq, std::abs(std::get<1>(tensors)[j](k, m) - fd_v(j + n * k, m)));
                err_vv = std::max(err_vv, std::abs(std::get<2>(tensors)[j](k, m) - fd_v(row_v, k)));
                err_qa = std::max(err_qa, std::abs(std::get<3>(tensors)[j](k, m) - fd_q(row_a, k)));
                // Blocks that must vanish: d2/dv da, d2/da2.
                zero_blocks = std::max({zero_blocks, std::abs(fd_v(row_a, k)),
                                        std::abs(fd_a(row_a, k)), std::abs(fd_a(row_v, k))});
            }
        }
    }
    BOOST_TEST_MESSAGE(model->name()
                       << ": qq " << err_qq / scale << ", qv " << err_qv / scale << ", vq "
                       << err_vq / scale << ", vv " << err_vv / scale << ", qa " << err_qa / scale
                       << ", zero blocks " << zero_blocks);
    for (double err : {err_qq, err_qv, err_vq, err_vv, err_qa}) {
        BOOST_TEST(err / scale < 1e-7);
    }
    BOOST_TEST(zero_blocks < 1e-6);

    // The weighted Hessian is the contraction of the tensors with lambda.
    solver.compute_weighted(q, v, a, lambda);
    MatX qq = MatX::Zero(n, n), qv = qq, vv = qq, qa = qq;
    for (int j = 0; j < n; j++) {
        qq += lambda(j) * std::get<0>(tensors)[j];
        qv += lambda(j) * std::get<1>(tensors)[j];
        vv += lambda(j) * std::get<2>(tensors)[j];
        qa += lambda(j) * std::get<3>(tensors)[j];
    }
    BOOST_TEST(relative_max_error(solver.H_qq, qq) < 1e-12);
    BOOST_TEST(relative_max_error(solver.H_qv, qv) < 1e-12);
    BOOST_TEST(relative_max_error(solver.H_vv, vv) < 1e-12);
    BOOST_TEST(relative_max_error(solver.H_qa, qa) < 1e-12);
    BOOST_TEST((solver.H_qq - solver.H_qq.transpose()).cwiseAbs().maxCoeff() < 1e-12);
    // compute_weighted's own torque and gradient of lambda^T tau.
    first.compute(q, v, a);
    BOOST_TEST(relative_max_error(solver.tau, first.tau) < 1e-13);
    BOOST_TEST(relative_max_error(solver.grad_q, VecX(first.dtau_dq.transpose() * lambda)) < 1e-12);
    BOOST_TEST(relative_max_error(solver.grad_v, VecX(first.dtau_dv.transpose() * lambda)) < 1e-12);
    BOOST_TEST(relative_max_error(solver.grad_a, VecX(first.dtau_da.transpose() * lambda)) < 1e-12);
}

}  // namespace

BOOST_AUTO_TEST_CASE(second_derivatives_match_finite_differences) {
    for (unsigned seed : {1u, 2u, 3u}) {
        check_second_derivatives(test::kinova(), seed);
        check_second_derivatives(test::tree_robot(), seed);
        check_second_derivatives(test::mimic_tree(seed), seed);
        check_second_derivatives(std::make_shared<const Model>(
                                     test::kinova()->with_armature(VecX::LinSpaced(7, 0.1, 0.7))),
                                 seed);
        check_second_derivatives(test::load(test::write_urdf(
                                     "rnea_second_chain", test::random_chain_urdf(seed, 5, true))),
                                 seed);
    }
}

BOOST_AUTO_TEST_CASE(wrong_sizes_raise) {
    RneaSecondDerivatives solver(test::kinova());
    const VecX ok = VecX::Zero(7), bad = VecX::Zero(6);
    BOOST_CHECK_THROW(solver.compute(bad, ok, ok), RaptorError);
    BOOST_CHECK_THROW(solver.compute_weighted(ok, ok, ok, bad), RaptorError);
    try {
        solver.compute(ok, ok, bad);
    } catch (const RaptorError& e) {
        BOOST_TEST(std::string(e.what()) ==
                   "RneaSecondDerivatives::compute: a has size 6, expected 7");
    }
}

BOOST_AUTO_TEST_SUITE_END()
