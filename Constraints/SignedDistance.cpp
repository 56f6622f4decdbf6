#include "SignedDistance.h"

namespace RAPTOR {

double signed_distance(const Eigen::Vector3d& point, const BoxObstacle& box,
                       Eigen::Vector3d* gradient, Eigen::Matrix3d* hessian) {
    const Eigen::Vector3d x = box.rotation.transpose() * (point - box.center);
    const Eigen::Vector3d e = x.cwiseAbs() - box.half_sizes;
    const Eigen::Vector3d s(x(0) >= 0 ? 1.0 : -1.0, x(1) >= 0 ? 1.0 : -1.0, x(2) >= 0 ? 1.0 : -1.0);
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    double d;
    if (e.maxCoeff() > 0.0) {
        const Eigen::Vector3d outside = e.cwiseMax(0.0);
        d = outside.norm();
        n = s.cwiseProduct(outside) / d;
        for (int a = 0; a < 3; a++) {
            for (int b = 0; b < 3; b++) {
                if (e(a) > 0.0 && e(b) > 0.0) {
                    H(a, b) = ((a == b ? 1.0 : 0.0) - n(a) * n(b)) / d;
                }
            }
        }
    } else {
        int face;
        d = e.maxCoeff(&face);
        n(face) = s(face);
    }
    if (gradient != nullptr) {
        *gradient = box.rotation * n;
    }
    if (hessian != nullptr) {
        *hessian = box.rotation * H * box.rotation.transpose();
    }
    return d;
}

double signed_distance(const Eigen::Vector3d& point, const SphereObstacle& sphere,
                       Eigen::Vector3d* gradient, Eigen::Matrix3d* hessian) {
    const Eigen::Vector3d r = point - sphere.center;
    const double length = r.norm();
    const Eigen::Vector3d n = length > 0.0 ? Eigen::Vector3d(r / length) : Eigen::Vector3d::UnitZ();
    if (gradient != nullptr) {
        *gradient = n;
    }
    if (hessian != nullptr) {
        *hessian = length > 0.0
                       ? Eigen::Matrix3d((Eigen::Matrix3d::Identity() - n * n.transpose()) / length)
                       : Eigen::Matrix3d::Zero();
    }
    return length - sphere.radius;
}

}  // namespace RAPTOR
