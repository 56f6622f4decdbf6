// Sampled references for the certification tests: sphere centres by the library's point
// kinematics and the smallest clearance of a collision block's pairs over uniform samples.
#ifndef RAPTOR_TESTS_CERTIFICATION_CHECKS_H
#define RAPTOR_TESTS_CERTIFICATION_CHECKS_H

#include <limits>
#include <vector>

#include "CollisionAvoidance.h"
#include "FrameKinematics.h"

namespace RAPTOR {
namespace test {

/// The sphere centres by the library's point kinematics (FrameKinematics), 3 x spheres.
inline std::vector<Eigen::Vector3d> point_centers(std::shared_ptr<const Model> model,
                                                  const std::vector<CollisionSphere>& spheres,
                                                  const VecX& q) {
    std::vector<Eigen::Vector3d> out;
    for (const CollisionSphere& s : spheres) {
        FrameKinematics fk(model, s.frame, Transform(Eigen::Matrix3d::Identity(), s.center));
        fk.compute(q, false);
        out.push_back(fk.position);
    }
    return out;
}

/// Smallest clearance of every pair of the block at the given times (library distances).
inline double clearance_at(const CollisionAvoidance& block, const VecX& z,
                           const std::vector<double>& times) {
    double least = std::numeric_limits<double>::infinity();
    VecX q, q_d, q_dd;
    for (double t : times) {
        block.traj->compute(z, t, q, q_d, q_dd);
        const auto c = point_centers(block.model, block.spheres, q);
        for (const CollisionAvoidance::Row& row : block.rows) {
            const CollisionSphere& a = block.spheres[row.a];
            double clearance;
            if (row.obstacle < 0) {
                clearance = (c[row.a] - c[row.b]).norm() - a.self_collision_radius() -
                            block.spheres[row.b].self_collision_radius();
            } else {
                clearance = block.obstacles.signed_distance(row.obstacle, c[row.a]) - a.radius;
            }
            least = std::min(least, clearance);
        }
    }
    return least;
}

/// Smallest clearance over 1000 uniform samples of [0, T] of every pair of the block.
inline double sampled_clearance(const CollisionAvoidance& block, const VecX& z, double T) {
    std::vector<double> times(1000);
    for (int k = 0; k < 1000; k++) {
        times[k] = T * k / 999;
    }
    return clearance_at(block, z, times);
}

}  // namespace test
}  // namespace RAPTOR

#endif
