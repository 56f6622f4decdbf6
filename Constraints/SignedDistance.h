#ifndef RAPTOR_SIGNED_DISTANCE_H
#define RAPTOR_SIGNED_DISTANCE_H

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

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

/// A solid cylinder: centre and axes (rotation; the cylinder's axis is the rotation's z column)
/// in the base frame, radius, and half its length along the axis (MoveIt's cylinder primitive
/// has dimensions [height, radius]).
struct CylinderObstacle {
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    double radius = 0.05;
    double half_length = 0.05;
    std::string name = "cylinder";
};

/// Signed distance from a point to a box (negative inside), its gradient and Hessian w.r.t. the
/// point. In box coordinates x, with e = |x| - half_sizes:
///   outside: d = |max(e, 0)|, gradient sign(x) max(e, 0) / d, Hessian (I - n n^T) / d on the
///            axes where e > 0 (zero on a face, nonzero along an edge or at a corner);
///   inside:  d = max_k e_k (the nearest face), gradient along that face's normal, Hessian 0.
/// The distance is continuous everywhere and smooth except on the box surface's medial set
/// (inside) and where the active set changes; those are measure-zero for an optimizer.
/// Without gradient and Hessian (both null), only the distance is computed (so for cylinders).
double signed_distance(const Eigen::Vector3d& point, const BoxObstacle& box,
                       Eigen::Vector3d* gradient = nullptr, Eigen::Matrix3d* hessian = nullptr);

/// Signed distance from a point to a sphere obstacle: |p - c| - radius; gradient n = (p - c)/|p -
/// c|, Hessian (I - n n^T) / |p - c|.
double signed_distance(const Eigen::Vector3d& point, const SphereObstacle& sphere,
                       Eigen::Vector3d* gradient = nullptr, Eigen::Matrix3d* hessian = nullptr);

/// Signed distance from a point to a solid cylinder (negative inside), its gradient and Hessian
/// w.r.t. the point. In cylinder coordinates x, with rho = |(x, y)| and u = (x, y, 0) / rho the
/// radial direction, it is the box distance of the 2D point (rho, z) to the rectangle
/// [0, radius] x [-h, h]: with e = (rho - radius, |z| - h),
///   side (e_r > 0 >= e_z):  d = e_r, gradient u, Hessian (I_xy - u u^T) / rho;
///   cap (e_z > 0 >= e_r):   d = e_z, gradient +-z, Hessian 0;
///   rim (both > 0):         d = |e|, gradient (e_r u +- e_z z) / d,
///                           Hessian J^T (I - m m^T) J / d + (e_r / d) (I_xy - u u^T) / rho,
///                           m = e / d, J = [u^T; +-z^T];
///   inside (both <= 0):     d = max(e_r, e_z), the nearer of the side and the caps.
/// On the axis (rho = 0, inside only) u is taken along x and the Hessian is 0 (measure zero).
double signed_distance(const Eigen::Vector3d& point, const CylinderObstacle& cylinder,
                       Eigen::Vector3d* gradient = nullptr, Eigen::Matrix3d* hessian = nullptr);

/// Obstacles of the three kinds in the base frame. An obstacle index o runs over the boxes
/// first, then the spheres, then the cylinders.
struct Obstacles {
    Obstacles() = default;
    explicit Obstacles(std::vector<BoxObstacle> boxes_in,
                       std::vector<SphereObstacle> spheres_in = {},
                       std::vector<CylinderObstacle> cylinders_in = {})
        : boxes(std::move(boxes_in)),
          spheres(std::move(spheres_in)),
          cylinders(std::move(cylinders_in)) {}

    std::vector<BoxObstacle> boxes;
    std::vector<SphereObstacle> spheres;
    std::vector<CylinderObstacle> cylinders;

    int size() const { return static_cast<int>(boxes.size() + spheres.size() + cylinders.size()); }
    bool empty() const { return size() == 0; }
    /// Signed distance from the point to obstacle o, with its gradient and Hessian.
    double signed_distance(int o, const Eigen::Vector3d& point, Eigen::Vector3d* gradient = nullptr,
                           Eigen::Matrix3d* hessian = nullptr) const;
    const std::string& name(int o) const;
    /// "box NAME", "sphere obstacle NAME" or "cylinder NAME".
    std::string description(int o) const;
    /// Throws a RaptorError naming `who` and the obstacle when one has a non-finite pose, a size
    /// that is not positive (radius >= 0 for spheres) or a rotation that is not orthonormal.
    void validate(const std::string& who) const;
};

/// The signed distance to a box from a point's excesses over its three pairs of faces,
/// e = |x| - half_sizes in box coordinates: |max(e, 0)| outside, max_k e_k (the nearest face,
/// negative) inside. A rectangle (a cylinder's (rho, z) section) passes c = -infinity.
inline double distance_from_face_excess(double a, double b, double c) {
    const double most = std::max(a, std::max(b, c));
    if (most <= 0.0) {
        return most;
    }
    const double pa = std::max(a, 0.0), pb = std::max(b, 0.0), pc = std::max(c, 0.0);
    return std::sqrt(pa * pa + pb * pb + pc * pc);
}

/// Obstacle o seen from another frame, for distance-only narrow phases that measure thousands of
/// points per pose (the planner's mesh checks): built once per pose of the frame (rotation R and
/// origin p of the frame in the base frame), distance(x) is the signed distance of the point
/// with frame coordinates x to the obstacle, the value of Obstacles::signed_distance(o, R x + p)
/// to rounding, with one transform per point and no gradient or Hessian.
class ObstacleInFrame {
  public:
    ObstacleInFrame(const Obstacles& obstacles, int o, const Eigen::Matrix3d& R,
                    const Eigen::Vector3d& p);

    double distance(const Eigen::Vector3d& x) const {
        const Eigen::Vector3d local = rotation_ * x + offset_;  // in the obstacle's frame
        switch (kind_) {
            case Kind::Sphere:
                return local.norm() - size_(0);
            case Kind::Box: {
                const Eigen::Vector3d e = local.cwiseAbs() - size_;
                return distance_from_face_excess(e(0), e(1), e(2));
            }
            case Kind::Cylinder:
            default: {
                const double e_r = std::sqrt(local(0) * local(0) + local(1) * local(1)) - size_(0);
                return distance_from_face_excess(e_r, std::abs(local(2)) - size_(1),
                                                 -std::numeric_limits<double>::infinity());
            }
        }
    }

  private:
    enum class Kind { Box, Sphere, Cylinder };
    Kind kind_ = Kind::Sphere;
    Eigen::Matrix3d rotation_;  // frame coordinates -> obstacle coordinates
    Eigen::Vector3d offset_;
    Eigen::Vector3d size_;  // half-sizes; sphere (radius); cylinder (radius, half length)
};

}  // namespace RAPTOR

#endif
