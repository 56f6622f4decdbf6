#ifndef RAPTOR_COLLISION_AVOIDANCE_H
#define RAPTOR_COLLISION_AVOIDANCE_H

#include <memory>

#include "Constraints.h"
#include "ForwardKinematics.h"
#include "SignedDistance.h"

namespace RAPTOR {

/// A sphere attached to a model frame: centre given in that frame's coordinates.
struct CollisionSphere {
    std::string frame;
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    double radius = 0.05;
    std::string name;
};

/// The arm, covered by spheres, keeps clear of obstacles (oriented boxes and spheres) and,
/// optionally, of itself. Rows, instance by instance:
///   for each robot sphere s and obstacle o:   dist(c_s(t_i), o) - r_s              >= margin
///   (self_collision) for each pair of spheres on non-adjacent bodies (neither the same body
///   nor parent and child):                   |c_a(t_i) - c_b(t_i)| - r_a - r_b    >= margin
/// with the signed distances of SignedDistance.h (negative inside a box). Gradients and
/// Hessians are exact: the distance's own (gradient n, Hessian nonzero along edges, at corners
/// and for spheres) chained through each sphere centre's position Jacobian and Hessian.
class CollisionAvoidance : public Constraints {
  public:
    CollisionAvoidance(std::shared_ptr<const Model> model, std::shared_ptr<Trajectories> traj,
                       std::vector<CollisionSphere> spheres, std::vector<BoxObstacle> boxes,
                       std::vector<SphereObstacle> sphere_obstacles = {},
                       double safety_margin = 0.0, bool self_collision = false);

    std::string row_description(int k) const override;
    void weighted_hessian(const VecX& z, const VecX& lambda, MatX& H) override;

    /// What a row measures: robot sphere a against obstacle `obstacle` (boxes first, then
    /// sphere obstacles), or against robot sphere b (self collision, obstacle = -1).
    struct Row {
        int instance;
        int a;
        int obstacle;
        int b;
    };

    std::shared_ptr<const Model> model;
    std::shared_ptr<Trajectories> traj;
    std::vector<CollisionSphere> spheres;
    std::vector<BoxObstacle> boxes;
    std::vector<SphereObstacle> sphere_obstacles;
    double safety_margin;
    std::vector<Row> rows;
    /// Sphere centres along the trajectory, one ForwardKinematics per sphere.
    std::vector<std::shared_ptr<ForwardKinematics>> centers;

  protected:
    void evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) override;
    void fill_bounds() override;

  private:
    /// Distance of row k at the current centres, with gradient and Hessian w.r.t. the centre of a
    /// (for self rows: w.r.t. c_a, and minus for c_b).
    double row_distance(const Row& row, Eigen::Vector3d& gradient, Eigen::Matrix3d& hessian) const;
    MatX D_, WD_;  // 3 x L scratch
};

}  // namespace RAPTOR

#endif
