#ifndef RAPTOR_COLLISION_AVOIDANCE_H
#define RAPTOR_COLLISION_AVOIDANCE_H

#include <functional>
#include <memory>

#include "AllowedCollisions.h"
#include "Constraints.h"
#include "ForwardKinematics.h"
#include "ParallelFor.h"
#include "Regrid.h"
#include "SignedDistance.h"

namespace RAPTOR {

/// A sphere attached to a model frame: centre given in that frame's coordinates.
struct CollisionSphere {
    std::string frame;
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    double radius = 0.05;
    std::string name;
    /// The radius in self-collision pairs, when >= 0 (else `radius`): contain_meshes grows the
    /// radius against obstacles and keeps a hand-made model's own radius here, which its
    /// author tuned for the robot's self-contact.
    double self_radius = -1.0;
    double self_collision_radius() const { return self_radius >= 0.0 ? self_radius : radius; }
};

/// Which pairs get rows, beyond the spheres and obstacles themselves.
struct CollisionSettings {
    /// m: every row is >= this.
    double safety_margin = 0.0;
    /// Rows for pairs of robot spheres (see skip_adjacent_bodies and allowed).
    bool self_collision = false;
    /// Pairs never checked: link against link (by the spheres' frame names) and link against
    /// obstacle (by the obstacle's name). An SRDF's <disable_collisions> and a scene's allowed
    /// collision matrix (read_srdf, PlanningScene) are of this kind.
    AllowedCollisions allowed;
    /// Self pairs on parent and child bodies are skipped: the rule without an SRDF. An SRDF lists
    /// the pairs it disables, its adjacent ones among them; set this to false to check exactly
    /// the pairs it leaves. Spheres on one body (fixed links merged) are never paired: their
    /// distance is constant.
    bool skip_adjacent_bodies = true;
    /// Pairs never checked, finer than `allowed`: robot sphere against obstacle (by the
    /// sphere's CollisionSphere::name and the obstacle's name) and robot sphere against robot
    /// sphere (both names). A planner leaves out the pairs that stay far apart along its seed
    /// this way (MotionPlanner); sphere names must be unique for it to mean one sphere.
    AllowedCollisions allowed_spheres;
    /// When set, a pair's row at an instance exists only where this returns true: a planner
    /// keeps a pair's rows near the instants at which its seed came near. Arguments: s, the
    /// instance's fraction of the time span (0 at the first instance, 1 at the last: unchanged by
    /// a regrid or a time scaling), the robot sphere, and the obstacle (an Obstacles index) or,
    /// for a self pair, -1 and the other sphere (else -1). Called in the constructor only.
    std::function<bool(double s, int sphere, int obstacle, int other)> keep_row;
};

/// The arm, covered by spheres, keeps clear of obstacles (oriented boxes, spheres and cylinders)
/// and, optionally, of itself. Rows, instance by instance:
///   for each robot sphere s and obstacle o:   dist(c_s(t_i), o) - r_s              >= margin
///   (self_collision) for each pair of spheres on different bodies that CollisionSettings
///   leaves checked:                           |c_a(t_i) - c_b(t_i)| - r_a - r_b    >= margin
/// with the signed distances of SignedDistance.h (negative inside a box or a cylinder).
/// Sphere-obstacle pairs that no configuration can bring within the margin (obstacle out of
/// reach) and pairs in CollisionSettings::allowed get no rows. Gradients and Hessians are exact:
/// the distance's own (gradient n, Hessian nonzero along edges, at corners, on a cylinder's side
/// and rims and for spheres) chained through each sphere centre's position Jacobian and Hessian.
class CollisionAvoidance : public Constraints {
  public:
    CollisionAvoidance(std::shared_ptr<const Model> model, std::shared_ptr<Trajectories> traj,
                       std::vector<CollisionSphere> spheres, std::vector<BoxObstacle> boxes,
                       std::vector<SphereObstacle> sphere_obstacles = {},
                       double safety_margin = 0.0, bool self_collision = false);
    /// Any obstacles, with the pairs to check chosen by settings (required: with a default, a
    /// call passing {} for the boxes above would be ambiguous).
    CollisionAvoidance(std::shared_ptr<const Model> model, std::shared_ptr<Trajectories> traj,
                       std::vector<CollisionSphere> spheres, Obstacles obstacles,
                       CollisionSettings settings);

    std::string row_description(int k) const override;
    int row_instance(int k) const override { return rows[k].instance; }
    /// Row k's instance as a fraction of the time span: the s CollisionSettings::keep_row was
    /// asked with (unchanged by a regrid or a time scaling, so it names the row's place).
    double row_fraction(int k) const;
    double fine_grid_allowance(int) const override { return safety_margin; }

