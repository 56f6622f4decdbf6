#include "CertifyTorques.h"

#include <cmath>

#include "TimeSubdivision.h"

namespace RAPTOR {

FamilyCertificate certify_torques(const TorqueLimits& block, const VecX& z,
                                  const CertifySettings& settings,
                                  const InertiaUncertainty& uncertainty) {
    FamilyCertificate f;
    f.block = block.name;
    f.family = "torque";
    const InverseDynamics& dynamics = *block.dynamics;
    const Model& model = *dynamics.model;
    const int nv = model.nv();
    const PolynomialPieces pieces = polynomial_pieces(*dynamics.traj, z);
    f.reason = time_subdivision_problem(pieces, nv);
    if (!f.reason.empty()) {
        return f;
    }
    std::vector<int> joints;
    for (int j = 0; j < nv; j++) {
        if (!(std::isinf(block.lower(j)) && std::isinf(block.upper(j)))) {
            joints.push_back(j);
        }
    }
    IntervalRnea rnea(dynamics.model, uncertainty);
    std::vector<Interval> q(nv), v(nv), a(nv);
    auto margins = [&](const std::vector<BernsteinPiece>& pieces_q, int where,
                       const std::vector<int>& items, std::vector<Interval>& out) {
        for (int j = 0; j < nv; j++) {
            const BernsteinPiece velocity = pieces_q[j].derivative();
            q[j] = piece_values(pieces_q[j], where);
            v[j] = piece_values(velocity, where);
            a[j] = piece_values(velocity.derivative(), where);
        }
        rnea.compute(q, v, a);
        out.resize(items.size());
        for (size_t k = 0; k < items.size(); k++) {
            const int j = joints[items[k]];
            const Interval& tau = rnea.tau[j];
            out[k] = Interval(
                std::min(sub_down(block.upper(j), tau.hi), sub_down(tau.lo, block.lower(j))),
                std::min(sub_up(block.upper(j), tau.lo), sub_up(tau.hi, block.lower(j))));
        }
    };
    certify_over_time(pieces, static_cast<int>(joints.size()), margins, settings,
                      settings.torque_tolerance, settings.torque_relative_tolerance, f);
    if (!joints.empty()) {
        f.worst.joint = joints[f.worst.joint];
        f.joint_name = model.joint_names()[f.worst.joint];
        f.joints = {f.worst};
    }
    return f;
}

}  // namespace RAPTOR
