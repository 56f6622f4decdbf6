#ifndef RAPTOR_SPATIAL_H
#define RAPTOR_SPATIAL_H

#include <Eigen/Dense>

namespace RAPTOR {

/// A rigid transform (rotation R, translation p) giving the pose of a child frame in a parent
/// frame: a point with child coordinates x has parent coordinates R x + p.
/// Fixed-size members, so Eigen keeps it on the stack.
struct Transform {
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Eigen::Vector3d p = Eigen::Vector3d::Zero();

    Transform() = default;
    Transform(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation)
        : R(rotation), p(translation) {}

    /// Pose of frame c in frame a, given this = pose of b in a and other = pose of c in b.
    Transform operator*(const Transform& other) const {
        return Transform(R * other.R, R * other.p + p);
    }
    Transform inverse() const { return Transform(R.transpose(), -R.transpose() * p); }
    /// Parent coordinates of a point given in child coordinates.
    Eigen::Vector3d act(const Eigen::Vector3d& x) const { return R * x + p; }

    EIGEN_MAKE_ALIGNED_OPERATOR_NEW
};

/// URDF roll-pitch-yaw (fixed axes x, then y, then z): R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d rpy_to_rotation(double roll, double pitch, double yaw);

/// Roll-pitch-yaw of a rotation, the inverse of rpy_to_rotation (pitch in [-pi/2, pi/2]).
Eigen::Vector3d rotation_to_rpy(const Eigen::Matrix3d& R);

/// The skew-symmetric matrix of v: skew(v) * w = v x w.
inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
    Eigen::Matrix3d S;
    S << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
    return S;
}

/// Rigid-body inertia: mass, centre of mass and rotational inertia about the centre of mass,
/// both expressed in the body's frame.
struct RigidBodyInertia {
    double mass = 0.0;
    Eigen::Vector3d com = Eigen::Vector3d::Zero();
    Eigen::Matrix3d inertia_com = Eigen::Matrix3d::Zero();

    /// The same body expressed in a parent frame, where X is the pose of the body frame.
    RigidBodyInertia transformed(const Transform& X) const;
    /// Two bodies welded together (both expressed in the same frame): parallel-axis theorem.
    RigidBodyInertia operator+(const RigidBodyInertia& other) const;
    /// Rotational inertia about the frame origin: I_com + m (|c|^2 1 - c c^T).
    Eigen::Matrix3d inertia_origin() const;

    EIGEN_MAKE_ALIGNED_OPERATOR_NEW
};

}  // namespace RAPTOR

#endif
