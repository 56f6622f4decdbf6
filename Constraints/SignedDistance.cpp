#include "SignedDistance.h"

#include <cmath>

#include "RaptorError.h"
#include "Utils.h"

namespace RAPTOR {

double signed_distance(const Eigen::Vector3d& point, const BoxObstacle& box,
                       Eigen::Vector3d* gradient, Eigen::Matrix3d* hessian) {
    const Eigen::Vector3d x = box.rotation.transpose() * (point - box.center);
    const Eigen::Vector3d e = x.cwiseAbs() - box.half_sizes;
    if (gradient == nullptr && hessian == nullptr) {  // the checks' and the sampler's case
        return distance_from_face_excess(e(0), e(1), e(2));
    }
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

double signed_distance(const Eigen::Vector3d& point, const CylinderObstacle& cylinder,
                       Eigen::Vector3d* gradient, Eigen::Matrix3d* hessian) {
    const Eigen::Vector3d x = cylinder.rotation.transpose() * (point - cylinder.center);
    // sqrt, not std::hypot: glibc's hypot guards against overflow at several times the cost.
    const double rho = std::sqrt(x(0) * x(0) + x(1) * x(1));
    if (gradient == nullptr && hessian == nullptr) {
        return distance_from_face_excess(rho - cylinder.radius,
                                         std::abs(x(2)) - cylinder.half_length,
                                         -std::numeric_limits<double>::infinity());
    }
    const Eigen::Vector3d u =
        rho > 0.0 ? Eigen::Vector3d(x(0) / rho, x(1) / rho, 0.0) : Eigen::Vector3d::UnitX();
    const Eigen::Vector3d axis(0.0, 0.0, x(2) >= 0.0 ? 1.0 : -1.0);
    const double e_r = rho - cylinder.radius;
    const double e_z = std::abs(x(2)) - cylinder.half_length;
    // Hessian of rho: the curvature of the radial direction, (I_xy - u u^T) / rho.
    Eigen::Matrix3d rho_hessian = Eigen::Matrix3d::Zero();
    if (rho > 0.0) {
        rho_hessian.topLeftCorner<2, 2>() =
            (Eigen::Matrix2d::Identity() - u.head<2>() * u.head<2>().transpose()) / rho;
    }
    double d;
    Eigen::Vector3d n;
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    if (e_r > 0.0 && e_z > 0.0) {
        d = std::sqrt(e_r * e_r + e_z * e_z);
        const double m_r = e_r / d, m_z = e_z / d;
        n = m_r * u + m_z * axis;
        // J^T (I - m m^T) J / d with J = [u^T; axis^T]: (I - m m^T) = t t^T, t = (-m_z, m_r).
        const Eigen::Vector3d t = -m_z * u + m_r * axis;
        H = t * t.transpose() / d + m_r * rho_hessian;
    } else if (e_r > 0.0 || (e_z <= 0.0 && e_r >= e_z)) {
        d = e_r;  // outside through the side, or inside nearer the side
        n = u;
        H = rho_hessian;
    } else {
        d = e_z;  // outside through a cap, or inside nearer a cap
        n = axis;
    }
    if (gradient != nullptr) {
        *gradient = cylinder.rotation * n;
    }
    if (hessian != nullptr) {
        *hessian = cylinder.rotation * H * cylinder.rotation.transpose();
    }
    return d;
}

double Obstacles::signed_distance(int o, const Eigen::Vector3d& point, Eigen::Vector3d* gradient,
                                  Eigen::Matrix3d* hessian) const {
    const int nb = static_cast<int>(boxes.size()), ns = static_cast<int>(spheres.size());
    if (o < nb) {
        return RAPTOR::signed_distance(point, boxes[o], gradient, hessian);
    }
    if (o < nb + ns) {
        return RAPTOR::signed_distance(point, spheres[o - nb], gradient, hessian);
    }
    return RAPTOR::signed_distance(point, cylinders[o - nb - ns], gradient, hessian);
}

ObstacleInFrame::ObstacleInFrame(const Obstacles& obstacles, int o, const Eigen::Matrix3d& R,
                                 const Eigen::Vector3d& p) {
    const int nb = static_cast<int>(obstacles.boxes.size());
    const int ns = static_cast<int>(obstacles.spheres.size());
    if (o < 0 || o >= obstacles.size()) {
        throw RaptorError("ObstacleInFrame: obstacle " + std::to_string(o) + " of " +
                          std::to_string(obstacles.size()));
    }
    // x_obstacle = Ro^T (R x + p - c) for an obstacle at (c, Ro).
    auto place = [&](const Eigen::Vector3d& c, const Eigen::Matrix3d& Ro) {
        rotation_ = Ro.transpose() * R;
        offset_ = Ro.transpose() * (p - c);
    };
    if (o < nb) {
        const BoxObstacle& box = obstacles.boxes[o];
        kind_ = Kind::Box;
        place(box.center, box.rotation);
        size_ = box.half_sizes;
    } else if (o < nb + ns) {
        const SphereObstacle& sphere = obstacles.spheres[o - nb];
        kind_ = Kind::Sphere;
        place(sphere.center, Eigen::Matrix3d::Identity());
        size_ = Eigen::Vector3d(sphere.radius, 0.0, 0.0);
    } else {
        const CylinderObstacle& cylinder = obstacles.cylinders[o - nb - ns];
        kind_ = Kind::Cylinder;
        place(cylinder.center, cylinder.rotation);
        size_ = Eigen::Vector3d(cylinder.radius, cylinder.half_length, 0.0);
    }
}

const std::string& Obstacles::name(int o) const {
    const int nb = static_cast<int>(boxes.size()), ns = static_cast<int>(spheres.size());
    if (o < nb) {
        return boxes[o].name;
    }
    if (o < nb + ns) {
        return spheres[o - nb].name;
    }
    return cylinders[o - nb - ns].name;
}

std::string Obstacles::description(int o) const {
    const int nb = static_cast<int>(boxes.size()), ns = static_cast<int>(spheres.size());
    return std::string(o < nb ? "box " : o < nb + ns ? "sphere obstacle " : "cylinder ") + name(o);
}

void Obstacles::validate(const std::string& who) const {
    const auto is_rotation = [](const Eigen::Matrix3d& R) {
        return R.allFinite() && (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() <= 1e-9;
    };
    for (size_t o = 0; o < boxes.size(); o++) {
        const BoxObstacle& box = boxes[o];
        if (!box.center.allFinite() || !(box.half_sizes.minCoeff() > 0.0) ||
            !box.half_sizes.allFinite() || !is_rotation(box.rotation)) {
            throw RaptorError(who + ": box " + std::to_string(o) + " (" + box.name +
                              ") needs a finite centre, half-sizes > 0 and a rotation matrix");
        }
    }
    for (size_t o = 0; o < spheres.size(); o++) {
        if (!spheres[o].center.allFinite() || !(spheres[o].radius >= 0.0) ||
            !std::isfinite(spheres[o].radius)) {
            throw RaptorError(who + ": sphere obstacle " + std::to_string(o) + " (" +
                              spheres[o].name + ") needs a finite centre and a radius >= 0");
        }
    }
    for (size_t o = 0; o < cylinders.size(); o++) {
        const CylinderObstacle& c = cylinders[o];
        if (!c.center.allFinite() || !(c.radius > 0.0) || !(c.half_length > 0.0) ||
            !std::isfinite(c.radius) || !std::isfinite(c.half_length) || !is_rotation(c.rotation)) {
            throw RaptorError(who + ": cylinder " + std::to_string(o) + " (" + c.name +
                              ") needs a finite centre, radius > 0, half_length > 0 (radius " +
                              to_string(c.radius) + ", half_length " + to_string(c.half_length) +
                              ") and a rotation matrix");
        }
    }
}

}  // namespace RAPTOR