    /// The (sphere, obstacle) pairs that get rows: a pair whose obstacle lies farther from the
    /// base than the sphere can ever reach (sum of the rigid offsets on its chain, plus radius and
    /// margin) can never be active and is left out. Obstacles are indexed boxes first.
    static std::vector<std::pair<int, int>> reachable_pairs(
        const Model& model, const std::vector<CollisionSphere>& spheres,
        const std::vector<BoxObstacle>& boxes, const std::vector<SphereObstacle>& obstacles,
        double margin);
    /// The same over any obstacles, leaving out the (sphere frame, obstacle name) pairs that
    /// `allowed` holds and the (sphere name, obstacle name) pairs that `allowed_spheres` holds.
    static std::vector<std::pair<int, int>> reachable_pairs(
        const Model& model, const std::vector<CollisionSphere>& spheres, const Obstacles& obstacles,
        double margin, const AllowedCollisions& allowed = AllowedCollisions(),
        const AllowedCollisions& allowed_spheres = AllowedCollisions());
    /// The (a, b) pairs of robot spheres that get self-collision rows under these settings.
    static std::vector<std::pair<int, int>> self_pairs(const Model& model,
                                                       const std::vector<CollisionSphere>& spheres,
                                                       const CollisionSettings& settings);

    void weighted_hessian(const VecX& z, const VecX& lambda, MatX& H) override;
    /// The same spheres, obstacles, margin, self-collision rule and thread count.
    std::shared_ptr<Constraints> on_grid(Regrid& grid) const override;

    /// Spreads the sphere-centre kinematics (over spheres) and weighted_hessian (over time
    /// instances) over this many threads (1, the default, runs serially; the pool is created
    /// here, once). Results are identical to the serial ones: every piece is computed alone and
    /// the instances' contributions are summed in instance order.
    void set_num_threads(int threads);
    int num_threads() const { return static_cast<int>(workspaces_.size()); }

    /// What a row measures: robot sphere a against obstacle `obstacle` (an Obstacles index:
    /// boxes first, then sphere obstacles, then cylinders), or against robot sphere b (self
    /// collision, obstacle = -1).
    struct Row {
        int instance;
        int a;
        int obstacle;
        int b;
    };

    std::shared_ptr<const Model> model;
    std::shared_ptr<Trajectories> traj;
    std::vector<CollisionSphere> spheres;
    Obstacles obstacles;
    CollisionSettings settings;
    double safety_margin;  // settings.safety_margin
    bool self_collision;   // settings.self_collision
    std::vector<Row> rows;
    /// Sphere centres along the trajectory, one ForwardKinematics per sphere, computed at the
    /// instances where the sphere has rows (ForwardKinematics::instances(); a sphere without
    /// rows is not computed): the values at other instances are not this block's. Their
    /// z-Jacobians pp_pz are not formed (z_jacobians = false; the rows chain pp_pq themselves)
    /// except when the block is evaluated with Hessians.
    std::vector<std::shared_ptr<ForwardKinematics>> centers;

  protected:
    void evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) override;
    void fill_bounds() override;

  private:
    /// Distance of row k at the current centres, with gradient and Hessian w.r.t. the centre of a
    /// (for self rows: w.r.t. c_a, and minus for c_b).
    double row_distance(const Row& row, Eigen::Vector3d& gradient, Eigen::Matrix3d& hessian) const;
    /// Sphere centres are computed only for the spheres that have rows.
    void compute_centers(const VecX& z, bool compute_derivatives, bool compute_hessian);

    /// What one thread needs for one instance of weighted_hessian.
    struct Workspace {
        Workspace(int nv, const Trajectories& traj);
        MatX D_q, WJ;  // 3 x nv
        MatX Hq;       // nv x nv: the instance's weighted Hessian in q
        VecX gq;       // nv: its weighted gradient in q (for curved trajectories)
        MatX scratch;  // for the block-structured chain rule
    };
    /// Adds to ws.Hq, ws.gq the joint-space terms of the rows on a sphere's centre.
    void add_sphere_terms(int sphere, int i, const Eigen::Matrix3d& W, const Eigen::Vector3d& gamma,
                          Workspace& ws) const;
    /// Instance i's contribution to the weighted Hessian, into contributions_[i].
    void weighted_instance(int i, const VecX& lambda, Workspace& ws);

    std::vector<bool> sphere_has_rows_;
    std::vector<int> spheres_with_rows_;
    std::vector<int> instance_rows_;  // first row of each instance; N + 1 entries
    MatX D_, WD_;                     // 3 x L scratch
    VecX gq_;                         // nv: a row's gradient in q
    std::unique_ptr<ParallelFor> pool_;
    std::vector<Workspace> workspaces_;  // one per thread
    std::vector<MatX> contributions_;    // N matrices L x L, allocated on the first call
    /// The z columns instance i's rows depend on (the union of its joints' dependencies):
    /// its contribution is zero outside them, so only they are added into H.
    std::vector<std::vector<int>> instance_union_;
    std::vector<char> instance_active_;  // char, not bool: written by several threads
};

}  // namespace RAPTOR

#endif
