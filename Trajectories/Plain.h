#ifndef RAPTOR_PLAIN_H
#define RAPTOR_PLAIN_H

#include "Trajectories.h"

namespace RAPTOR {

/// A single configuration, for inverse kinematics: z is q itself at one instant (N = 1,
/// tspan = {0}), with zero velocity and acceleration. varLength = Nact; pq_pz(0) = identity.
class Plain : public Trajectories {
  public:
    explicit Plain(int Nact);

    std::string name() const override { return "Plain"; }
    /// Its one instant t = 0 only (a configuration has nothing between instants).
    std::shared_ptr<Trajectories> on_grid(const VecX& tspan) const override {
        return copy_on_grid(*this, tspan);
    }
    bool hessian_is_zero() const override { return true; }
    std::vector<int> joint_dependencies(int j) const override { return {j}; }

  protected:
    void evaluate(const VecX& z, double t, VecX& q, VecX& q_d, VecX& q_dd, MatX* pq, MatX* pq_d,
                  MatX* pq_dd, MatX* hq, MatX* hq_d, MatX* hq_dd) const override;
};

}  // namespace RAPTOR

#endif
