#ifndef RAPTOR_MINIMIZE_POWER_H
#define RAPTOR_MINIMIZE_POWER_H

#include <memory>

#include "Costs.h"
#include "InverseDynamics.h"
#include "Regrid.h"

namespace RAPTOR {

/// Mechanical power of the joints, squared: f = sum_i sum_j (tau_j(t_i) q_d_j(t_i))^2. With
/// P = tau_j v_j: dP = v_j dtau_j + tau_j dv_j and
/// d2P = v_j d2tau_j + dtau_j dv_j^T + dv_j dtau_j^T + tau_j d2v_j; the v_j d2tau_j part goes
/// through the weighted inverse-dynamics Hessian.
class MinimizePower : public Costs {
  public:
    explicit MinimizePower(std::shared_ptr<InverseDynamics> dynamics);
    std::shared_ptr<Costs> on_grid(Regrid& grid) const override {
        std::shared_ptr<InverseDynamics> moved = grid.dynamics(dynamics);
        return moved ? std::make_shared<MinimizePower>(moved) : nullptr;
    }

    std::shared_ptr<InverseDynamics> dynamics;

  protected:
    void evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) override;

  private:
    Eigen::Array<VecX, 1, Eigen::Dynamic> weights_;
    VecX dP_;
};

}  // namespace RAPTOR

#endif
