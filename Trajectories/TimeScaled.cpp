#include "TimeScaled.h"

#include <cmath>
#include <stdexcept>

namespace RAPTOR {

namespace {

const std::shared_ptr<Trajectories>& checked_path(const std::shared_ptr<Trajectories>& path,
                                                  double duration) {
    if (!path) {
        throw RaptorError("TimeScaled: path is null");
    }
    if (path->duration_index() >= 0) {
        throw RaptorError("TimeScaled: the path " + path->name() + " already has a free duration");
    }
    if (std::abs(path->T - 1.0) > 1e-12 || path->tspan(0) < 0.0) {
        throw RaptorError("TimeScaled: the path " + path->name() +
                          " must be built on the normalized span [0, 1] (its T is " +
                          to_string(path->T) + ", its first time " + to_string(path->tspan(0)) +
                          "): build it with T = 1");
    }
    if (!(duration > 0.0) || !std::isfinite(duration)) {
        throw RaptorError("TimeScaled: duration = " + to_string(duration) +
                          ", expected a finite T > 0");
    }
    return path;
}

}  // namespace

TimeScaled::TimeScaled(std::shared_ptr<Trajectories> path_in, double duration)
    // Each argument checks the path: their evaluation order is unspecified. Repeated times (a
    // TrajectoryGroup path) stay repeated.
    : Trajectories(checked_path(path_in, duration)->varLength + 1,
                   checked_path(path_in, duration)->tspan * duration,
                   checked_path(path_in, duration)->Nact, true),
      path(std::move(path_in)) {
    path_z_ = VecX::Zero(path->varLength);
    normalized_tspan_ = path->tspan;
}

std::vector<int> TimeScaled::joint_dependencies(int j) const {
    std::vector<int> out = path->joint_dependencies(j);
    out.push_back(path->varLength);
    return out;
}

std::vector<int> TimeScaled::instance_dependencies(int i, int j) const {
    std::vector<int> out = path->instance_dependencies(i, j);
    out.push_back(path->varLength);
    return out;
}

double TimeScaled::duration(const VecX& z) const {
    check_decision_vector(z, "compute");
    return positive_duration(z);
}

double TimeScaled::positive_duration(const VecX& z) const {
    const double duration = z(path->varLength);
    if (!(duration > 0.0)) {
        throw RaptorError(name() + "::compute: the duration z(" + std::to_string(path->varLength) +
                          ") = " + to_string(duration) +
                          " must be > 0 (bound it below through Optimizer::z_lower)");
    }
    return duration;
}

VecX TimeScaled::normalized(const VecX& tspan) {
    if (tspan.size() < 1 || !(tspan(tspan.size() - 1) > 0.0)) {
        throw RaptorError("TimeScaled::normalized: the grid must end at a time > 0");
    }
    return tspan / tspan(tspan.size() - 1);
}

std::shared_ptr<Trajectories> TimeScaled::on_grid(const VecX& tspan_in) const {
    // T is the duration of the last compute (the solution's, when the optimizer asks).
    const VecX s = (tspan_in / T).cwiseMin(1.0);
    std::shared_ptr<Trajectories> moved = path->on_grid(s);
    if (!moved) {
        return nullptr;
    }
    return std::make_shared<TimeScaled>(std::move(moved), T);
}

VecX TimeScaled::join(const VecX& z_path, double duration) const {
    check_size("TimeScaled::join", "z_path", z_path.size(), path->varLength);
    VecX z(varLength);
    z << z_path, duration;
    return z;
}

void TimeScaled::compute_grid(const VecX& z, bool compute_derivatives, bool compute_hessian) {
    const int n = path->varLength;
    const double duration_now = positive_duration(z);  // compute() has checked z
    path_z_ = z.head(n);
    try {
        path->compute(path_z_, compute_derivatives, compute_hessian);
    } catch (const DecisionVectorError& e) {
        throw e.restated(name() + "::compute: path, z(0.." + std::to_string(n - 1) + ")", 0);
    }
    T = duration_now;
    tspan = normalized_tspan_ * duration_now;
    const double r1 = 1.0 / duration_now, r2 = r1 * r1, r3 = r2 * r1, r4 = r2 * r2;
    const bool path_hessian = compute_hessian && !path->hessian_is_zero();
    for (int i = 0; i < N; i++) {
        const VecX &p = path->q(i), &p_s = path->q_d(i), &p_ss = path->q_dd(i);
        q(i) = p;
        q_d(i) = p_s * r1;
        q_dd(i) = p_ss * r2;
        if (!compute_derivatives) {
            continue;
        }
        pq_pz(i).leftCols(n) = path->pq_pz(i);
        pq_d_pz(i).leftCols(n) = path->pq_d_pz(i) * r1;
        pq_d_pz(i).col(n) = -p_s * r2;
        pq_dd_pz(i).leftCols(n) = path->pq_dd_pz(i) * r2;
        pq_dd_pz(i).col(n) = -2.0 * p_ss * r3;
        if (!compute_hessian) {
            continue;
        }
        for (int j = 0; j < Nact; j++) {
            MatX &Hq = pq_pz_pz(j, i), &Hv = pq_d_pz_pz(j, i), &Ha = pq_dd_pz_pz(j, i);
            if (path_hessian) {
                Hq.topLeftCorner(n, n) = path->pq_pz_pz(j, i);
                Hv.topLeftCorner(n, n) = path->pq_d_pz_pz(j, i) * r1;
                Ha.topLeftCorner(n, n) = path->pq_dd_pz_pz(j, i) * r2;
            }
            Hv.col(n).head(n) = -path->pq_d_pz(i).row(j).transpose() * r2;
            Hv.row(n).head(n) = Hv.col(n).head(n).transpose();
            Hv(n, n) = 2.0 * p_s(j) * r3;
            Ha.col(n).head(n) = -2.0 * path->pq_dd_pz(i).row(j).transpose() * r3;
            Ha.row(n).head(n) = Ha.col(n).head(n).transpose();
            Ha(n, n) = 6.0 * p_ss(j) * r4;
        }
    }
}

void TimeScaled::evaluate(const VecX& z, double t, VecX& q_out, VecX& q_d_out, VecX& q_dd_out,
                          MatX* pq, MatX*, MatX*, MatX*, MatX*, MatX*) const {
    if (pq != nullptr) {
        throw std::logic_error("TimeScaled::evaluate computes no derivatives");
    }
    const double duration_now = duration(z);
    path->compute(z.head(path->varLength), t / duration_now, q_out, q_d_out, q_dd_out);
    q_d_out /= duration_now;
    q_dd_out /= duration_now * duration_now;
}

}  // namespace RAPTOR
