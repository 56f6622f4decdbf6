// The body of ConstraintChecks.h's check, compiled once for every test (tests/CMakeLists.txt:
// raptor_test_checks), not in each test file that uses it.
#include "ConstraintChecks.h"

namespace RAPTOR {
namespace test {

void check_constraint(Constraints& c, const Eigen::VectorXd& z, double tol, unsigned seed) {
    const int m = c.m, n = c.varLength;
    BOOST_REQUIRE(m > 0);
    c.compute(z, true, true);
    const Eigen::MatrixXd J = c.pg_pz;
    std::vector<Eigen::MatrixXd> H(m);
    for (int k = 0; k < m; k++) {
        H[k] = c.pg_pz_pz(k);
        BOOST_CHECK_SMALL((H[k] - H[k].transpose()).cwiseAbs().maxCoeff(), 1e-10);
    }
    const Eigen::MatrixXd J_fd = central_difference_jacobian(
        [&](const Eigen::VectorXd& x) {
            c.compute(x, false, false);
            return Eigen::VectorXd(c.g);
        },
        z);
    const Eigen::MatrixXd H_fd = central_difference_jacobian(
        [&](const Eigen::VectorXd& x) {
            c.compute(x, true, false);
            Eigen::VectorXd out(m * n);
            for (int k = 0; k < m; k++) {
                out.segment(k * n, n) = c.pg_pz.row(k).transpose();
            }
            return out;
        },
        z);
    double hessian_error = 0.0;
    for (int k = 0; k < m; k++) {
        hessian_error =
            std::max(hessian_error, relative_max_error(H[k], H_fd.middleRows(k * n, n)));
    }
    const double jacobian_error = relative_max_error(J, J_fd);
    BOOST_TEST_MESSAGE(c.name << " (" << m << " rows): Jacobian error " << jacobian_error
                              << ", Hessian error " << hessian_error);
    BOOST_TEST(jacobian_error <= tol, c.name << ": Jacobian error " << jacobian_error);
    BOOST_TEST(hessian_error <= tol, c.name << ": Hessian error " << hessian_error);

    std::set<std::pair<int, int>> pattern(c.jacobian_pattern.begin(), c.jacobian_pattern.end());
    BOOST_TEST(pattern.size() == c.jacobian_pattern.size());
    int outside = 0;
    for (int k = 0; k < m; k++) {
        for (int col = 0; col < n; col++) {
            if (pattern.count({k, col}) > 0) {
                continue;
            }
            const bool nonzero = J(k, col) != 0.0 || std::abs(J_fd(k, col)) > 1e-9 ||
                                 H[k].col(col).cwiseAbs().maxCoeff() > 0.0 ||
                                 H_fd.middleRows(k * n, n).col(col).cwiseAbs().maxCoeff() > 1e-8;
            outside += nonzero;
        }
    }
    BOOST_TEST(outside == 0, c.name << ": " << outside << " nonzeros outside the declared pattern");

    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Eigen::VectorXd lambda(m);
    for (int k = 0; k < m; k++) {
        lambda(k) = u(rng);
    }
    Eigen::MatrixXd weighted = Eigen::MatrixXd::Zero(n, n), summed = Eigen::MatrixXd::Zero(n, n);
    c.weighted_hessian(z, lambda, weighted);
    for (int k = 0; k < m; k++) {
        summed += lambda(k) * H[k];
    }
    BOOST_TEST(relative_max_error(weighted, summed) < 1e-10,
               c.name << ": weighted Hessian differs");

    c.compute_bounds();
    BOOST_TEST(c.g_lb.size() == m);
    BOOST_TEST(c.g_ub.size() == m);
}

}  // namespace test
}  // namespace RAPTOR
