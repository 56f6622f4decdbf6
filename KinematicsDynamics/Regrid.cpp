#include "Regrid.h"

#include <algorithm>
#include <cmath>

namespace RAPTOR {

Regrid::Regrid(VecX tspan) : tspan_(std::move(tspan)) {
    if (tspan_.size() < 1) {
        throw RaptorError("Regrid: the new grid is empty");
    }
}

std::shared_ptr<Trajectories> Regrid::trajectory(const std::shared_ptr<Trajectories>& old) {
    if (!old) {
        return nullptr;
    }
    const auto found = trajectories_.find(old.get());
    if (found != trajectories_.end()) {
        return found->second;
    }
    std::shared_ptr<Trajectories> moved = old->on_grid(tspan_);
    trajectories_[old.get()] = moved;
    return moved;
}

std::shared_ptr<InverseDynamics> Regrid::dynamics(const std::shared_ptr<InverseDynamics>& old) {
    if (!old) {
        return nullptr;
    }
    const auto found = dynamics_.find(old.get());
    if (found != dynamics_.end()) {
        return found->second;
    }
    std::shared_ptr<InverseDynamics> moved;
    if (std::shared_ptr<Trajectories> traj = trajectory(old->traj)) {
        moved = std::make_shared<InverseDynamics>(old->model, traj);
        moved->set_num_threads(old->num_threads());
    }
    dynamics_[old.get()] = moved;
    return moved;
}

int Regrid::instance(const Trajectories& old, int i) const {
    if (i < 0 || i >= old.N) {
        return -1;
    }
    const double t = old.tspan(i);
    const double tolerance = 1e-9 * std::max(1.0, std::abs(old.T));
    const double* begin = tspan_.data();
    const double* end = begin + tspan_.size();
    // The first time >= t - tolerance; repeated times (a TrajectoryGroup): the first of them.
    const double* at = std::lower_bound(begin, end, t - tolerance);
    if (at != end && std::abs(*at - t) <= tolerance) {
        return static_cast<int>(at - begin);
    }
    return -1;
}

std::vector<int> Regrid::instances(const Trajectories& old, const std::vector<int>& indices) const {
    std::vector<int> out;
    for (int i : indices) {
        const int k = instance(old, i);
        if (k < 0) {
            return {};
        }
        out.push_back(k);
    }
    return out;
}

std::shared_ptr<Trajectories> Regrid::trajectory_at(const Trajectories& old,
                                                    const std::vector<int>& indices) {
    std::vector<double> times;
    for (int i : indices) {
        times.push_back(old.tspan(i));
    }
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    return old.on_grid(
        Eigen::Map<const VecX>(times.data(), static_cast<Eigen::Index>(times.size())));
}

}  // namespace RAPTOR
