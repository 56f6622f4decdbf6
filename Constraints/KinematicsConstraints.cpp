#include "KinematicsConstraints.h"

namespace RAPTOR {

namespace {
int kinematics_rows(const std::shared_ptr<Trajectories>& traj, const std::vector<int>& instances,
                    bool position, bool rotation, double tol_p, double tol_R) {
    if (!traj) {
        throw RaptorError("KinematicsConstraints: trajectory is null");
    }
    if (!position && !rotation) {
        throw RaptorError("KinematicsConstraints: neither a target position nor a target rotation");
    }
    if (instances.empty()) {
        throw RaptorError("KinematicsConstraints: no time instances");
    }
    for (int i : instances) {
        if (i < 0 || i >= traj->N) {
            throw RaptorError("KinematicsConstraints: time instance " + std::to_string(i) +
                              " is outside 0.." + std::to_string(traj->N - 1));
        }
    }
    if (!(tol_p >= 0.0) || !(tol_R >= 0.0)) {
        throw RaptorError("KinematicsConstraints: tolerances must be >= 0");
    }
    return static_cast<int>(instances.size()) * (3 * position + 3 * rotation);
}
}  // namespace

KinematicsConstraints::KinematicsConstraints(std::shared_ptr<const Model> model,
                                             std::shared_ptr<Trajectories> traj,
                                             const std::string& frame_name_in,
                                             const std::vector<int>& time_indices_in,
                                             std::optional<Eigen::Vector3d> target_position_in,
                                             std::optional<Eigen::Matrix3d> target_rotation_in,
                                             double position_tolerance_in,
                                             double rotation_tolerance_in, const Transform& offset)
    : Constraints("KinematicsConstraints(" + frame_name_in + ")",
                  kinematics_rows(traj, time_indices_in, target_position_in.has_value(),
                                  target_rotation_in.has_value(), position_tolerance_in,
                                  rotation_tolerance_in),
                  traj->varLength),
      frame_name(frame_name_in),
      fk(model, traj, frame_name_in, offset),
      time_indices(time_indices_in),
      target_position(target_position_in),
      target_rotation(target_rotation_in),
      position_tolerance(position_tolerance_in),
      rotation_tolerance(rotation_tolerance_in) {
    if (target_position) {
        check_finite(name, "target_position", *target_position);
    }
    left_multiply_.setZero();
    if (target_rotation) {
        const Eigen::Matrix3d& Rt = *target_rotation;
        if ((Rt.transpose() * Rt - Eigen::Matrix3d::Identity()).norm() > 1e-9 ||
            Rt.determinant() < 0) {
            throw RaptorError(name + ": target_rotation is not a rotation matrix");
        }
        // (R_t^T R)(r, c) = sum_s R_t(s, r) R(s, c): entry r + 3c from entries s + 3c.
        for (int c = 0; c < 3; c++) {
            for (int r = 0; r < 3; r++) {
                for (int s = 0; s < 3; s++) {
                    left_multiply_(r + 3 * c, s + 3 * c) = Rt(s, r);
                }
            }
        }
    }
    std::vector<int> columns;
    for (int joint : fk.frame.dofs) {
        const std::vector<int> deps = traj->joint_dependencies(joint);
        columns.insert(columns.end(), deps.begin(), deps.end());
    }
    for (int k = 0; k < m; k++) {
        declare_row(k, columns);
    }
    finish_pattern();
    pRe_pz_ = MatX::Zero(9, varLength);
    scratch_ = MatX::Zero(9, varLength);
}

int KinematicsConstraints::rows_per_instance() const {
    return 3 * target_position.has_value() + 3 * target_rotation.has_value();
}

void KinematicsConstraints::evaluate(const VecX& z, bool compute_derivatives,
                                     bool compute_hessian) {
    fk.compute(z, compute_derivatives, compute_hessian);
    int k = 0;
    for (int i : time_indices) {
        if (target_position) {
            for (int r = 0; r < 3; r++, k++) {
                g(k) = fk.position(i)(r) - (*target_position)(r);
                if (compute_derivatives) {
                    pg_pz.row(k) = fk.pp_pz(i).row(r);
                }
                if (compute_hessian) {
                    pg_pz_pz(k) = fk.pp_pz_pz(r, i);
                }
            }
        }
        if (target_rotation) {
            log_.compute(target_rotation->transpose() * fk.rotation(i), compute_derivatives,
                         compute_hessian);
            if (compute_derivatives) {
                pRe_pz_.noalias() = left_multiply_ * fk.pR_pz(i);
            }
            for (int r = 0; r < 3; r++, k++) {
                g(k) = log_.phi(r);
                if (!compute_derivatives) {
                    continue;
                }
                pg_pz.row(k).noalias() = log_.jacobian.row(r) * pRe_pz_;
                if (compute_hessian) {
                    scratch_.noalias() = log_.hessian[r] * pRe_pz_;
                    pg_pz_pz(k).noalias() = pRe_pz_.transpose() * scratch_;
                    const Eigen::Matrix<double, 1, 9> weights =
                        log_.jacobian.row(r) * left_multiply_;
                    for (int e = 0; e < 9; e++) {
                        if (weights(e) != 0.0) {
                            pg_pz_pz(k) += weights(e) * fk.pR_pz_pz(e, i);
                        }
                    }
                }
            }
        }
    }
}

void KinematicsConstraints::fill_bounds() {
    const int per = rows_per_instance();
    for (int k = 0; k < m; k++) {
        const bool position = target_position.has_value() && k % per < 3;
        const double tol = position ? position_tolerance : rotation_tolerance;
        g_lb(k) = -tol;
        g_ub(k) = tol;
    }
}

std::shared_ptr<Constraints> KinematicsConstraints::on_grid(Regrid& grid) const {
    std::shared_ptr<Trajectories> moved = grid.trajectory(fk.traj);
    std::vector<int> indices = grid.instances(*fk.traj, time_indices);
    if (!moved || indices.empty()) {
        // Not all of its instants are on the new grid: a trajectory on exactly those.
        moved = Regrid::trajectory_at(*fk.traj, time_indices);
        if (!moved) {
            return nullptr;
        }
        indices.clear();
        for (int i : time_indices) {
            const double t = fk.traj->tspan(i);
            int k = 0;
            while (k + 1 < moved->N && moved->tspan(k) < t) {
                k++;
            }
            indices.push_back(k);
        }
    }
    return std::make_shared<KinematicsConstraints>(
        fk.model, moved, frame_name, indices, target_position, target_rotation, position_tolerance,
        rotation_tolerance, fk.frame.offset);
}

std::string KinematicsConstraints::row_description(int k) const {
    const int per = rows_per_instance();
    const int i = time_indices[k / per], r = k % per;
    const bool position = target_position.has_value() && r < 3;
    return std::string(position ? "position error " : "rotation error ") + "xyz"[r % 3] +
           " of frame at time instance " + std::to_string(i);
}

}  // namespace RAPTOR
