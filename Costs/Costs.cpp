#include "Costs.h"

namespace RAPTOR {

std::shared_ptr<Costs> Costs::on_grid(Regrid&) const {
    return nullptr;
}

Costs::Costs(std::string name_in, int varLength_in)
    : name(std::move(name_in)), varLength(varLength_in) {
    if (varLength < 1) {
        throw RaptorError(name + ": varLength = " + std::to_string(varLength) + ", expected >= 1");
    }
    grad_f = VecX::Zero(varLength);
    hess_f = MatX::Zero(varLength, varLength);
}

void Costs::compute(const VecX& z, bool compute_derivatives, bool compute_hessian) {
    check_decision_vector(name, "compute", z, varLength);
    compute_derivatives = compute_derivatives || compute_hessian;
    const int level = EvaluationCache::order(compute_derivatives, compute_hessian);
    if (cache_.up_to_date(z, level)) {
        return;
    }
    // Zeroed before every call that asks for them: a cost may add into grad_f and hess_f.
    if (compute_derivatives) {
        grad_f.setZero();
    }
    if (compute_hessian) {
        hess_f.setZero();
    }
    evaluate(z, compute_derivatives, compute_hessian);
    cache_.store(z, level);
}

}  // namespace RAPTOR
