#ifndef RAPTOR_TRIANGLE_DISTANCE_H
#define RAPTOR_TRIANGLE_DISTANCE_H

#include <array>
#include <limits>
#include <vector>

#include "Spatial.h"

namespace RAPTOR {

using Triangle = std::array<Eigen::Vector3d, 3>;

/// The point of triangle abc closest to p (Ericson, Real-Time Collision Detection, 5.1.5: the
/// Voronoi regions of the corners, then of the edges, else the face).
Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/// The distance between segments [p0, p1] and [q0, q1] (either may be a point).
double segment_distance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                        const Eigen::Vector3d& q0, const Eigen::Vector3d& q1);

/// The distance between two triangles (solid, as point sets): 0 when they touch or cross;
/// otherwise the least of the nine edge pairs' and the six corner-to-other-triangle distances,
/// where the closest points of two disjoint triangles always lie.
double triangle_distance(const Triangle& a, const Triangle& b);

/// Triangles in a tree of bounding spheres, built once, for the distance between two meshes
/// (the narrow phase of a self-collision check between two robot links). Immutable.
class TriangleTree {
  public:
    TriangleTree() = default;
    /// Leaves of at most 4 triangles; split at the median of the centroids along the longest
    /// side of their box. Empty is allowed (distance() is then +inf).
    explicit TriangleTree(std::vector<Triangle> triangles);

    int size() const { return static_cast<int>(triangles_.size()); }
    const std::vector<Triangle>& triangles() const { return triangles_; }

    /// min(the distance between this tree's triangles and other's, cutoff), other's triangles
    /// placed by other_in_this (the pose of other's frame in this one's). Branch and bound: a
    /// node pair whose bounding spheres are at least the least distance so far (starting at the
    /// cutoff) apart is skipped, so a value below the cutoff is exact and a value equal to it
    /// says only that the meshes are at least that far apart.
    double distance(const TriangleTree& other, const Transform& other_in_this,
                    double cutoff = std::numeric_limits<double>::infinity()) const;

  private:
    struct Node {
        Eigen::Vector3d center = Eigen::Vector3d::Zero();
        double radius = 0.0;
        int first = 0, second = 0;  // children (inner node) or -1
        int begin = 0, end = 0;     // triangles of a leaf
    };
    int build(int begin, int end);
    std::vector<Triangle> triangles_;
    std::vector<std::pair<Eigen::Vector3d, double>> spheres_;  // each triangle's bound
    std::vector<Eigen::Vector3d> normals_;                     // unit (zero: degenerate)
    std::vector<Node> nodes_;                                  // root first
};

}  // namespace RAPTOR

#endif
