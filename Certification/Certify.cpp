#include "Certify.h"

#include <chrono>
#include <sstream>
#include <typeinfo>

#include "AccelerationLimits.h"
#include "CertifyCollisions.h"
#include "CertifyTorques.h"
#include "ControlPointLimits.h"
#include "JointLimits.h"
#include "VelocityLimits.h"

namespace RAPTOR {

bool CertificationReport::certified() const {
    return count(Verdict::Certified) == static_cast<int>(families.size());
}

int CertificationReport::count(Verdict verdict) const {
    int n = 0;
    for (const FamilyCertificate& f : families) {
        n += f.verdict == verdict;
    }
    return n;
}

std::string CertificationReport::summary() const {
    std::ostringstream s;
    s.precision(3);
    std::string certified_names;
    for (const FamilyCertificate& f : families) {
        if (f.verdict == Verdict::Certified) {
            certified_names += (certified_names.empty() ? "" : ", ") + f.block + " " + f.family;
        }
    }
    if (certified()) {
        s << "certified: every family (" << certified_names << ")";
    } else if (!certified_names.empty()) {
        s << "certified: " << certified_names;
    } else {
        s << "certified: no family";
    }
    s << " for all t in [0, " << duration << "] s (" << subintervals << " sub-intervals, "
      << 1e3 * seconds << " ms)";
    for (const FamilyCertificate& f : families) {
        if (f.verdict != Verdict::Certified) {
            s << "\n  " << f.describe();
        }
    }
    return s.str();
}

namespace {

template <class T>
const T* exactly(const Constraints& block) {
    return typeid(block) == typeid(T) ? static_cast<const T*>(&block) : nullptr;
}

const TrajectoryLimits* limits_block(const Constraints& block) {
    if (const auto* b = exactly<JointLimits>(block)) {
        return b;
    }
    if (const auto* b = exactly<VelocityLimits>(block)) {
        return b;
    }
    if (const auto* b = exactly<AccelerationLimits>(block)) {
        return b;
    }
    return exactly<TrajectoryLimits>(block);
}

}  // namespace

CertificationReport certify(const Optimizer& problem, const VecX& z,
                            const CertifySettings& settings) {
    const auto start = std::chrono::steady_clock::now();
    if (!problem.traj) {
        throw RaptorError("certify: the problem has no trajectory");
    }
    if (z.size() != problem.traj->varLength) {
        throw RaptorError("certify: z has size " + std::to_string(z.size()) + ", the problem's " +
                          problem.traj->name() + " expects " +
                          std::to_string(problem.traj->varLength));
    }
    CertificationReport report;
    const int T_index = problem.traj->duration_index();
    report.duration = T_index >= 0 ? z(T_index) : problem.traj->T;
    for (const auto& block : problem.constraints) {
        FamilyCertificate f;
        if (const TrajectoryLimits* limits = limits_block(*block)) {
            f = certify_limits(*limits->traj, z, limits->quantity, limits->lower, limits->upper,
                               settings, limits->joint_names, block->name);
        } else if (const auto* hull = exactly<ControlPointLimits>(*block)) {
            const LimitedQuantity quantity =
                hull->order == 1 ? LimitedQuantity::Velocity : LimitedQuantity::Acceleration;
            f = certify_limits(*hull->traj, z, quantity, -hull->limit, hull->limit, settings, {},
                               block->name);
        } else if (const auto* collision = exactly<CollisionAvoidance>(*block)) {
            f = certify_collisions(*collision, z, settings);
        } else if (const auto* torques = exactly<TorqueLimits>(*block)) {
            f = certify_torques(*torques, z, settings);
        } else {
            f.block = block->name;
            f.family = "rows";
            f.reason =
                "no interval method for this block yet: its rows hold at the instances "
                "and the fine-grid samples only";
        }
        report.subintervals += f.subintervals;
        report.families.push_back(std::move(f));
    }
    report.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report;
}

}  // namespace RAPTOR
