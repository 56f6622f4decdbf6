#ifndef RAPTOR_SPHERE_COLLISION_CHECKER_H
#define RAPTOR_SPHERE_COLLISION_CHECKER_H

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "CollisionAvoidance.h"
#include "CollisionGeometry.h"
#include "TriangleDistance.h"

namespace RAPTOR {

/// The closest pair at one configuration: robot sphere `sphere` against obstacle `obstacle`
/// (an Obstacles index) or against robot sphere `other` (self collision; obstacle = -1).
/// distance: the pair's clearance (surface to surface, m; negative: that deep in contact).
struct SphereContact {
    int sphere = -1;
    int obstacle = -1;
    int other = -1;
    double distance = 0.0;
    /// Measured on the robot's mesh (the share of `sphere`'s samples; use_meshes), not on the
    /// sphere.
    bool on_mesh = false;
};

/// What SphereCollisionChecker::check_samples found along a sequence of configurations.
/// The depth SphereCollisionChecker gives a self contact of two meshes that touch or cross (m):
/// surfaces give no penetration depth, and a contact must be negative.
constexpr double kMeshCrossing = 1e-4;

struct SampleCheck {
    /// The least measure of a pair (sphere = -1 when no pair is checked): the least clearance
    /// of all configurations when below the checker's check_resolution; every configuration
    /// clears by at least min(closest.distance, check_resolution).
    SphereContact closest;
    std::vector<int> failing;  // the failing configurations, ascending
    /// At each of them the pair closest() would name (the least of the pairs measured there).
    std::vector<SphereContact> failing_contacts;
    int measured = 0;  // configurations at which some pair was measured
    /// check_samples' stop request came before the last configuration: the rest is unchecked,
    /// and the check says nothing about it.
    bool stopped = false;
};

/// Collision queries of a sphere-covered arm at single configurations: the state validity
/// check of sampling-based planners and the final check of a returned trajectory. It checks
/// exactly the pairs CollisionAvoidance would give rows at margin 0 (reachable_pairs against the
/// obstacles, self_pairs when settings.self_collision), without derivatives: one pass of forward
/// kinematics over the bodies, then each pair's signed distance. Not thread-safe (it keeps its
/// scratch): give each thread its own copy (copying is cheap; the model is shared).
class SphereCollisionChecker {
  public:
    SphereCollisionChecker(std::shared_ptr<const Model> model, std::vector<CollisionSphere> spheres,
                           Obstacles obstacles, CollisionSettings settings);

    /// True when every checked pair is at least `margin` apart at q (dim nv); stops at the
    /// first pair that is not. A body's sphere-obstacle pairs are skipped together where the
    /// sphere bounding all of the body's checked spheres clears the obstacle by `margin`
    /// (signed distances are 1-Lipschitz: the same verdict, fewer distances).
    bool is_clear(const VecX& q, double margin = 0.0);
    /// The pair with the smallest clearance at q (sphere = -1 when no pair is checked).
    SphereContact closest(const VecX& q);
    /// closest() along configurations qs (a path's samples, in order): the same failing ones
    /// as calling closest() on each, measuring each pair only where it may be within
    /// check_resolution. Pair by pair, a measure d at one configuration bounds its clearance
    /// at the following ones by d less how far its points may have moved since (the levers of
    /// clearance_change_bound, summed step by step; a measure on the meshes is the grown
    /// spheres' clearance or its narrow phase's, both lower bounds of the part of the meshes
    /// the pair answers for); the pair is measured again where that bound falls to
    /// check_resolution. The closest pair is the least measure: exact (the least of every
    /// sample's closest()) when it is below check_resolution; every configuration clears by at
    /// least min(closest.distance, check_resolution). A stop request (another thread's, set
    /// true) is read before each configuration: when set, it returns at once with `stopped`.
    SampleCheck check_samples(const std::vector<VecX>& qs,
                              const std::atomic<bool>* stop_request = nullptr);
    /// How far any point of a checked sphere, or of its mesh share, can move between
    /// configurations qa and qb (dim nv each, within the position limits); for a self pair, how
    /// far one sphere can move relative to the other (the joints above only one of them). Along the
    /// joint-space segment between them a point moves at most the sum, over the joints above it, of
    /// |dq| times the longest lever the chain can give it: the joint offsets below that joint and
    /// the point's offset added up (whatever the configuration); 1 for a prismatic joint. A pair's
    /// clearance (signed distances, the share's least one) changes by no more than its points move.
    /// +inf when a prismatic joint above a checked sphere is unbounded. A path check uses it to
    /// skip samples that cannot fail (check_samples).
    double clearance_change_bound(const VecX& qa, const VecX& qb);
    /// The smallest clearance of sphere k (its own radius) to the obstacles it is checked
    /// against at q (+inf when none).
    double sphere_clearance(const VecX& q, int k);
    /// The clearance of spheres a and b (their self-collision radii) at q.
    double self_pair_clearance(const VecX& q, int a, int b);

