#ifndef RAPTOR_INTERVAL_KINEMATICS_H
#define RAPTOR_INTERVAL_KINEMATICS_H

#include <array>
#include <memory>
#include <vector>

#include "CollisionAvoidance.h"
#include "Interval.h"
#include "Model.h"

namespace RAPTOR {

using IntervalVector3 = std::array<Interval, 3>;

/// A pose with interval entries: rotation R and translation p (world <- body).
struct IntervalTransform {
    Interval R[3][3];
    Interval p[3];
};

/// (Named apart from std::sin and std::cos: Interval converts from double implicitly.)
/// Enclosures of sin and cos of every x in an interval: the library's values at the ends
/// widened by 2 units in the last place (glibc's sin and cos are within 1), and +-1 wherever an
/// extremum lies within 1e-12 of the interval (a looser enclosure, never a wrong one).
Interval interval_sin(const Interval& x);
Interval interval_cos(const Interval& x);
/// sqrt of x >= 0 (IEEE sqrt is correctly rounded: one unit outward); negative parts clip at 0.
Interval interval_sqrt(const Interval& x);

/// Enclosures of collision sphere centres for every joint position in a box of joint values:
/// the forward-kinematics recursion (Model's joint placements, axes and frames, mimic
/// couplings) in interval arithmetic, rotations by Rodrigues' formula with interval sin and
/// cos. For q intervals of width w the enclosures are about w times the lever arms wide (plus
/// the wrapping of naive interval products along the chain), so certification subdivides time
/// until they are narrow enough.
class IntervalKinematics {
  public:
    /// RaptorError naming a sphere whose frame the model lacks.
    IntervalKinematics(std::shared_ptr<const Model> model,
                       const std::vector<CollisionSphere>& spheres);

    /// q: dim nv intervals. Fills bodies, then centers (one per sphere, world coordinates).
    void compute(const std::vector<Interval>& q);
    /// Only the bodies' world poses (IntervalRnea's first pass).
    void compute_bodies(const std::vector<Interval>& q);

    std::vector<IntervalTransform> bodies;  // dim nb: each body's pose in the world
    std::vector<IntervalVector3> centers;   // dim spheres

  private:
    std::shared_ptr<const Model> model_;
    std::vector<CollisionSphere> spheres_;
    std::vector<int> sphere_frames_;
    std::vector<IntervalVector3> local_centers_;  // each centre in its body's frame (constant)
};

}  // namespace RAPTOR

#endif
