#ifndef RAPTOR_CERTIFY_COLLISIONS_H
#define RAPTOR_CERTIFY_COLLISIONS_H

#include "CertifyLimits.h"
#include "CollisionAvoidance.h"
#include "IntervalKinematics.h"

namespace RAPTOR {

/// Bounds on the clearance (signed distance minus the sphere's radius) of a sphere whose centre
/// lies in `center` against an obstacle (boxes, spheres, cylinders: SignedDistance.h's
/// distances) or, obstacle = -1, against another sphere (centre `other`, both self radii):
/// every centre in the boxes has a clearance within the result.
Interval clearance_bounds(const IntervalVector3& center, double radius, const Obstacles& obstacles,
                          int obstacle, const IntervalVector3* other = nullptr,
                          double other_radius = 0.0);

/// Certifies that every pair of a CollisionAvoidance block that has rows (sphere against
/// obstacle, and the self pairs) is contact-free, clearance >= 0, for every t in [0, T]. (The
/// block's rows ask for the safety margin at its instances; the margin is the optimization's
/// design margin, and what is proven here is no contact.) Time is subdivided from the
/// trajectory's polynomial pieces: on each sub-interval the joints lie in their Bernstein hulls,
/// IntervalKinematics encloses every sphere centre, and a pair whose clearance bound is >= 0 is
/// certified there (its children need not look at it again); a pair whose clearance at a
/// sub-interval's end is certainly < 0 is a violation; a sub-interval narrower than
/// T / 2^max_depth that still fails is undecided. The smallest clearance is then refined by
/// best-first subdivision until its enclosure is clearance_tolerance wide (or the budget is
/// spent): `worst.margin` (rigorous) and `worst.margin_attained` are its ends; `joint_name`
/// names the pair. Undecided with the reason when the trajectory has no polynomial pieces or
/// its joints' pieces do not share their breakpoints.
FamilyCertificate certify_collisions(const CollisionAvoidance& block, const Eigen::VectorXd& z,
                                     const CertifySettings& settings = {});

}  // namespace RAPTOR

#endif
