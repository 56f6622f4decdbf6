#ifndef RAPTOR_MINIMIZE_TORQUE_H
#define RAPTOR_MINIMIZE_TORQUE_H

#include <memory>

#include "Costs.h"
#include "InverseDynamics.h"
#include "Regrid.h"

namespace RAPTOR {

/// f = sum_i |tau(t_i)|^2 over the grid. Gradient 2 sum ptau_pz^T tau; Hessian
/// 2 sum (ptau_pz^T ptau_pz) + the weighted inverse-dynamics Hessian with weights 2 tau(t_i).
class MinimizeTorque : public Costs {
  public:
    explicit MinimizeTorque(std::shared_ptr<InverseDynamics> dynamics);
    std::shared_ptr<Costs> on_grid(Regrid& grid) const override {
        std::shared_ptr<InverseDynamics> moved = grid.dynamics(dynamics);
        return moved ? std::make_shared<MinimizeTorque>(moved) : nullptr;
    }

    std::shared_ptr<InverseDynamics> dynamics;

  protected:
    void evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) override;

  private:
    Eigen::Array<VecX, 1, Eigen::Dynamic> weights_;
};

}  // namespace RAPTOR

#endif