    /// Measures sphere-obstacle pairs on the robot's meshes (mesh_samples, CollisionGeometry.h)
    /// in closest(): sphere k grown to meshes->radius[k] is the broad phase (clear by d >= 0:
    /// d is a lower bound of its share's clearance); when it is not clear, the share's
    /// clearance to within the covering radius h: min over its points of signed distance - h
    /// (on_mesh contacts). A negative value means the mesh may be within h of touching; a
    /// positive one that it is that far clear. With self_pairs, self pairs of two spheres with
    /// shares likewise, link pair by link pair: the least clearance of the two links' grown
    /// spheres first (clear by d >= 0), else the exact distance between the two links' meshes
    /// (MeshShares::body_triangles, TriangleTree; on_mesh, -kMeshCrossing where they touch or
    /// cross), named by the sphere pair whose shares' triangles (MeshSamples::triangles) are
    /// the closest; without, on the spheres. is_clear (the sampler's check) and far_pairs stay
    /// on the spheres. nullptr turns it off.
    void use_meshes(std::shared_ptr<const MeshSamples> meshes, bool self_pairs = false);

    /// use_meshes' form of the samples for this checker's model and spheres: each share in its
    /// body's frame, in runs of 32 consecutive points (one triangle's, mostly) and blocks of 32
    /// runs, each with its bounding sphere, so that a pair skips what its obstacle cannot reach.
    /// Independent of the obstacles: prepare it once and hand it to each scene's checker.
    struct MeshShares {
        struct Bound {
            Eigen::Vector3d center = Eigen::Vector3d::Zero();
            double radius = 0.0;
            int begin = 0, end = 0;  // points of a run, runs of a block
        };
        std::shared_ptr<const MeshSamples> samples;
        std::vector<std::vector<Eigen::Vector3d>> points;
        std::vector<std::vector<Bound>> runs, blocks;
        /// Each sphere's triangles (MeshSamples::triangles) in its body's frame.
        std::vector<TriangleTree> triangles;
        /// Per body (index body + 1: the fixed base first), the union of its spheres'
        /// triangles in its frame: the link's whole mesh, for self pairs measured link by link.
        std::vector<TriangleTree> body_triangles;
    };
    static std::shared_ptr<const MeshShares> prepare_meshes(
        const Model& model, const std::vector<CollisionSphere>& spheres,
        std::shared_ptr<const MeshSamples> meshes);
    /// self_pairs: measure self pairs on the meshes too (MotionPlannerSettings::mesh_self_pairs
    /// decides for the planner).
    void use_meshes(std::shared_ptr<const MeshShares> prepared, bool self_pairs = false);
    /// "panda_link5 (sphere panda_link5_c3) against box 'shelf_top', 12.3 mm deep" or
    /// "... against panda_link7 (sphere ...), 4.0 mm clear".
    std::string describe(const SphereContact& contact) const;

    /// The checked sphere pairs that stay farther apart than `distance` at every one of the
    /// configurations, by sphere and obstacle names (CollisionSettings::allowed_spheres): a
    /// trajectory optimization seeded near them needs no rows for them.
    AllowedCollisions far_pairs(const std::vector<VecX>& configurations, double distance);
    /// For each checked pair (obstacle_pairs first, then self_pairs), the indices of the
    /// configurations at which its clearance on the spheres is at most `distance`, ascending:
    /// far_pairs are those with none. A planner gives a pair rows near those instants only.
    std::vector<std::vector<int>> near_configurations(const std::vector<VecX>& configurations,
                                                      double distance);

    std::shared_ptr<const Model> model;
    std::vector<CollisionSphere> spheres;
    Obstacles obstacles;
    CollisionSettings settings;
    /// m: check_samples measures a pair wherever its clearance may be below this.
    double check_resolution = 0.001;
    /// The checked pairs: (sphere, obstacle) and (sphere, sphere).
    std::vector<std::pair<int, int>> obstacle_pairs, self_pairs;
    /// Configurations checked so far (is_clear and closest calls).
    long long queries = 0;

