// The body of CostChecks.h's check, compiled once for every test (tests/CMakeLists.txt:
// raptor_test_checks), not in each test file that uses it.
#include "CostChecks.h"

namespace RAPTOR {
namespace test {

void check_cost(Costs& cost, const Eigen::VectorXd& z, double tol) {
    cost.compute(z, true, true);
    const double f = cost.f;
    const Eigen::VectorXd grad = cost.grad_f;
    const Eigen::MatrixXd hess = cost.hess_f;
    const Eigen::MatrixXd grad_fd = central_difference_jacobian(
        [&](const Eigen::VectorXd& x) {
            cost.compute(x, false, false);
            return Eigen::VectorXd::Constant(1, cost.f);
        },
        z);
    const Eigen::MatrixXd hess_fd = central_difference_jacobian(
        [&](const Eigen::VectorXd& x) {
            cost.compute(x, true, false);
            return Eigen::VectorXd(cost.grad_f);
        },
        z);
    const double grad_error = relative_max_error(grad.transpose(), grad_fd);
    const double hess_error = relative_max_error(hess, hess_fd);
    BOOST_TEST_MESSAGE(cost.name << ": f = " << f << ", gradient error " << grad_error
                                 << ", Hessian error " << hess_error);
    BOOST_TEST(grad_error <= tol, cost.name << ": gradient error " << grad_error);
    BOOST_TEST(hess_error <= tol, cost.name << ": Hessian error " << hess_error);
    BOOST_TEST((hess - hess.transpose()).cwiseAbs().maxCoeff() <=
               1e-10 * std::max(1.0, hess.cwiseAbs().maxCoeff()));
    BOOST_TEST(f > 0.0);  // the test points are chosen away from each cost's minimum
}

}  // namespace test
}  // namespace RAPTOR
