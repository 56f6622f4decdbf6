#ifndef RAPTOR_ROTATION_LOG_H
#define RAPTOR_ROTATION_LOG_H

#include <Eigen/Dense>
#include <array>

namespace RAPTOR {

/// The rotation vector phi = log(R) (angle theta times unit axis, theta in [0, pi)) and its first
/// and second derivatives with respect to the 9 entries of R taken as independent variables
/// (column-major index r + 3 c), which is what the chain rule through a rotation's entry
/// Jacobian needs:
///   phi = f(c) w / 2,  c = (trace R - 1) / 2 = cos theta,  w = vee(R - R^T),
///   f(c) = acos(c) / sqrt(1 - c^2) = theta / sin theta,
/// with a series for f near theta = 0. Undefined at theta = pi (the axis flips): callers keep
/// orientation errors below pi.
struct RotationLog {
    Eigen::Vector3d phi = Eigen::Vector3d::Zero();
    Eigen::Matrix<double, 3, 9> jacobian = Eigen::Matrix<double, 3, 9>::Zero();
    std::array<Eigen::Matrix<double, 9, 9>, 3> hessian;

    void compute(const Eigen::Matrix3d& R, bool compute_derivatives = true,
                 bool compute_hessian = false);
};

}  // namespace RAPTOR

#endif