  private:
    void compute_centers(const VecX& q);
    /// min(cutoff, the distance between the triangles of spheres a and b) at the last
    /// compute_centers: a lower bound of their shares' clearance, exact on the meshes;
    /// -kMeshCrossing where they touch or cross.
    double mesh_self_clearance(int a, int b, double cutoff);
    bool mesh_self_pairs_ = false;
    std::vector<int> sphere_body_;
    /// Per sphere, the bodies above it (its own first) with the lever of each one's joint: the
    /// longest distance from the joint's axis to the sphere's centre (-1: prismatic, lever 1).
    std::vector<std::vector<std::pair<int, double>>> sphere_levers_;
    /// Per self pair, the bodies above one sphere and not the other (a joint above both moves
    /// them together), with that sphere's lever and index.
    struct SelfLever {
        int body = 0, sphere = 0;
        double lever = 0.0;
    };
    std::vector<std::vector<SelfLever>> self_levers_;
    /// The levers as matrices (spheres x bodies, self pairs x bodies; a body's levers in a row
    /// added up, a share's extra radius included): pair_motions is one product each with the
    /// bodies' |steps| (motion_coefficients builds them; use_meshes changes the shares).
    MatX sphere_coefficients_, self_coefficients_;
    void motion_coefficients();
    /// How far the points of each sphere (sphere_motion_, obstacle pairs) and of each self pair
    /// relative to each other (self_motion, by self_pairs) can move between qa and qb.
    void pair_motions(const VecX& qa, const VecX& qb, std::vector<double>& self_motion);
    /// closest()'s measure of one pair at the last compute_centers; narrow phases on the meshes
    /// give min(their value, cutoff) (a lower bound either way).
    SphereContact obstacle_pair_contact(int sphere, int obstacle, double cutoff);
    SphereContact self_pair_contact(int a, int b, double cutoff);
    /// The self pairs as check_samples and closest measure them: one sphere pair, or (meshes
    /// with self pairs) every pair of two links whose spheres both have triangles, measured
    /// together on the links' meshes when all of those pairs are checked.
    struct SelfUnit {
        std::vector<int> pairs;  // indices into self_pairs
        int body_a = -1, body_b = -1;
        bool on_links = false;
    };
    std::vector<SelfUnit> self_units_;
    /// is_clear's broad phase: the obstacle pairs of one body and one obstacle (in
    /// obstacle_pairs' order of their first pair), with a sphere in the body's frame that
    /// contains every one of their spheres.
    struct BodyObstacleGroup {
        int body = -1, obstacle = -1;
        Eigen::Vector3d center = Eigen::Vector3d::Zero();  // in the body's frame
        double radius = 0.0;
        std::vector<int> spheres;
    };
    std::vector<BodyObstacleGroup> body_groups_;
    void make_self_units();
    /// A unit's measure at the last compute_centers (min(value, cutoff) on the meshes); a
    /// measure on the links' meshes is named by the closest sphere pair when `name` is set,
    /// else by the pair whose grown spheres overlap most (name_unit names it later).
    SphereContact self_unit_contact(const SelfUnit& unit, double cutoff, bool name);
    /// The sphere pair of `unit` whose shares' triangles are the closest (mesh_self_clearance),
    /// among those whose grown spheres overlap; the contact's distance stays.
    void name_unit(const SelfUnit& unit, SphereContact& contact);
    VecX body_step_, motion_;  // scratch of pair_motions
    /// check_samples' step motions from the poses at two samples, at most pair_motions' levers
    /// (which bound any path between them): a point of sphere k's share moves by at most
    /// |its centre's step| + turn * reach_k, turn = |R' - R| (2-norm) of its body's rotation
    /// and reach_k the share's extent about the centre (0 on the sphere: the measure is the
    /// centre's distance); a self pair's points relative to each other by at most the step of
    /// one body's origin seen from the other's plus that relative turn times the sphere's
    /// distance from its body's origin and its reach. exact_step_motions lowers sphere_motion_
    /// and self_motion_ to these; the last sample's poses are in last_poses_.
    /// prepare_exact_steps (from motion_coefficients, so rebuilt when the shares change) sizes
    /// the scratch and finds each self pair's body pair and reaches.
    void exact_step_motions();
    void prepare_exact_steps();
    std::vector<Transform> last_poses_;
    std::vector<Eigen::Vector3d> last_centers_;
    std::vector<double> sphere_reach_;              // by sphere
    std::vector<std::pair<int, int>> self_bodies_;  // the self pairs' body pairs
    std::vector<int> self_body_pair_;               // by self pair: its index in self_bodies_
    std::vector<std::pair<double, double>>
        self_reach_;                        // by self pair: of a in b's frame, b in a's
    std::vector<Transform> last_relative_;  // by body pair: the pose of a in b
    std::vector<double> pair_turn_, pair_shift_ab_, pair_shift_ba_, body_turn_;
    std::vector<double> sphere_motion_, self_motion_;
    std::vector<Eigen::Vector3d> sphere_local_;  // centre in its body's frame
    std::vector<Transform> body_poses_;
    std::vector<Eigen::Vector3d> centers_;
    std::shared_ptr<const MeshShares> shares_;
    std::vector<std::pair<int, int>> mesh_pairs_;  // obstacle pairs reachable by the grown spheres
};

}  // namespace RAPTOR

#endif
