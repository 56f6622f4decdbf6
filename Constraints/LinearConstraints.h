#ifndef RAPTOR_LINEAR_CONSTRAINTS_H
#define RAPTOR_LINEAR_CONSTRAINTS_H

#include "Constraints.h"

namespace RAPTOR {

/// lower <= A z <= upper. The Jacobian is A; its pattern is the structural nonzeros of A as
/// given (entries that are exactly zero in A are left out); the Hessian is zero.
class LinearConstraints : public Constraints {
  public:
    LinearConstraints(const MatX& A, const VecX& lower, const VecX& upper,
                      std::string name = "LinearConstraints");

    void weighted_hessian(const VecX& z, const VecX& lambda, MatX& H) override;
    /// Rows on z alone: the same rows on any grid.
    std::shared_ptr<Constraints> on_grid(Regrid&) const override {
        return std::make_shared<LinearConstraints>(A, lower, upper, name);
    }

    MatX A;
    VecX lower, upper;

  protected:
    void evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) override;
    void fill_bounds() override;
};

}  // namespace RAPTOR

#endif
