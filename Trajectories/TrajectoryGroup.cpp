#include "TrajectoryGroup.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace RAPTOR {

namespace {

const std::vector<std::shared_ptr<Trajectories>>& checked(
    const std::vector<std::shared_ptr<Trajectories>>& members) {
    if (members.empty()) {
        throw RaptorError("TrajectoryGroup: no members");
    }
    for (size_t m = 0; m < members.size(); m++) {
        if (!members[m]) {
            throw RaptorError("TrajectoryGroup: member " + std::to_string(m) + " is null");
        }
        if (members[m]->duration_index() >= 0) {
            throw RaptorError("TrajectoryGroup: member " + std::to_string(m) + " (" +
                              members[m]->name() +
                              ") has a free duration; the group's time offsets are fixed (wrap "
                              "the whole group in TimeScaled instead)");
        }
        if (members[m]->Nact != members[0]->Nact) {
            throw RaptorError("TrajectoryGroup: member " + std::to_string(m) +
                              " has Nact = " + std::to_string(members[m]->Nact) +
                              ", member 0 has " + std::to_string(members[0]->Nact));
        }
    }
    return members;
}

int total_var_length(const std::vector<std::shared_ptr<Trajectories>>& members) {
    int total = 0;
    for (const auto& member : checked(members)) {
        total += member->varLength;
    }
    return total;
}

Eigen::VectorXd joined_grid(const std::vector<std::shared_ptr<Trajectories>>& members) {
    int N = 0;
    for (const auto& member : checked(members)) {
        N += member->N;
    }
    Eigen::VectorXd tspan(N);
    double offset = 0.0;
    int i = 0;
    for (const auto& member : members) {
        tspan.segment(i, member->N) = member->tspan.array() + offset;
        i += member->N;
        offset += member->T;
    }
    return tspan;
}

}  // namespace

TrajectoryGroup::TrajectoryGroup(const std::vector<std::shared_ptr<Trajectories>>& members_in)
    : Trajectories(total_var_length(members_in), joined_grid(members_in),
                   checked(members_in)[0]->Nact, true),
      members(members_in) {
    double time = 0.0;
    int z_offset = 0, instance = 0;
    for (const auto& member : members) {
        time_offsets.push_back(time);
        z_offsets.push_back(z_offset);
        instance_offsets.push_back(instance);
        member_z_.push_back(VecX::Zero(member->varLength));
        time += member->T;
        z_offset += member->varLength;
        instance += member->N;
    }
}

bool TrajectoryGroup::hessian_is_zero() const {
    for (const auto& member : members) {
        if (!member->hessian_is_zero()) {
            return false;
        }
    }
    return true;
}

std::vector<int> TrajectoryGroup::joint_dependencies(int j) const {
    std::vector<int> out;
    for (size_t m = 0; m < members.size(); m++) {
        for (int k : members[m]->joint_dependencies(j)) {
            out.push_back(z_offsets[m] + k);
        }
    }
    return out;
}

std::shared_ptr<Trajectories> TrajectoryGroup::on_grid(const VecX& tspan_in) const {
    const size_t M = members.size();
    const double eps = 1e-9 * std::max(1.0, T);
    std::vector<std::vector<double>> local(M);
    size_t m = 0;
    for (Eigen::Index i = 0; i < tspan_in.size(); i++) {
        const double t = tspan_in(i);
        if (i > 0 && !(t >= tspan_in(i - 1))) {
            throw RaptorError("TrajectoryGroup::on_grid: tspan is not non-decreasing at " +
                              std::to_string(i));
        }
        while (m + 1 < M && t > time_offsets[m] + members[m]->T + eps) {
            m++;
        }
        // The joining time repeated: the second one starts the next member, as in the group's
        // own grid.
        const double end = time_offsets[m] + members[m]->T;
        if (m + 1 < M && !local[m].empty() && std::abs(t - end) <= eps &&
            std::abs(time_offsets[m] + local[m].back() - t) <= eps) {
            m++;
        }
        local[m].push_back(std::min(std::max(t - time_offsets[m], 0.0), members[m]->T));
    }
    std::vector<std::shared_ptr<Trajectories>> moved(M);
    for (size_t k = 0; k < M; k++) {
        if (local[k].empty()) {
            return nullptr;
        }
        moved[k] = members[k]->on_grid(
            Eigen::Map<const VecX>(local[k].data(), static_cast<Eigen::Index>(local[k].size())));
        if (!moved[k]) {
            return nullptr;
        }
    }
    return std::make_shared<TrajectoryGroup>(moved);
}

void TrajectoryGroup::compute_grid(const VecX& z, bool compute_derivatives, bool compute_hessian) {
    for (size_t m = 0; m < members.size(); m++) {
        Trajectories& member = *members[m];
        const int zo = z_offsets[m], len = member.varLength;
        member_z_[m] = z.segment(zo, len);
        try {
            member.compute(member_z_[m], compute_derivatives, compute_hessian);
        } catch (const DecisionVectorError& e) {
            throw e.restated(member_where(m), zo);
        }
        for (int k = 0; k < member.N; k++) {
            const int i = instance_offsets[m] + k;
            q(i) = member.q(k);
            q_d(i) = member.q_d(k);
            q_dd(i) = member.q_dd(k);
            if (compute_derivatives) {
                pq_pz(i).middleCols(zo, len) = member.pq_pz(k);
                pq_d_pz(i).middleCols(zo, len) = member.pq_d_pz(k);
                pq_dd_pz(i).middleCols(zo, len) = member.pq_dd_pz(k);
            }
            if (compute_hessian && !member.hessian_is_zero()) {
                for (int j = 0; j < Nact; j++) {
                    pq_pz_pz(j, i).block(zo, zo, len, len) = member.pq_pz_pz(j, k);
                    pq_d_pz_pz(j, i).block(zo, zo, len, len) = member.pq_d_pz_pz(j, k);
                    pq_dd_pz_pz(j, i).block(zo, zo, len, len) = member.pq_dd_pz_pz(j, k);
                }
            }
        }
    }
}

void TrajectoryGroup::evaluate(const VecX& z, double t, VecX& q_out, VecX& q_d_out, VecX& q_dd_out,
                               MatX* pq, MatX*, MatX*, MatX*, MatX*, MatX*) const {
    if (pq != nullptr) {
        throw std::logic_error("TrajectoryGroup::evaluate computes no derivatives");
    }
    // The first member whose interval holds t (times past the end go to the last member).
    size_t m = 0;
    while (m + 1 < members.size() && t > time_offsets[m] + members[m]->T) {
        m++;
    }
    try {
        members[m]->compute(z.segment(z_offsets[m], members[m]->varLength), t - time_offsets[m],
                            q_out, q_d_out, q_dd_out);
    } catch (const DecisionVectorError& e) {
        throw e.restated(member_where(m), z_offsets[m]);
    }
}

std::string TrajectoryGroup::member_where(size_t m) const {
    return "TrajectoryGroup::compute: member " + std::to_string(m) + ", z(" +
           std::to_string(z_offsets[m]) + ".." +
           std::to_string(z_offsets[m] + members[m]->varLength - 1) + ")";
}

}  // namespace RAPTOR
