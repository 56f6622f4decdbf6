#ifndef RAPTOR_TIME_SCALED_H
#define RAPTOR_TIME_SCALED_H

#include <memory>

#include "Trajectories.h"

namespace RAPTOR {

/// Makes the duration a decision variable of any trajectory. `path` is built on the normalized
/// span [0, 1] (its T is 1; any grid s_0 < ... < s_{N-1} in [0, 1]) and owns z_path; TimeScaled
/// runs it over [0, T] with T the last entry of z:
///   z = (z_path, T),  t_i = T s_i,
///   q(t_i) = p(s_i),  q_d(t_i) = p'(s_i) / T,  q_dd(t_i) = p''(s_i) / T^2,
/// where p', p'' are the path's own velocity and acceleration (per unit of s). So
///   dq_d/dT = -p'/T^2, dq_dd/dT = -2 p''/T^3, d2q_d/dT2 = 2 p'/T^3, d2q_dd/dT2 = 6 p''/T^4,
/// and the mixed entries are -(dp'/dz_path)/T^2 and -2 (dp''/dz_path)/T^3.
/// varLength = path->varLength + 1; duration_index() = path->varLength. After each compute,
/// T and tspan are those of that z (t_i = T s_i), so reports and the fine-grid check see real
/// times. Keep T away from 0 with a lower bound (Optimizer::z_lower); compute throws for T <= 0.
///
/// Every kinematics, dynamics, constraint and cost class works on it unchanged: they read q,
/// q_d, q_dd and their derivatives, which carry the T entries. Costs that weigh instants by a
/// time step fixed at construction (MinimizeJerk) refuse it; use MinimizeDurationAndEffort for a
/// time integral. A path with an initial velocity (ArmourBezierCurves' q_d0, q_dd0) takes them
/// per unit of s: pass q_d0 T and q_dd0 T^2 for a fixed T.
/// The path is owned by this trajectory: compute it through it.
class TimeScaled : public Trajectories {
  public:
    /// path: built with T = 1 (RaptorError otherwise, or when it already has a free duration
    /// or is null); duration: the T that tspan shows until the first compute (> 0).
    TimeScaled(std::shared_ptr<Trajectories> path, double duration);

    std::string name() const override { return "TimeScaled(" + path->name() + ")"; }
    /// tspan: real times within [0, T] of the last compute (its duration when not yet computed);
    /// the path moves to the normalized instants tspan / T, the duration entry stays z's.
    std::shared_ptr<Trajectories> on_grid(const VecX& tspan) const override;
    bool hessian_is_zero() const override { return false; }
    /// q = p(s) does not depend on T: its Hessian is the path's.
    bool position_hessian_is_zero() const override { return path->position_hessian_is_zero(); }
    std::vector<int> joint_dependencies(int j) const override;
    /// The path's at the same instance, and T.
    std::vector<int> instance_dependencies(int i, int j) const override;
    int duration_index() const override { return path->varLength; }

    /// T = z(duration_index()); RaptorError unless z has the right size and T > 0 is finite.
    double duration(const VecX& z) const;
    /// The normalized instants of a grid of real times: tspan / tspan(last) (for a problem's
    /// build_on_grid, which receives real times spanning [0, T]).
    static VecX normalized(const VecX& tspan);
    /// z = (z_path, T).
    VecX join(const VecX& z_path, double duration) const;

    std::shared_ptr<Trajectories> path;

  protected:
    void compute_grid(const VecX& z, bool compute_derivatives, bool compute_hessian) override;
    /// Single-time evaluation only (the grid goes through compute_grid).
    void evaluate(const VecX& z, double t, VecX& q, VecX& q_d, VecX& q_dd, MatX* pq, MatX* pq_d,
                  MatX* pq_dd, MatX* hq, MatX* hq_d, MatX* hq_dd) const override;

  private:
    /// z(duration_index()), RaptorError unless > 0 (z's size and finiteness already checked).
    double positive_duration(const VecX& z) const;

    VecX path_z_;
    VecX normalized_tspan_;
};

}  // namespace RAPTOR

#endif
