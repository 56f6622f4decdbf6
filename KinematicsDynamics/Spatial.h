#ifndef RAPTOR_SPATIAL_H
#define RAPTOR_SPATIAL_H

#include <Eigen/Dense>

namespace RAPTOR {

/// Spatial 6-vectors in Featherstone's order, angular part first:
/// a motion (twist) is (omega, v), a force (wrench) is (n, f), both about the frame origin and
/// in the frame's axes.
using Vec6 = Eigen::Matrix<double, 6, 1>;

/// The skew-symmetric matrix of v: skew(v) * w = v x w.
inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
    Eigen::Matrix3d S;
    S << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
    return S;
}

/// Motion cross product v x m (crm(v) m): the rate of change of m moving with velocity v.
inline Vec6 cross_motion(const Vec6& v, const Vec6& m) {
    Vec6 out;
    out.head<3>() = v.head<3>().cross(m.head<3>());
    out.tail<3>() = v.head<3>().cross(m.tail<3>()) + v.tail<3>().cross(m.head<3>());
    return out;
}

/// Force cross product v x* f (crf(v) f = -crm(v)^T f).
inline Vec6 cross_force(const Vec6& v, const Vec6& f) {
    Vec6 out;
    out.head<3>() = v.head<3>().cross(f.head<3>()) + v.tail<3>().cross(f.tail<3>());
    out.tail<3>() = v.head<3>().cross(f.tail<3>());
    return out;
}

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

    /// A motion given in child coordinates, expressed in parent coordinates.
    Vec6 act_motion(const Vec6& m) const {
        Vec6 out;
        out.head<3>() = R * m.head<3>();
        out.tail<3>() = R * m.tail<3>() + p.cross(out.head<3>());
        return out;
    }
    /// A motion given in parent coordinates, expressed in child coordinates.
    Vec6 inverse_act_motion(const Vec6& m) const {
        Vec6 out;
        out.head<3>() = R.transpose() * m.head<3>();
        out.tail<3>() = R.transpose() * (m.tail<3>() - p.cross(m.head<3>()));
        return out;
    }
    /// A force given in child coordinates, expressed in parent coordinates.
    Vec6 act_force(const Vec6& f) const {
        Vec6 out;
        out.tail<3>() = R * f.tail<3>();
        out.head<3>() = R * f.head<3>() + p.cross(out.tail<3>());
        return out;
    }

    EIGEN_MAKE_ALIGNED_OPERATOR_NEW
};

/// URDF roll-pitch-yaw (fixed axes x, then y, then z): R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d rpy_to_rotation(double roll, double pitch, double yaw);

/// Roll-pitch-yaw of a rotation, the inverse of rpy_to_rotation (pitch in [-pi/2, pi/2]).
Eigen::Vector3d rotation_to_rpy(const Eigen::Matrix3d& R);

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

/// A rigid-body inertia in the form the recursive algorithms use: mass m, first moment
/// h = m c and rotational inertia I_o about the frame origin, so that the spatial inertia
/// matrix is [I_o, skew(h); skew(h)^T, m 1].
struct SpatialInertia {
    double mass = 0.0;
    Eigen::Vector3d h = Eigen::Vector3d::Zero();
    Eigen::Matrix3d I_origin = Eigen::Matrix3d::Zero();

    SpatialInertia() = default;
    explicit SpatialInertia(const RigidBodyInertia& inertia)
        : mass(inertia.mass), h(inertia.mass * inertia.com), I_origin(inertia.inertia_origin()) {}

    /// The momentum of the body moving with velocity v: I v.
    Vec6 operator*(const Vec6& v) const {
        Vec6 out;
        out.head<3>() = I_origin * v.head<3>() + h.cross(v.tail<3>());
        out.tail<3>() = mass * v.tail<3>() - h.cross(v.head<3>());
        return out;
    }
    SpatialInertia& operator+=(const SpatialInertia& other) {
        mass += other.mass;
        h += other.h;
        I_origin += other.I_origin;
        return *this;
    }

    /// The same body expressed in a parent frame, where X is the pose of the body's frame:
    /// h' = R h + m p, I' = R I R^T - (p u^T + u p^T) + 2 (p . u) 1 with u = R h + m p / 2
    /// (the parallel-axis theorem written for the origin-referred inertia).
    SpatialInertia expressed_in_parent(const Transform& X) const {
        SpatialInertia out;
        out.mass = mass;
        const Eigen::Vector3d hr = X.R * h;
        out.h = hr + mass * X.p;
        const Eigen::Vector3d u = hr + 0.5 * mass * X.p;
        out.I_origin.noalias() = X.R * I_origin * X.R.transpose();
        out.I_origin -= X.p * u.transpose() + u * X.p.transpose();
        out.I_origin.diagonal().array() += 2.0 * X.p.dot(u);
        return out;
    }

    /// The rate of change of this inertia (expressed in a fixed frame) when the body moves with
    /// velocity v = (omega, v0): dI/dt = v x* I - I v x, an inertia-shaped matrix with zero mass,
    /// first moment omega x h + m v0 and rotational part
    /// [omega x] I - I [omega x] + 2 (v0 . h) 1 - v0 h^T - h v0^T. Symmetric.
    SpatialInertia rate(const Vec6& v) const {
        SpatialInertia out;
        const Eigen::Vector3d w = v.head<3>(), v0 = v.tail<3>();
        out.h = w.cross(h) + mass * v0;
        Eigen::Matrix3d A;  // [omega x] I; the commutator with a symmetric I is A + A^T
        A.col(0) = w.cross(I_origin.col(0));
        A.col(1) = w.cross(I_origin.col(1));
        A.col(2) = w.cross(I_origin.col(2));
        out.I_origin = A + A.transpose() - v0 * h.transpose() - h * v0.transpose();
        out.I_origin.diagonal().array() += 2.0 * v0.dot(h);
        return out;
    }

    Eigen::Matrix<double, 6, 6> matrix() const {
        Eigen::Matrix<double, 6, 6> M;
        M << I_origin, skew(h), skew(h).transpose(), mass * Eigen::Matrix3d::Identity();
        return M;
    }

    EIGEN_MAKE_ALIGNED_OPERATOR_NEW
};

}  // namespace RAPTOR

#endif
