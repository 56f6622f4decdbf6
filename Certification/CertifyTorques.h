#ifndef RAPTOR_CERTIFY_TORQUES_H
#define RAPTOR_CERTIFY_TORQUES_H

#include "CertifyLimits.h"
#include "IntervalRnea.h"
#include "TorqueLimits.h"

namespace RAPTOR {

/// Certifies a TorqueLimits block, lower <= tau_j(t) <= upper for every t in [0, T] and every
/// joint with a finite bound, by IntervalRnea on time sub-intervals (q, q_d, q_dd in their
/// Bernstein hulls there; certify_over_time's subdivision and refinement, to
/// settings.torque_tolerance). worst.margin is a rigorous lower bound on the smallest distance
/// of a torque to its limit (N m), margin_attained an attained one; on a violation worst.value
/// is that margin at worst.time (certainly < 0). With `uncertainty` the proof holds for every
/// inertia in its ranges (a payload mass range, a fraction on every link).
FamilyCertificate certify_torques(const TorqueLimits& block, const Eigen::VectorXd& z,
                                  const CertifySettings& settings = {},
                                  const InertiaUncertainty& uncertainty = {});

}  // namespace RAPTOR

#endif
