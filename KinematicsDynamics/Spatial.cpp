#include "Spatial.h"

#include <cmath>

namespace RAPTOR {

Eigen::Matrix3d rpy_to_rotation(double roll, double pitch, double yaw) {
    return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

Eigen::Vector3d rotation_to_rpy(const Eigen::Matrix3d& R) {
    const double pitch = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
    const double roll = std::atan2(R(2, 1), R(2, 2));
    const double yaw = std::atan2(R(1, 0), R(0, 0));
    return Eigen::Vector3d(roll, pitch, yaw);
}

RigidBodyInertia RigidBodyInertia::transformed(const Transform& X) const {
    RigidBodyInertia out;
    out.mass = mass;
    out.com = X.act(com);
    out.inertia_com = X.R * inertia_com * X.R.transpose();
    return out;
}

RigidBodyInertia RigidBodyInertia::operator+(const RigidBodyInertia& other) const {
    RigidBodyInertia out;
    out.mass = mass + other.mass;
    if (out.mass > 0.0) {
        out.com = (mass * com + other.mass * other.com) / out.mass;
    }
    const Eigen::Vector3d d1 = com - out.com;
    const Eigen::Vector3d d2 = other.com - out.com;
    out.inertia_com = inertia_com + other.inertia_com - mass * skew(d1) * skew(d1) -
                      other.mass * skew(d2) * skew(d2);
    return out;
}

Eigen::Matrix3d RigidBodyInertia::inertia_origin() const {
    return inertia_com - mass * skew(com) * skew(com);
}

}  // namespace RAPTOR
