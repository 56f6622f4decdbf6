#ifndef RAPTOR_INTERVAL_RNEA_H
#define RAPTOR_INTERVAL_RNEA_H

#include <memory>
#include <vector>

#include "IntervalKinematics.h"

namespace RAPTOR {

/// Inertial parameters known only to within a range (ARMOUR's uncertainty model): every link's
/// mass, first moment and rotational inertia scaled by a factor in [1 - fraction, 1 + fraction],
/// and a payload point mass in [payload_mass_lo, payload_mass_hi] at payload_offset in the frame
/// of body payload_body (-1: none).
struct InertiaUncertainty {
    double fraction = 0.0;
    int payload_body = -1;
    Eigen::Vector3d payload_offset = Eigen::Vector3d::Zero();
    double payload_mass_lo = 0.0, payload_mass_hi = 0.0;
};

/// Enclosures of the joint torques tau (dim nv) for every (q, q_d, q_dd) in boxes of intervals,
/// with the same model as InverseDynamics: RNEA (Newton-Euler in world coordinates, gravity as
/// a base acceleration, each body's inertia rotated into the world), mimic couplings, and
/// damping d q_d, armature Ia q_dd and Coulomb friction f sign(q_d) (sign of an interval holding
/// 0 is [-1, 1]). All in outward-rounded interval arithmetic, so the exact torque of any state
/// in the boxes, and of any inertia in the ranges, lies inside.
class IntervalRnea {
  public:
    explicit IntervalRnea(std::shared_ptr<const Model> model, InertiaUncertainty uncertainty = {});

    /// q, v, a: dim nv each. Fills tau.
    void compute(const std::vector<Interval>& q, const std::vector<Interval>& v,
                 const std::vector<Interval>& a);

    std::vector<Interval> tau;  // dim nv

  private:
    std::shared_ptr<const Model> model_;
    InertiaUncertainty uncertainty_;
    IntervalKinematics kinematics_;
};

}  // namespace RAPTOR

#endif
