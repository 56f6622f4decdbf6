#ifndef RAPTOR_REGRID_H
#define RAPTOR_REGRID_H

#include <map>
#include <memory>
#include <vector>

#include "InverseDynamics.h"
#include "Trajectories.h"

namespace RAPTOR {

/// A change of time grid, handed to the blocks' on_grid hooks when a problem is rebuilt on other
/// instants of the same span (Optimizer::solve's fine-grid verification and its repairs). It
/// maps what blocks share, once each, so that blocks that shared a trajectory or an
/// InverseDynamics object on the old grid share its counterpart on the new one:
///   trajectory(old)  old->on_grid(tspan), made once per old trajectory;
///   dynamics(old)    an InverseDynamics on trajectory(old->traj), same model and threads;
///   instance(old, i) where the old grid's instance i lies in the new grid (same time), or -1.
/// The new grid must hold every instant a pinned block needs (a goal at t = T); blocks whose
/// instants it does not hold build on a trajectory of their own (trajectory_at).
class Regrid {
  public:
    /// tspan: the new instants, increasing (non-decreasing for a TrajectoryGroup).
    explicit Regrid(VecX tspan);

    const VecX& tspan() const { return tspan_; }

    /// old's counterpart on tspan (nullptr when old's class cannot move: no on_grid).
    std::shared_ptr<Trajectories> trajectory(const std::shared_ptr<Trajectories>& old);
    /// old's counterpart: an InverseDynamics of the same model on trajectory(old->traj), with
    /// old's thread count (nullptr when the trajectory cannot move).
    std::shared_ptr<InverseDynamics> dynamics(const std::shared_ptr<InverseDynamics>& old);
    /// The index in tspan of the time of old's instance i (within 1e-9 of the span), or -1.
    int instance(const Trajectories& old, int i) const;
    /// instance() of each; empty when one of them is -1.
    std::vector<int> instances(const Trajectories& old, const std::vector<int>& indices) const;
    /// old's counterpart on exactly the times of old's instances `indices` (not shared): for a
    /// block pinned to instants the new grid does not hold.
    static std::shared_ptr<Trajectories> trajectory_at(const Trajectories& old,
                                                       const std::vector<int>& indices);

  private:
    VecX tspan_;
    std::map<const Trajectories*, std::shared_ptr<Trajectories>> trajectories_;
    std::map<const InverseDynamics*, std::shared_ptr<InverseDynamics>> dynamics_;
};

}  // namespace RAPTOR

#endif
