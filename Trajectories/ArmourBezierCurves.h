#ifndef RAPTOR_ARMOUR_BEZIER_CURVES_H
#define RAPTOR_ARMOUR_BEZIER_CURVES_H

#include "Trajectories.h"

namespace RAPTOR {

/// The quintic Bezier trajectory of the ARMOUR planner: it starts at a given state
/// (q0, q_d0, q_dd0) and comes to rest at a free end point. With s = t / T the control points
/// of joint j are
///   P0 = q0, P1 = q0 + T/5 q_d0, P2 = q0 + 2T/5 q_d0 + T^2/20 q_dd0, P3 = P4 = P5 = z[j],
/// which gives q(0) = q0, q_d(0) = q_d0, q_dd(0) = q_dd0, q(T) = z, q_d(T) = q_dd(T) = 0.
/// z is the final position of every joint: varLength = Nact. Affine in z: Hessians are zero.
class ArmourBezierCurves : public Trajectories {
  public:
    ArmourBezierCurves(double T, int N, int Nact, TimeDiscretization discretization, const VecX& q0,
                       const VecX& q_d0, const VecX& q_dd0);
    /// T is the last time of tspan.
    ArmourBezierCurves(const VecX& tspan, int Nact, const VecX& q0, const VecX& q_d0,
                       const VecX& q_dd0);

    std::string name() const override { return "ArmourBezierCurves"; }
    std::shared_ptr<Trajectories> on_grid(const VecX& tspan) const override {
        return copy_on_grid(*this, tspan);
    }
    bool hessian_is_zero() const override { return true; }
    std::vector<int> joint_dependencies(int j) const override { return {j}; }

    /// The box of end points that keeps every joint within [q_lower, q_upper] and |q_d| <=
    /// velocity at `samples` uniform instants of [0, T]: joint j moves affinely in z_j alone, so
    /// each limit at each instant bounds z_j to an interval, and their intersection is exact on
    /// those instants (from rest it is |z_j - q0_j| <= velocity_j T / 1.875, the smoothstep's
    /// peak rate). Instants where z_j has no effect (t = 0) are skipped; an empty interval
    /// comes back with lower > upper. For starting points and bounds on z; infinite limits give
    /// infinite sides.
    std::pair<VecX, VecX> limit_box(const VecX& q_lower, const VecX& q_upper, const VecX& velocity,
                                    int samples = 1000) const;

    /// The fixed initial state, dim Nact each.
    VecX q0, q_d0, q_dd0;

  protected:
    void evaluate(const VecX& z, double t, VecX& q, VecX& q_d, VecX& q_dd, MatX* pq, MatX* pq_d,
                  MatX* pq_dd, MatX* hq, MatX* hq_d, MatX* hq_dd) const override;

  private:
    void set_initial_state(const VecX& q0, const VecX& q_d0, const VecX& q_dd0);
};

}  // namespace RAPTOR

#endif
