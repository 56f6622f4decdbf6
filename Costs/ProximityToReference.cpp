#include "ProximityToReference.h"

#include <cmath>

namespace RAPTOR {

namespace {

VecX checked_reference(const VecX& reference, const VecX& weights) {
    const std::string who = "ProximityToReference";
    if (reference.size() == 0 || weights.size() != reference.size()) {
        throw RaptorError(who + ": reference has dim " + std::to_string(reference.size()) +
                          " and weights dim " + std::to_string(weights.size()) +
                          ": they must be equal and > 0");
    }
    for (Eigen::Index k = 0; k < reference.size(); k++) {
        if (!std::isfinite(reference(k)) || !std::isfinite(weights(k)) || weights(k) < 0.0) {
            throw RaptorError(who + ": entry " + std::to_string(k) + ": reference " +
                              to_string(reference(k)) + ", weight " + to_string(weights(k)) +
                              " (need finite values and weights >= 0)");
        }
    }
    return reference;
}

}  // namespace

ProximityToReference::ProximityToReference(VecX reference_in, VecX weights_in)
    : Costs("ProximityToReference", static_cast<int>(reference_in.size())),
      reference(checked_reference(reference_in, weights_in)),
      weights(std::move(weights_in)) {}

void ProximityToReference::evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) {
    const VecX difference = z - reference;
    f = weights.dot(difference.cwiseAbs2());
    if (compute_derivatives) {
        grad_f = 2.0 * weights.cwiseProduct(difference);
    }
    if (compute_hessian) {
        hess_f.diagonal() = 2.0 * weights;
    }
}

}  // namespace RAPTOR
