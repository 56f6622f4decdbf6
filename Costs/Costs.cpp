#include "Costs.h"

namespace RAPTOR {

Costs::Costs(std::string name_in, int varLength_in)
    : name(std::move(name_in)), varLength(varLength_in) {
    if (varLength < 1) {
        throw RaptorError(name + ": varLength = " + std::to_string(varLength) + ", expected >= 1");
    }
    grad_f = VecX::Zero(varLength);
    hess_f = MatX::Zero(varLength, varLength);
}

void Costs::compute(const VecX& z, bool compute_derivatives, bool compute_hessian) {
    if (z.size() != varLength || !z.allFinite()) {
        check_size(name + "::compute", "z", z.size(), varLength);
        check_finite(name + "::compute", "z", z);
    }
    compute_derivatives = compute_derivatives || compute_hessian;
    const int level = compute_hessian ? 3 : (compute_derivatives ? 2 : 1);
    if (cached_level_ >= level && z == cached_z_) {
        return;
    }
    cached_level_ = 0;
    if (compute_hessian) {
        hess_f.setZero();
    }
    evaluate(z, compute_derivatives, compute_hessian);
    cached_z_ = z;
    cached_level_ = level;
}

}  // namespace RAPTOR
