#ifndef RAPTOR_SPHERE_COLLISION_CHECKER_H
#define RAPTOR_SPHERE_COLLISION_CHECKER_H

#include <memory>
#include <string>
#include <vector>

#include "CollisionAvoidance.h"

namespace RAPTOR {

/// The closest pair at one configuration: robot sphere `sphere` against obstacle `obstacle`
/// (an Obstacles index) or against robot sphere `other` (self collision; obstacle = -1).
/// distance: the pair's clearance (surface to surface, m; negative: that deep in contact).
struct SphereContact {
    int sphere = -1;
    int obstacle = -1;
    int other = -1;
    double distance = 0.0;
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
    /// first pair that is not.
    bool is_clear(const VecX& q, double margin = 0.0);
    /// The pair with the smallest clearance at q (sphere = -1 when no pair is checked).
    SphereContact closest(const VecX& q);
    /// "panda_link5 (sphere panda_link5_c3) against box 'shelf_top', 12.3 mm deep" or
    /// "... against panda_link7 (sphere ...), 4.0 mm clear".
    std::string describe(const SphereContact& contact) const;

    /// The checked sphere pairs that stay farther apart than `distance` at every one of the
    /// configurations, by sphere and obstacle names (CollisionSettings::allowed_spheres): a
    /// trajectory optimization seeded near them needs no rows for them.
    AllowedCollisions far_pairs(const std::vector<VecX>& configurations, double distance);

    std::shared_ptr<const Model> model;
    std::vector<CollisionSphere> spheres;
    Obstacles obstacles;
    CollisionSettings settings;
    /// The checked pairs: (sphere, obstacle) and (sphere, sphere).
    std::vector<std::pair<int, int>> obstacle_pairs, self_pairs;
    /// Configurations checked so far (is_clear and closest calls).
    long long queries = 0;

  private:
    void compute_centers(const VecX& q);
    std::vector<int> sphere_body_;
    std::vector<Eigen::Vector3d> sphere_local_;  // centre in its body's frame
    std::vector<Transform> body_poses_;
    std::vector<Eigen::Vector3d> centers_;
};

}  // namespace RAPTOR

#endif
