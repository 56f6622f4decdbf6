#ifndef RAPTOR_COSTS_H
#define RAPTOR_COSTS_H

#include <Eigen/Dense>
#include <memory>
#include <string>

#include "EvaluationCache.h"
#include "Utils.h"

namespace RAPTOR {

/// A cost term f(z). Results (filled by compute(z, compute_derivatives, compute_hessian)):
///   f       scalar
///   grad_f  dim varLength
///   hess_f  varLength x varLength (both triangles)
/// Same caching rule as the other computing classes.
class Regrid;

class Costs {
  public:
    Costs(std::string name, int varLength);
    virtual ~Costs() = default;

    void compute(const VecX& z, bool compute_derivatives = true, bool compute_hessian = false);

    /// This cost's counterpart on another time grid of the same span (same model, targets and
    /// weights; shared dynamics through `grid`), for Optimizer::solve's repairs: a sum over the
    /// instances becomes the sum over the new ones. nullptr (the default) when it cannot be
    /// rebuilt: the repair then keeps it as it is (a cost is a function of z, valid on any
    /// grid; it still evaluates its own trajectory). Every library cost overrides it.
    virtual std::shared_ptr<Costs> on_grid(Regrid& grid) const;

    std::string name;
    int varLength = 0;
    double f = 0.0;
    VecX grad_f;
    MatX hess_f;

  protected:
    /// Fill f, grad_f when asked, hess_f when asked. grad_f and hess_f are set to zero before
    /// every call that asks for them, so a cost may assign them or add into them (+=).
    virtual void evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) = 0;

  private:
    EvaluationCache cache_;
};

}  // namespace RAPTOR

#endif
