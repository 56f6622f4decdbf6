#ifndef RAPTOR_LOG_CHOLESKY_H
#define RAPTOR_LOG_CHOLESKY_H

#include <vector>

#include "Utils.h"

namespace RAPTOR {

/// The log-Cholesky parameterization of a rigid body's inertia (Rucker and Wensing, "Smooth
/// parameterization of rigid-body inertia", IEEE RA-L 7(2), 2022):
///   theta = (alpha, d1, d2, d3, s12, s23, s13, t1, t2, t3)                     (dim 10)
///   U = e^alpha [[e^d1, s12, s13, t1], [0, e^d2, s23, t2], [0, 0, e^d3, t3], [0, 0, 0, 1]]
///   J = U U^T = [[Sigma, h], [h^T, m]]  (the pseudo-inertia), I_origin = tr(Sigma) 1 - Sigma,
/// so that every theta is a physically consistent body (J positive definite: m > 0 and the
/// mass distribution's second moment Sigma - h h^T / m positive definite, which implies the
/// triangle inequality of the principal moments) and every such body is one theta.
/// Parameters pi in body_parameters' order (m, h, Ixx, Ixy, Ixz, Iyy, Iyz, Izz).
constexpr int kLogCholeskyParameters = 10;

/// pi(theta); with jacobian (10 x 10, d pi / d theta) and hessians (10 matrices 10 x 10, the
/// Hessian of pi_k) when they are not null. Exact: pi is quadratic in U, U's entries are
/// e^alpha times e^d, s, t or 1.
VecX log_cholesky_to_parameters(const VecX& theta, MatX* jacobian = nullptr,
                                std::vector<MatX>* hessians = nullptr);
/// theta(pi), the inverse; RaptorError when pi is not physically consistent (J not positive
/// definite), naming the smallest eigenvalue of J.
VecX parameters_to_log_cholesky(const VecX& pi);
/// The smallest eigenvalue of the pseudo-inertia J(pi): positive iff pi is physically
/// consistent.
double pseudo_inertia_min_eigenvalue(const VecX& pi);

}  // namespace RAPTOR

#endif
