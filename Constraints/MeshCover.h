#ifndef RAPTOR_MESH_COVER_H
#define RAPTOR_MESH_COVER_H

#include <array>
#include <vector>

#include "CollisionGeometry.h"

namespace RAPTOR {

/// A triangle mesh in double precision (read_mesh's floats widened), for covers and distances.
class TriangleMesh {
  public:
    /// 9 numbers per triangle (read_stl / read_obj layout); RaptorError when the count is not a
    /// positive multiple of 9 or a number is not finite.
    explicit TriangleMesh(const std::vector<float>& triangles);
    /// The same from corners (RaptorError for none or a corner that is not finite).
    explicit TriangleMesh(std::vector<std::array<Eigen::Vector3d, 3>> triangles);

    int size() const { return static_cast<int>(corners_.size()); }
    const std::array<Eigen::Vector3d, 3>& triangle(int k) const { return corners_[k]; }

    /// Distance from p to the nearest point of the surface (any triangle).
    double distance(const Eigen::Vector3d& p) const;
    /// The generalized winding number at p: the triangles' solid angles over 4 pi (1 inside a
    /// closed outward-oriented mesh, 0 outside; the sign flips with the orientation).
    double winding_number(const Eigen::Vector3d& p) const;
    /// |winding_number| >= 1/2: p lies in the solid the surface bounds (for a closed mesh).
    bool contains(const Eigen::Vector3d& p) const;

    /// Points on the surface such that every point of every triangle lies within
    /// *covering_radius of one of them: each triangle is cut into k^2 equal triangles (k the
    /// smallest with longest edge / k <= spacing) and their corners are returned; a point of a
    /// triangle is within its circumradius bound, longest edge / sqrt(3), of a corner. normals:
    /// the unit normal of each sample's triangle (zero for a degenerate one). triangle_of (when
    /// given): the index of each sample's triangle.
    std::vector<Eigen::Vector3d> surface_samples(double spacing, double* covering_radius,
                                                 std::vector<Eigen::Vector3d>* normals,
                                                 std::vector<int>* triangle_of = nullptr) const;

  private:
    std::vector<std::array<Eigen::Vector3d, 3>> corners_;
};

/// Spheres whose union contains every point of the mesh's surface (every vertex, edge and
/// face; not its bounding box): top-down, a cluster of surface samples (covering radius a
/// quarter of max_excess, or spacing a hundredth of the mesh's size where that is coarser; see
/// surface_samples) gets the smallest sphere found around it
/// (Badoiu-Clarkson, then moved inward along the cluster's normal where that lowers the
/// excess), radius = farthest sample + covering radius; the cluster whose sphere reaches
/// farthest beyond the solid is split in two along its principal axis, until every sphere is
/// within max_excess or max_count spheres are used. Deterministic.
///
/// *excess: a rigorous bound on how far the union reaches beyond the solid: a sphere of radius
/// r whose centre lies inside at distance d from the surface contains no point farther than
/// r - d from the solid (the ball of radius d is inside); a centre outside gives r + d. For an
/// open mesh "inside" is the winding number's guess.
std::vector<LocalSphere> cover_mesh(const TriangleMesh& mesh, double max_excess, int max_count,
                                    double* excess);

/// Grows spheres just enough that their union contains every point of the mesh's surface: each
/// surface sample (spacing) goes to the sphere that needs the least growth to hold it with
/// the covering radius to spare, and each sphere grows by the most its samples need. Returns
/// the largest growth of a radius (0 when they already contain it). For a hand-made sphere model (a
/// spherized URDF) that must contain the real collision meshes.
/// shares (when given): per sphere, the samples it was grown to hold (every sample in exactly
/// one share); *covering_radius: the samples' covering radius; share_triangles (when given):
/// per sphere, the triangles (indices, ascending) with a sample in its share. Every point of a
/// triangle lies within the covering radius of one of that triangle's own samples.
double grow_to_contain(std::vector<LocalSphere>& spheres, const TriangleMesh& mesh, double spacing,
                       std::vector<std::vector<Eigen::Vector3d>>* shares = nullptr,
                       double* covering_radius = nullptr,
                       std::vector<std::vector<int>>* share_triangles = nullptr);

}  // namespace RAPTOR

#endif
