#include "RneaDerivatives.h"

#include <boost/test/unit_test.hpp>

#include "DynamicsFixtures.h"
#include "FiniteDifference.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_RneaDerivatives)

using namespace RAPTOR;

namespace {

void check_first_derivatives(std::shared_ptr<const Model> model, unsigned seed) {
    std::mt19937 rng(seed);
    const int n = model->nv();
    const VecX q = test::random_state(n, rng, 2.0), v = test::random_state(n, rng, 2.0),
               a = test::random_state(n, rng, 3.0);
    RneaDerivatives solver(model);
    solver.compute(q, v, a);
    const MatX dq = solver.dtau_dq, dv = solver.dtau_dv, da = solver.dtau_da;
    Rnea plain(model);
    const auto tau_of = [&](const VecX& qq, const VecX& vv, const VecX& aa) {
        plain.compute(qq, vv, aa);
        return plain.tau;
    };
    plain.compute(q, v, a);
    BOOST_TEST((plain.tau - solver.tau).cwiseAbs().maxCoeff() < 1e-12);
    const MatX dq_fd =
        central_difference_jacobian([&](const VecX& x) { return tau_of(x, v, a); }, q);
    const MatX dv_fd =
        central_difference_jacobian([&](const VecX& x) { return tau_of(q, x, a); }, v);
    const MatX da_fd =
        central_difference_jacobian([&](const VecX& x) { return tau_of(q, v, x); }, a);
    BOOST_TEST_MESSAGE(model->name() << ": dtau/dq " << relative_max_error(dq, dq_fd)
                                     << ", dtau/dv " << relative_max_error(dv, dv_fd)
                                     << ", dtau/da " << relative_max_error(da, da_fd));
    BOOST_TEST(relative_max_error(dq, dq_fd) < 1e-7);
    BOOST_TEST(relative_max_error(dv, dv_fd) < 1e-7);
    BOOST_TEST(relative_max_error(da, da_fd) < 1e-7);
}

}  // namespace

BOOST_AUTO_TEST_CASE(first_derivatives_match_finite_differences) {
    for (unsigned seed : {1u, 2u, 3u}) {
        check_first_derivatives(test::kinova(), seed);
        check_first_derivatives(test::tree_robot(), seed);
        check_first_derivatives(test::mimic_tree(seed), seed);
        check_first_derivatives(
            test::load(
                test::write_urdf("rnea_derivatives_chain", test::random_chain_urdf(seed, 6, true))),
            seed);
    }
}

BOOST_AUTO_TEST_SUITE_END()
