#ifndef RAPTOR_TORQUE_LIMITS_H
#define RAPTOR_TORQUE_LIMITS_H

#include <memory>

#include "Constraints.h"
#include "InverseDynamics.h"
#include "Regrid.h"

namespace RAPTOR {

/// lower_j <= tau_j(t_i) <= upper_j at every time instance, with tau from InverseDynamics
/// (RNEA with damping, armature and friction). Joints with two infinite bounds get no rows.
/// Row order: instance by instance, bounded joints in order. The Jacobian pattern of torque j
/// is the trajectory dependencies of the joints on j's branch (its ancestors and its subtree).
/// weighted_hessian uses InverseDynamics::weighted_hessian (the weighted RNEA Hessian).
class TorqueLimits : public Constraints {
  public:
    /// Share an InverseDynamics object with other blocks (a torque cost) to compute it once.
    TorqueLimits(std::shared_ptr<InverseDynamics> dynamics, const VecX& lower, const VecX& upper);
    /// Symmetric limits |tau_j| <= limit_j.
    TorqueLimits(std::shared_ptr<InverseDynamics> dynamics, const VecX& limit);

    std::string row_description(int k) const override;
    int row_instance(int k) const override { return rows[k].first; }
    void weighted_hessian(const VecX& z, const VecX& lambda, MatX& H) override;
    /// On the counterpart of its InverseDynamics (shared with the other blocks that share it).
    std::shared_ptr<Constraints> on_grid(Regrid& grid) const override;

    std::shared_ptr<InverseDynamics> dynamics;
    VecX lower, upper;
    std::vector<std::pair<int, int>> rows;  // (instance, joint)

  protected:
    void evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) override;
    void fill_bounds() override;

  private:
    Eigen::Array<VecX, 1, Eigen::Dynamic> lambda_per_instance_;
};

/// 0.1's name of Model::coupled_dofs (the joints whose motion can change joint j's torque);
/// kept until 0.3 (CHANGELOG.md).
[[deprecated("use model.coupled_dofs(j)")]] inline std::vector<int> torque_support(
    const Model& model, int j) {
    return model.coupled_dofs(j);
}

}  // namespace RAPTOR

#endif
