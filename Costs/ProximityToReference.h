#ifndef RAPTOR_PROXIMITY_TO_REFERENCE_H
#define RAPTOR_PROXIMITY_TO_REFERENCE_H

#include <memory>

#include "Costs.h"
#include "Regrid.h"

namespace RAPTOR {

/// Stay near a known decision vector: f = sum_k w_k (z_k - r_k)^2, with the reference r and
/// the weights w (both dim varLength; w_k >= 0, zero leaves z_k free, such as TimeScaled's
/// duration). grad_f = 2 w .* (z - r), hess_f = diag(2 w), constant. A function of z alone, so
/// it is the same on any time grid (on_grid gives a copy). The motion planner's minimum-time
/// stage keeps its path near the checked one with it (MotionPlannerSettings::
/// duration_proximity_weight).
class ProximityToReference : public Costs {
  public:
    ProximityToReference(VecX reference, VecX weights);
    std::shared_ptr<Costs> on_grid(Regrid&) const override {
        return std::make_shared<ProximityToReference>(reference, weights);
    }

    const VecX reference;  // dim varLength
    const VecX weights;    // dim varLength

  protected:
    void evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) override;
};

}  // namespace RAPTOR

#endif
