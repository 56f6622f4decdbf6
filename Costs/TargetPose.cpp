#include "TargetPose.h"

namespace RAPTOR {

std::shared_ptr<Costs> TargetPose::on_grid(Regrid& grid) const {
    std::shared_ptr<Trajectories> moved = grid.trajectory(fk.traj);
    const std::vector<int> mapped = grid.instances(*fk.traj, instances);
    if (!moved || mapped.empty()) {
        return nullptr;
    }
    return std::make_shared<TargetPose>(fk.model, moved, frame, mapped, p_des, R_des,
                                        position_weight, rotation_weight, fk.frame.offset);
}

TargetPose::TargetPose(std::shared_ptr<const Model> model, std::shared_ptr<Trajectories> traj,
                       const std::string& frame_in, const std::vector<int>& instances_in,
                       std::optional<Eigen::Vector3d> p_des_in,
                       std::optional<Eigen::Matrix3d> R_des_in, double position_weight_in,
                       double rotation_weight_in, const Transform& offset)
    : Costs("TargetPose(" + frame_in + ")", traj ? traj->varLength : 0),
      frame(frame_in),
      fk(model, traj, frame_in, offset),
      instances(instances_in),
      p_des(p_des_in),
      R_des(R_des_in),
      position_weight(position_weight_in),
      rotation_weight(rotation_weight_in) {
    if (instances.empty()) {
        throw RaptorError(name + ": no time instances");
    }
    for (int i : instances) {
        if (i < 0 || i >= traj->N) {
            throw RaptorError(name + ": time instance " + std::to_string(i) + " outside 0.." +
                              std::to_string(traj->N - 1));
        }
    }
    if (!p_des && !R_des) {
        throw RaptorError(name + ": neither a target position nor a target rotation");
    }
    if (!(position_weight >= 0.0) || !(rotation_weight >= 0.0)) {
        throw RaptorError(name + ": weights must be >= 0");
    }
}

void TargetPose::evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) {
    fk.compute(z, compute_derivatives, compute_hessian);
    f = 0.0;
    if (compute_derivatives) {
        grad_f.setZero();
    }
    for (int i : instances) {
        // Residuals: 3 position coordinates, 9 rotation entries (Jacobian rows 3 and 9).
        for (int part = 0; part < 2; part++) {
            const bool position = part == 0;
            if ((position && !p_des) || (!position && !R_des)) {
                continue;
            }
            const double w = position ? position_weight : rotation_weight;
            const int count = position ? 3 : 9;
            for (int r = 0; r < count; r++) {
                const double value = position ? fk.position(i)(r) : fk.rotation(i)(r % 3, r / 3);
                const double target = position ? (*p_des)(r) : (*R_des)(r % 3, r / 3);
                const double e = value - target;
                f += w * e * e;
                if (!compute_derivatives) {
                    continue;
                }
                const auto row = position ? fk.pp_pz(i).row(r) : fk.pR_pz(i).row(r);
                grad_f += 2.0 * w * e * row.transpose();
                if (compute_hessian) {
                    hess_f.noalias() += 2.0 * w * row.transpose() * row;
                    hess_f += (2.0 * w * e) * (position ? fk.pp_pz_pz(r, i) : fk.pR_pz_pz(r, i));
                }
            }
        }
    }
}

}  // namespace RAPTOR
