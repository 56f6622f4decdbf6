#ifndef RAPTOR_COLLISION_GEOMETRY_H
#define RAPTOR_COLLISION_GEOMETRY_H

#include <array>
#include <string>
#include <vector>

#include "CollisionAvoidance.h"
#include "Model.h"

namespace RAPTOR {

/// A sphere in a shape's own coordinates.
struct LocalSphere {
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    double radius = 0.0;
};

/// Spheres whose union contains the box of the given full sizes (centred at the origin, axes
/// along x, y, z): the box is cut into n_x n_y n_z equal cells and each cell gets its
/// circumscribed sphere (radius |h|, h the cell's half sizes). The union reaches at most
/// |h| - min(h) beyond the box (*excess; the farthest point is along the thinnest cell axis).
/// The cells are refined along the longest cell side until the excess is <= max_excess or
/// max_count spheres are used (then the excess is what that many achieve).
std::vector<LocalSphere> cover_box(const Eigen::Vector3d& size, double max_excess, int max_count,
                                   double* excess);

/// Spheres along the axis (z) of a cylinder of the given radius r and length L (centred at the
/// origin): n spheres at the centres of n equal slices of length d = L / n, radius
/// R = sqrt(r^2 + d^2 / 4), which contain their slice. The union reaches R - r beyond the side
/// and R - d/2 beyond the end caps: *excess = max of the two, which is smallest (r (sqrt 2 - 1),
/// 0.414 r) at d = 2 r. n is the smallest count with excess <= max_excess, else the count
/// (<= max_count) with the smallest excess.
std::vector<LocalSphere> cover_cylinder(double radius, double length, double max_excess,
                                        int max_count, double* excess);

/// Spheres along each body's segments, as the planner's automatic spheres: from the body's
/// frame origin to each child joint and welded frame origin (Model::segment_ends), at most
/// `spacing` apart, all of `radius`; a body with no segment gets one sphere at its origin.
/// body = -2: every moving body; otherwise that body (a joint index) only.
std::vector<CollisionSphere> segment_spheres(const Model& model, double radius, double spacing,
                                             int body = -2);

struct SphereCoverSettings {
    /// m: how far the spheres may reach beyond a primitive (spheres are exact).
    double max_excess = 0.03;
    /// At most this many spheres per shape; when more would be needed the excess grows (and is
    /// reported in SphereCover::shape_excess and a warning).
    int max_spheres_per_shape = 32;
    /// Folders for package://NAME/... mesh URIs, before ROS_PACKAGE_PATH (resolve_mesh_uri).
    std::vector<std::string> package_dirs;
    /// Shapes on the fixed base give constant rows; they are skipped unless asked for.
    bool include_base = false;
    /// Cover a mesh by the spheres of its axis-aligned bounding box (cover_box) instead of
    /// its surface (cover_mesh): fewer spheres, far looser.
    bool mesh_bounding_box = false;
    /// Segment spheres (segment_spheres) for a body one of whose meshes cannot be read.
    double fallback_radius = 0.05, fallback_spacing = 0.08;
    /// Print each warning on stderr as well (they are always in SphereCover::warnings).
    bool print_warnings = true;
};

struct SphereCover {
    std::vector<CollisionSphere> spheres;
    /// Per Model::collision_shapes() entry: how far its spheres reach beyond it at most (0 for
    /// a sphere; for a mesh cover_mesh's bound beyond the solid, or with mesh_bounding_box the
    /// excess relative to its bounding box); -1 when it got no spheres (on the base, or a mesh
    /// that could not be read).
    std::vector<double> shape_excess;
    std::vector<std::string> warnings;
};

/// The collision spheres of a model from its URDF <collision> elements
/// (Model::collision_shapes()): <sphere> exactly; <box> and <cylinder> by cover_box and
/// cover_cylinder; <mesh> (binary or ASCII STL, or OBJ, with the URDF's scale) by cover_mesh
/// (spheres containing every point of its surface; MeshCover.h) or, with mesh_bounding_box, by
/// cover_box of its vertices' bounding box, when the URI resolves and the file reads, otherwise a
/// warning naming the link and the URI and the body's segment spheres. Each sphere sits on the
/// frame of its link; names are "<link>_c<k>". A moving body without any <collision> gets no
/// sphere (the warnings list them). Warnings are also printed on stderr.
SphereCover collision_spheres_from_urdf(
    const Model& model, const SphereCoverSettings& settings = SphereCoverSettings());

/// Grows a hand-made sphere model (a spherized URDF's spheres) until, link by link, it
/// contains the collision meshes of `mesh_model`, the same robot described with meshes (links
/// matched by frame name, each mesh placed by its <origin>; the fixed base's shapes only where
/// it has spheres, SphereCoverSettings::include_base):
/// grow_to_contain (MeshCover.h) on each link's spheres with surface samples `spacing` apart.
/// Obstacle pairs use the grown radius; self-collision pairs keep the model's own (the sphere's
/// self_radius): a hand-made model is tuned for the robot's own contacts, and links that sit
/// close at the usual poses (the Panda's link5 and link7 at its ready pose) would overlap.
/// Returns one line per link that grew ("panda_link5: 9 spheres grown by up to 12.3 mm");
/// RaptorError naming the link and the file for a mesh that cannot be resolved or read, and
/// for a moving link with a mesh but no sphere.
std::vector<std::string> contain_meshes(std::vector<CollisionSphere>& spheres,
                                        const Model& mesh_model, double spacing = 0.002,
                                        const std::vector<std::string>& package_dirs = {});

/// A robot's collision meshes as surface samples shared out among its spheres, for checks that
/// are exact on the meshes to within the covering radius (SphereCollisionChecker::use_meshes):
/// sphere k grown to `radius[k]` contains its share `points[k]` (in the sphere's frame) with
/// `covering_radius` to spare, and every face point lies within covering_radius of a sample.
/// So an obstacle at least radius[k] from sphere k's centre cannot touch that share, and
/// otherwise the share touches it only if some point p has signed distance < covering_radius.
struct MeshSamples {
    std::vector<double> radius;
    std::vector<std::vector<Eigen::Vector3d>> points;
    double covering_radius = 0.0;
    /// Per sphere, the mesh triangles (in the sphere's frame) with a sample in its share. A
    /// point x of a triangle is within covering_radius of one of that triangle's samples, so x
    /// lies in the grown sphere of that sample's share and on one of its triangles: the least
    /// over two links' sphere pairs of the grown spheres' clearance (where >= 0) or else the
    /// distance between their triangles is a lower bound of the meshes' distance, and exact
    /// where the triangles decide (SphereCollisionChecker's self pairs on the meshes).
    std::vector<std::vector<std::array<Eigen::Vector3d, 3>>> triangles;
    /// What contain_meshes reports (one line per link that needed growth).
    std::vector<std::string> report;
};

/// The same walk as contain_meshes, keeping the spheres as they are and returning the grown
/// radii and each sphere's share of the samples.
MeshSamples mesh_samples(const std::vector<CollisionSphere>& spheres, const Model& mesh_model,
                         double spacing = 0.002, const std::vector<std::string>& package_dirs = {});

}  // namespace RAPTOR

#endif
