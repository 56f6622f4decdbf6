#ifndef RAPTOR_SIGNED_DISTANCE_H
#define RAPTOR_SIGNED_DISTANCE_H

#include <Eigen/Dense>
#include <string>

namespace RAPTOR {

/// An oriented box: centre and axes (rotation) in the base frame, half-sizes along its axes.
struct BoxObstacle {
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d half_sizes = Eigen::Vector3d::Constant(0.05);
    std::string name = "box";
};

/// A sphere obstacle in the base frame.
struct SphereObstacle {
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    double radius = 0.05;
    std::string name = "sphere";
};

/// Signed distance from a point to a box (negative inside), its gradient and Hessian w.r.t. the
/// point. In box coordinates x, with e = |x| - half_sizes:
///   outside: d = |max(e, 0)|, gradient sign(x) max(e, 0) / d, Hessian (I - n n^T) / d on the
///            axes where e > 0 (zero on a face, nonzero along an edge or at a corner);
///   inside:  d = max_k e_k (the nearest face), gradient along that face's normal, Hessian 0.
/// The distance is continuous everywhere and smooth except on the box surface's medial set
/// (inside) and where the active set changes; those are measure-zero for an optimizer.
double signed_distance(const Eigen::Vector3d& point, const BoxObstacle& box,
                       Eigen::Vector3d* gradient = nullptr, Eigen::Matrix3d* hessian = nullptr);

/// Signed distance from a point to a sphere obstacle: |p - c| - radius; gradient n = (p - c)/|p -
/// c|, Hessian (I - n n^T) / |p - c|.
double signed_distance(const Eigen::Vector3d& point, const SphereObstacle& sphere,
                       Eigen::Vector3d* gradient = nullptr, Eigen::Matrix3d* hessian = nullptr);

}  // namespace RAPTOR

#endif
