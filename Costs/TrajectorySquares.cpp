#include "TrajectorySquares.h"

namespace RAPTOR {

TrajectorySquares::TrajectorySquares(std::string name_in, std::shared_ptr<Trajectories> traj_in,
                                     std::vector<Residual> residuals_in)
    : Costs(name_in, traj_in ? traj_in->varLength : 0),
      traj(std::move(traj_in)),
      residuals(std::move(residuals_in)) {
    for (size_t r = 0; r < residuals.size(); r++) {
        if (!std::isfinite(residuals[r].target) || !(residuals[r].weight >= 0.0)) {
            throw RaptorError(name + ": residual " + std::to_string(r) +
                              " needs a finite target and a weight >= 0");
        }
        for (const Sample& s : residuals[r].samples) {
            if (s.kind < 0 || s.kind > 2 || s.instance < 0 || s.instance >= traj->N ||
                s.joint < 0 || s.joint >= traj->Nact) {
                throw RaptorError(name + ": residual " + std::to_string(r) +
                                  " names sample (kind " + std::to_string(s.kind) + ", instance " +
                                  std::to_string(s.instance) + ", joint " +
                                  std::to_string(s.joint) +
                                  ") outside the trajectory (N = " + std::to_string(traj->N) +
                                  ", Nact = " + std::to_string(traj->Nact) + ")");
            }
        }
    }
    row_ = VecX::Zero(varLength);
    if (traj->hessian_is_zero()) {
        constant_hessian_ = MatX::Zero(varLength, varLength);
        size_t entries = 0;
        for (const Residual& residual : residuals) {
            entries += 2 + 4 * residual.samples.size();
        }
        signature_.reserve(entries);
        signature_now_.reserve(entries);
    }
}

void TrajectorySquares::fill_row(const Residual& residual) {
    row_.setZero();
    for (const Sample& s : residual.samples) {
        const auto& J = s.kind == 0 ? traj->pq_pz : s.kind == 1 ? traj->pq_d_pz : traj->pq_dd_pz;
        row_ += s.coefficient * J(s.instance).row(s.joint).transpose();
    }
}

bool TrajectorySquares::constant_hessian_matches() {
    // What the Hessian depends on: the weights and the samples (not the targets). A user may
    // edit `residuals` between calls; the kept Hessian is rebuilt then.
    signature_now_.clear();
    for (const Residual& residual : residuals) {
        signature_now_.push_back(residual.weight);
        for (const Sample& s : residual.samples) {
            signature_now_.insert(signature_now_.end(),
                                  {static_cast<double>(s.kind), static_cast<double>(s.instance),
                                   static_cast<double>(s.joint), s.coefficient});
        }
        signature_now_.push_back(-1.0);  // the end of a residual
    }
    if (signature_ready_ && signature_now_ == signature_) {
        return true;
    }
    signature_.swap(signature_now_);
    signature_ready_ = true;
    return false;
}

void TrajectorySquares::evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) {
    const bool traj_hessian = compute_hessian && !traj->hessian_is_zero();
    // Affine trajectory: the Hessian does not depend on z (one copy, filled once).
    const bool traj_affine = traj->hessian_is_zero();
    if (compute_hessian && traj_affine && !constant_hessian_matches()) {
        constant_hessian_.setZero();
        traj->compute(z, true, false);
        for (const Residual& residual : residuals) {
            fill_row(residual);
            constant_hessian_.noalias() += 2.0 * residual.weight * row_ * row_.transpose();
        }
    }
    traj->compute(z, compute_derivatives, traj_hessian);
    f = 0.0;
    if (compute_derivatives) {
        grad_f.setZero();
    }
    for (const Residual& residual : residuals) {
        double r = -residual.target;
        for (const Sample& s : residual.samples) {
            const auto& x = s.kind == 0 ? traj->q : s.kind == 1 ? traj->q_d : traj->q_dd;
            r += s.coefficient * x(s.instance)(s.joint);
        }
        f += residual.weight * r * r;
        if (!compute_derivatives) {
            continue;
        }
        fill_row(residual);
        grad_f += 2.0 * residual.weight * r * row_;
        if (compute_hessian && !traj_affine) {
            hess_f.noalias() += 2.0 * residual.weight * row_ * row_.transpose();
            if (traj_hessian) {
                for (const Sample& s : residual.samples) {
                    const auto& H = s.kind == 0   ? traj->pq_pz_pz
                                    : s.kind == 1 ? traj->pq_d_pz_pz
                                                  : traj->pq_dd_pz_pz;
                    hess_f += (2.0 * residual.weight * r * s.coefficient) * H(s.joint, s.instance);
                }
            }
        }
    }
    if (compute_hessian && traj_affine) {
        hess_f += constant_hessian_;
    }
}

}  // namespace RAPTOR
