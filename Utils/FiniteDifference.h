#ifndef RAPTOR_FINITE_DIFFERENCE_H
#define RAPTOR_FINITE_DIFFERENCE_H

#include <Eigen/Dense>
#include <functional>

namespace RAPTOR {

/// Central finite-difference Jacobian of f at x: column k is (f(x + h e_k) - f(x - h e_k)) / 2h.
/// For tests only; the library's derivatives are analytic. Truncation error is O(h^2).
inline Eigen::MatrixXd central_difference_jacobian(
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f, const Eigen::VectorXd& x,
    double h = 1e-6) {
    const Eigen::VectorXd f0 = f(x);
    Eigen::MatrixXd J(f0.size(), x.size());
    Eigen::VectorXd xp = x;
    for (Eigen::Index k = 0; k < x.size(); k++) {
        xp(k) = x(k) + h;
        const Eigen::VectorXd fp = f(xp);
        xp(k) = x(k) - h;
        const Eigen::VectorXd fm = f(xp);
        xp(k) = x(k);
        J.col(k) = (fp - fm) / (2.0 * h);
    }
    return J;
}

/// Largest |A - B| entry relative to max(1, |B|_max); both must have the same shape.
inline double relative_max_error(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
    if (A.size() == 0) {
        return 0.0;
    }
    return (A - B).cwiseAbs().maxCoeff() / std::max(1.0, B.cwiseAbs().maxCoeff());
}

}  // namespace RAPTOR

#endif
