#ifndef RAPTOR_TRAJECTORY_GROUP_H
#define RAPTOR_TRAJECTORY_GROUP_H

#include <memory>
#include <vector>

#include "Trajectories.h"

namespace RAPTOR {

/// Several trajectories of the same joints joined end to end in time: member m runs over
/// [t_m, t_m + T_m] with t_m = T_0 + ... + T_{m-1}, and owns the slice
/// z[o_m .. o_m + varLength_m - 1] of z, o_m = varLength_0 + ... + varLength_{m-1}.
/// The grid is the members' grids, shifted, one after the other: N = sum N_m. Where two members
/// meet, the joining time appears twice (the end of one, the start of the next); continuity
/// there is the user's choice of constraint. varLength = sum varLength_m; Jacobian columns
/// outside a member's slice are zero, and its Hessians sit in its diagonal block.
/// The members are owned by the group: compute them through it.
class TrajectoryGroup : public Trajectories {
  public:
    explicit TrajectoryGroup(const std::vector<std::shared_ptr<Trajectories>>& members);

    std::string name() const override { return "TrajectoryGroup"; }
    /// tspan non-decreasing within [0, sum T_m]: each instant goes to the member whose span holds
    /// it (a time repeated where two members meet: one to each, as in the group's own grid);
    /// nullptr when a member would get no instant or cannot move.
    std::shared_ptr<Trajectories> on_grid(const VecX& tspan) const override;
    bool hessian_is_zero() const override;
    std::vector<int> joint_dependencies(int j) const override;

    std::vector<std::shared_ptr<Trajectories>> members;
    /// dim members.size(): start time t_m, first z index o_m and first grid index of each.
    std::vector<double> time_offsets;
    std::vector<int> z_offsets;
    std::vector<int> instance_offsets;

  protected:
    void compute_grid(const VecX& z, bool compute_derivatives, bool compute_hessian) override;
    /// Single-time evaluation only (the grid goes through compute_grid).
    void evaluate(const VecX& z, double t, VecX& q, VecX& q_d, VecX& q_dd, MatX* pq, MatX* pq_d,
                  MatX* pq_dd, MatX* hq, MatX* hq_d, MatX* hq_dd) const override;

  private:
    /// "TrajectoryGroup::compute: member m, z(a..b)": an error of member m restated in the
    /// group's terms (DecisionVectorError::restated adds the offset to the index).
    std::string member_where(size_t m) const;

    std::vector<VecX> member_z_;
};

}  // namespace RAPTOR

#endif
