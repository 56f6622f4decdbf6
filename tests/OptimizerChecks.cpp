// The body of OptimizerChecks.h's check, compiled once for every test (tests/CMakeLists.txt:
// raptor_test_checks), not in each test file that uses it.
#include "OptimizerChecks.h"

namespace RAPTOR {
namespace test {

void check_assembled_derivatives(Optimizer& nlp, const VecX& z, unsigned seed) {
    Index n, m, nnz_jac, nnz_h;
    Ipopt::TNLP::IndexStyleEnum style;
    BOOST_REQUIRE(nlp.get_nlp_info(n, m, nnz_jac, nnz_h, style));
    std::vector<double> xl(n), xu(n), gl(m), gu(m);
    BOOST_REQUIRE(nlp.get_bounds_info(n, xl.data(), xu.data(), m, gl.data(), gu.data()));
    std::vector<Index> jr(nnz_jac), jc(nnz_jac), hr(nnz_h), hc(nnz_h);
    BOOST_REQUIRE(nlp.eval_jac_g(n, nullptr, false, m, nnz_jac, jr.data(), jc.data(), nullptr));
    BOOST_REQUIRE(nlp.eval_h(n, nullptr, false, 1.0, m, nullptr, false, nnz_h, hr.data(), hc.data(),
                             nullptr));
    const auto g_of = [&](const VecX& x) {
        VecX g(m);
        BOOST_REQUIRE(nlp.eval_g(n, x.data(), true, m, g.data()));
        return g;
    };
    std::vector<double> values(nnz_jac);
    BOOST_REQUIRE(nlp.eval_jac_g(n, z.data(), true, m, nnz_jac, nullptr, nullptr, values.data()));
    MatX J = MatX::Zero(m, n);
    std::set<std::pair<int, int>> structure;
    for (Index e = 0; e < nnz_jac; e++) {
        J(jr[e], jc[e]) += values[e];
        structure.insert({jr[e], jc[e]});
    }
    BOOST_TEST(structure.size() == static_cast<size_t>(nnz_jac));  // no repeated entries
    const MatX J_fd = central_difference_jacobian(g_of, z);
    BOOST_TEST(relative_max_error(J, J_fd) < 1e-6);
    int outside = 0;
    for (int r = 0; r < m; r++) {
        for (int c = 0; c < n; c++) {
            outside += std::abs(J_fd(r, c)) > 1e-8 && structure.count({r, c}) == 0;
        }
    }
    BOOST_TEST(outside == 0);

    std::mt19937 rng(seed);
    const VecX lambda = test::random_state(m, rng, 1.0);
    const double obj_factor = 0.7;
    const auto lagrangian_gradient = [&](const VecX& x) {
        VecX grad(n), jac(nnz_jac);
        BOOST_REQUIRE(nlp.eval_grad_f(n, x.data(), true, grad.data()));
        BOOST_REQUIRE(nlp.eval_jac_g(n, x.data(), false, m, nnz_jac, nullptr, nullptr, jac.data()));
        VecX out = obj_factor * grad;
        for (Index e = 0; e < nnz_jac; e++) {
            out(jc[e]) += lambda(jr[e]) * jac(e);
        }
        return out;
    };
    std::vector<double> h(nnz_h);
    BOOST_REQUIRE(nlp.eval_h(n, z.data(), true, obj_factor, m, lambda.data(), true, nnz_h, nullptr,
                             nullptr, h.data()));
    MatX H = MatX::Zero(n, n);
    for (Index e = 0; e < nnz_h; e++) {
        BOOST_REQUIRE(hr[e] >= hc[e]);  // lower triangle
        H(hr[e], hc[e]) = h[e];
        H(hc[e], hr[e]) = h[e];
    }
    const MatX H_fd = central_difference_jacobian(lagrangian_gradient, z);
    const double error = relative_max_error(H, H_fd);
    BOOST_TEST_MESSAGE("assembled Lagrangian Hessian error " << error << ", Jacobian error "
                                                             << relative_max_error(J, J_fd));
    BOOST_TEST(error < 1e-6);
}

}  // namespace test
}  // namespace RAPTOR
