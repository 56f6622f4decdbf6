#ifndef RAPTOR_CERTIFY_H
#define RAPTOR_CERTIFY_H

#include <string>
#include <vector>

#include "CertifyLimits.h"
#include "Optimizer.h"

namespace RAPTOR {

/// certify()'s answer for a whole problem: one family per block and quantity, in the order the
/// blocks were added.
struct CertificationReport {
    std::vector<FamilyCertificate> families;
    double duration = 0.0;  // s: the T that "all t in [0, T]" means
    int subintervals = 0;   // summed over the families
    double seconds = 0.0;   // wall time of certify()
    /// Every family certified.
    bool certified() const;
    int count(Verdict verdict) const;
    /// "certified: JointLimits position, VelocityLimits velocity hold for all t in [0, 1] s (412
    /// sub-intervals, 2.4 ms)" and, on further lines, what was violated or left undecided.
    std::string summary() const;
};

/// Certifies a problem's solution z for every t in [0, T] (Certification/README.md): the limit
/// blocks (JointLimits, VelocityLimits, AccelerationLimits, TrajectoryLimits, ControlPointLimits:
/// exactly those classes) on their trajectories' polynomial pieces (certify_limits); every other
/// block is a family `rows`, Undecided with the reason (no interval method for it yet: its rows
/// are checked at samples only). RaptorError when z does not have the problem's size.
CertificationReport certify(const Optimizer& problem, const Eigen::VectorXd& z,
                            const CertifySettings& settings = {});

}  // namespace RAPTOR

#endif
