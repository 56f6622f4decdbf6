// Finite-difference checks of trajectory-level results (Jacobians and Hessians w.r.t. z).
#ifndef RAPTOR_TESTS_TRAJECTORY_LEVEL_CHECKS_H
#define RAPTOR_TESTS_TRAJECTORY_LEVEL_CHECKS_H

#include <boost/test/unit_test.hpp>
#include <functional>

#include "FiniteDifference.h"

namespace RAPTOR {
namespace test {

/// value(z) returns a stack of scalars s_r(z); jacobian(z) their analytic gradients (rows);
/// hessian(z, r) the analytic Hessian of s_r. Checks both against central differences.
inline void check_stacked_derivatives(
    const std::string& what, const Eigen::VectorXd& z,
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& value,
    const std::function<Eigen::MatrixXd(const Eigen::VectorXd&)>& jacobian,
    const std::function<Eigen::MatrixXd(const Eigen::VectorXd&, int)>& hessian, double tol = 1e-7) {
    const Eigen::MatrixXd J = jacobian(z);
    const Eigen::MatrixXd J_fd = central_difference_jacobian(value, z);
    const double jacobian_error = relative_max_error(J, J_fd);
    // d/dz of the analytic gradient rows, stacked row after row.
    const Eigen::MatrixXd H_fd = central_difference_jacobian(
        [&](const Eigen::VectorXd& x) {
            const Eigen::MatrixXd Jx = jacobian(x);
            Eigen::VectorXd out(Jx.size());
            for (Eigen::Index r = 0; r < Jx.rows(); r++) {
                out.segment(r * Jx.cols(), Jx.cols()) = Jx.row(r).transpose();
            }
            return out;
        },
        z);
    double hessian_error = 0.0;
    for (Eigen::Index r = 0; r < J.rows(); r++) {
        const Eigen::MatrixXd H = hessian(z, static_cast<int>(r));
        hessian_error =
            std::max(hessian_error, relative_max_error(H, H_fd.middleRows(r * z.size(), z.size())));
    }
    BOOST_TEST_MESSAGE(what << ": Jacobian error " << jacobian_error << ", Hessian error "
                            << hessian_error);
    BOOST_TEST(jacobian_error < tol, what << ": Jacobian error " << jacobian_error);
    BOOST_TEST(hessian_error < tol, what << ": Hessian error " << hessian_error);
}

}  // namespace test
}  // namespace RAPTOR

#endif
