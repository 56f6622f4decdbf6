#include "ExcitationCost.h"

#include <cmath>

#include "RegressorPass.h"
#include "RneaSecondDerivatives.h"

namespace RAPTOR {

namespace {

using namespace regressor_detail;

constexpr int kMaxDofs = 12;
constexpr int kMaxDirections = 3 * kMaxDofs;
using Gradient = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDirections, 1>;
/// A number with its gradient over x = (q, q_d, q_dd).
using Inner = Eigen::AutoDiffScalar<Gradient>;

Inner seeded(double value, int direction, int directions) {
    return Inner(value, Gradient::Unit(directions, direction));
}

}  // namespace

ExcitationCost::ExcitationCost(std::shared_ptr<Trajectories> traj_in,
                               std::shared_ptr<const BaseParameters> base_in,
                               ExcitationCriterion criterion_in, double coulomb_smoothing_in)
    : Costs("ExcitationCost", traj_in ? traj_in->varLength : 0),
      traj(std::move(traj_in)),
      base(std::move(base_in)),
      criterion(criterion_in),
      coulomb_smoothing(coulomb_smoothing_in) {
    if (!(coulomb_smoothing >= 0.0)) {
        throw RaptorError("ExcitationCost: coulomb_smoothing must be >= 0, got " +
                          std::to_string(coulomb_smoothing));
    }
    if (!traj || !base) {
        throw RaptorError("ExcitationCost: trajectory or base parameters are null");
    }
    nv_ = base->model->nv();
    p_ = base->num_base();
    check_size("ExcitationCost", "trajectory joints (Nact)", traj->Nact, nv_);
    if (nv_ > kMaxDofs) {
        throw RaptorError("ExcitationCost: at most " + std::to_string(kMaxDofs) +
                          " DOFs, the model has " + std::to_string(nv_));
    }
    if (traj->N * nv_ <= p_) {
        throw RaptorError("ExcitationCost: " + std::to_string(traj->N) + " instances x " +
                          std::to_string(nv_) + " joints give fewer rows than the " +
                          std::to_string(p_) + " base parameters; use more instances");
    }
    W = MatX::Zero(traj->N * nv_, p_);
    W_i_.assign(traj->N, MatX::Zero(nv_, p_));
    D_i_.assign(traj->N, std::vector<MatX>(3 * nv_, MatX::Zero(nv_, p_)));
    hessian_scratch_ = traj->hessian_chain_rule_scratch();
    second_derivatives_ = std::make_shared<RneaSecondDerivatives>(base->model);
}

void ExcitationCost::fill_regressors(bool derivatives) {
    const Model& model = *base->model;
    const int N = traj->N, nx = 3 * nv_, P = base->num_parameters();
    const std::vector<int>& columns = base->independent;
    if (!derivatives) {
        Workspace<double> w;
        MatX Yb(model.nb(), P), Y(nv_, P);
        for (int i = 0; i < N; i++) {
            regressor_pass<double>(model, traj->q(i), traj->q_d(i), traj->q_dd(i), true,
                                   JointColumns::Dynamics, w, Yb, Y, coulomb_smoothing);
            for (int c = 0; c < p_; c++) {
                W_i_[i].col(c) = Y.col(columns[c]);
            }
        }
    } else {
        Workspace<Inner> w;
        MatS<Inner> Yb(model.nb(), P), Y(nv_, P);
        VecS<Inner> q(nv_), v(nv_), a(nv_);
        for (int i = 0; i < N; i++) {
            for (int j = 0; j < nv_; j++) {
                q(j) = seeded(traj->q(i)(j), j, nx);
                v(j) = seeded(traj->q_d(i)(j), nv_ + j, nx);
                a(j) = seeded(traj->q_dd(i)(j), 2 * nv_ + j, nx);
            }
            regressor_pass<Inner>(model, q, v, a, true, JointColumns::Dynamics, w, Yb, Y,
                                  coulomb_smoothing);
            for (int c = 0; c < p_; c++) {
                for (int r = 0; r < nv_; r++) {
                    const Inner& y = Y(r, columns[c]);
                    W_i_[i](r, c) = y.value();
                    for (int d = 0; d < nx; d++) {
                        D_i_[i][d](r, c) = y.derivatives().size() ? y.derivatives()(d) : 0.0;
                    }
                }
            }
        }
    }
    for (int i = 0; i < N; i++) {
        W.middleRows(i * nv_, nv_) = W_i_[i];
    }
}

void ExcitationCost::conditioning(const VecX& z, double& condition, double& log_det) {
    traj->compute(z, false, false);
    fill_regressors(false);
    const VecX s = Eigen::JacobiSVD<MatX>(W).singularValues();
    condition = s(0) / s(s.size() - 1);
    log_det = 2.0 * s.array().log().sum() - p_ * std::log(static_cast<double>(W.rows()));
}

void ExcitationCost::evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) {
    if (compute_hessian && criterion == ExcitationCriterion::LogCondition) {
        throw RaptorError(
            "ExcitationCost: the condition-number criterion has no Hessian; solve it with "
            "Ipopt's hessian_approximation = limited-memory (or use LogDeterminant)");
    }
    // Trajectories whose Hessians are zero need not fill them (7 N varLength^2 zeros).
    traj->compute(z, compute_derivatives, compute_hessian && !traj->hessian_is_zero());
    fill_regressors(compute_derivatives);
    const VecX s = Eigen::JacobiSVD<MatX>(W).singularValues();
    condition_number = s(0) / s(s.size() - 1);
    log_determinant = 2.0 * s.array().log().sum() - p_ * std::log(static_cast<double>(W.rows()));
    if (!std::isfinite(log_determinant) || s(s.size() - 1) <= 0.0) {
        throw RaptorError("ExcitationCost: the stacked base regressor is rank deficient at this z");
    }
    if (criterion == ExcitationCriterion::LogDeterminant) {
        f = -log_determinant / p_;
        if (compute_derivatives) {
            log_determinant_derivatives(compute_hessian);
        }
    } else {
        f = std::log(condition_number);
        if (compute_derivatives) {
            log_condition_derivatives();
        }
    }
}

void ExcitationCost::log_determinant_derivatives(bool hessian) {
    const int N = traj->N, nx = 3 * nv_, n = varLength;
    // M = W^T W = R^T R from the QR factorization of W (not a Cholesky factor of M, whose
    // condition number is W's squared: rounding in M^-1 showed in Ipopt's derivative checker).
    const Eigen::HouseholderQR<MatX> qr(W);
    const MatX R = qr.matrixQR().topRows(p_).triangularView<Eigen::Upper>();
    const MatX R_inv = R.triangularView<Eigen::Upper>().solve(MatX::Identity(p_, p_));
    const MatX M_inv = R_inv * R_inv.transpose();
    MatX dy_dq(1, nv_), dy_dv(1, nv_), dy_da(1, nv_), row(1, n);
    std::vector<MatX> B(N);
    std::vector<VecX> c(N, VecX(nx));  // c_i,d = <B_i, dW_i/dx_d>
    for (int i = 0; i < N; i++) {
        B[i] = W_i_[i] * M_inv;
        for (int d = 0; d < nx; d++) {
            c[i](d) = (B[i].array() * D_i_[i][d].array()).sum();
        }
        dy_dq = c[i].head(nv_).transpose();
        dy_dv = c[i].segment(nv_, nv_).transpose();
        dy_da = c[i].tail(nv_).transpose();
        traj->chain_rule(i, dy_dq, &dy_dv, &dy_da, row);
        grad_f -= 2.0 * row.transpose() / p_;
    }
    if (!hessian) {
        return;
    }
    const Model& model = *base->model;
    const std::vector<int>& columns = base->independent;
    // What_i = W_i L^-T, Dhat_i,d = D_i,d L^-T.
    // With L = R^T: X L^-T = X R^-1.
    const auto whiten = [&R_inv](const MatX& X) { return MatX(X * R_inv); };
    // T_k = sum_i What_i^T What_ik (p x p, one per z entry), accumulated over the structural
    // nonzeros of the instance Jacobians.
    std::vector<MatX> T(n, MatX::Zero(p_, p_));
    std::vector<std::vector<int>> dependencies(nv_);
    for (int j = 0; j < nv_; j++) {
        dependencies[j] = traj->joint_dependencies(j);
    }
    MatX Hx(nx, nx), out(n, n);
    const int body_parameters = kBodyParameters * model.nb();
    VecX weights(body_parameters);
    for (int i = 0; i < N; i++) {
        const MatX What = whiten(W_i_[i]);
        std::vector<MatX> Dhat(nx);
        for (int d = 0; d < nx; d++) {
            Dhat[d] = whiten(D_i_[i][d]);
        }
        // sum_i <What_ik, What_il> = J_i^T Q_i J_i with Q_i = <Dhat_d, Dhat_e>.
        for (int d = 0; d < nx; d++) {
            for (int e = d; e < nx; e++) {
                Hx(d, e) = Hx(e, d) = -2.0 * (Dhat[d].array() * Dhat[e].array()).sum();
            }
        }
        // The regressor's curvature, Phi_i = d2/dx2 <B_i, Y_base(x)> = sum_r d2/dx2 tau_r(x; pi_r)
        // with pi_r = row r of B_i on the base columns: the weighted RNEA Hessian with those
        // body parameters and weights e_r (the joint-space columns are at most linear in x).
        for (int r = 0; r < nv_; r++) {
            weights.setZero();
            for (int col = 0; col < p_; col++) {
                if (columns[col] < body_parameters) {
                    weights(columns[col]) = B[i](r, col);
                }
            }
            second_derivatives_->set_body_parameters(weights);
            second_derivatives_->compute_weighted(traj->q(i), traj->q_d(i), traj->q_dd(i),
                                                  VecX::Unit(nv_, r));
            const RneaSecondDerivatives& h = *second_derivatives_;
            Hx.block(0, 0, nv_, nv_) -= 2.0 * h.H_qq;
            Hx.block(0, nv_, nv_, nv_) -= 2.0 * h.H_qv;
            Hx.block(nv_, 0, nv_, nv_) -= 2.0 * h.H_qv.transpose();
            Hx.block(nv_, nv_, nv_, nv_) -= 2.0 * h.H_vv;
            Hx.block(0, 2 * nv_, nv_, nv_) -= 2.0 * h.H_qa;
            Hx.block(2 * nv_, 0, nv_, nv_) -= 2.0 * h.H_qa.transpose();
        }
        // The smoothed Coulomb columns, tanh(v_j / s) in row j: d2/dv_j2 = -2 tanh sech^2 / s^2.
        for (int col = 0; col < p_; col++) {
            const int offset = columns[col] - body_parameters;
            if (offset >= 0 && offset % kJointParameters == 0 && coulomb_smoothing > 0.0) {
                const int j = offset / kJointParameters;
                const double s = coulomb_smoothing, t = std::tanh(traj->q_d(i)(j) / s);
                Hx(nv_ + j, nv_ + j) -= 2.0 * B[i](j, col) * (-2.0 * t * (1.0 - t * t) / (s * s));
            }
        }
        traj->hessian_chain_rule(i, Hx, out, hessian_scratch_);
        hess_f += out;
        if (!traj->hessian_is_zero()) {
            for (int j = 0; j < nv_; j++) {
                hess_f -=
                    2.0 * (c[i](j) * traj->pq_pz_pz(j, i) + c[i](nv_ + j) * traj->pq_d_pz_pz(j, i) +
                           c[i](2 * nv_ + j) * traj->pq_dd_pz_pz(j, i));
            }
        }
        for (int d = 0; d < nx; d++) {
            const MatX E = What.transpose() * Dhat[d];
            const MatX& P_d =
                d < nv_ ? traj->pq_pz(i) : (d < 2 * nv_ ? traj->pq_d_pz(i) : traj->pq_dd_pz(i));
            const int j = d % nv_;
            for (int k : dependencies[j]) {
                const double J = P_d(j, k);
                if (J != 0.0) {
                    T[k] += J * E;
                }
            }
        }
    }
    // <G_k, G_l> with G = T + T^T.
    std::vector<MatX> G(n);
    for (int k = 0; k < n; k++) {
        G[k] = T[k] + T[k].transpose();
    }
    for (int k = 0; k < n; k++) {
        for (int l = k; l < n; l++) {
            const double x = (G[k].array() * G[l].array()).sum();
            hess_f(k, l) += x;
            if (l != k) {
                hess_f(l, k) += x;
            }
        }
    }
    hess_f /= p_;
}

void ExcitationCost::log_condition_derivatives() {
    const int N = traj->N, nx = 3 * nv_, n = varLength;
    const Eigen::JacobiSVD<MatX> svd(W, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const VecX s = svd.singularValues();
    const int last = static_cast<int>(s.size()) - 1;
    MatX dy_dq(1, nv_), dy_dv(1, nv_), dy_da(1, nv_), row(1, n);
    for (int i = 0; i < N; i++) {
        // d log sigma_k = u_k^T dW v_k / sigma_k.
        const VecX u_max = svd.matrixU().col(0).segment(i * nv_, nv_);
        const VecX u_min = svd.matrixU().col(last).segment(i * nv_, nv_);
        const VecX v_max = svd.matrixV().col(0), v_min = svd.matrixV().col(last);
        VecX c(nx);
        for (int d = 0; d < nx; d++) {
            c(d) = u_max.dot(D_i_[i][d] * v_max) / s(0) - u_min.dot(D_i_[i][d] * v_min) / s(last);
        }
        dy_dq = c.head(nv_).transpose();
        dy_dv = c.segment(nv_, nv_).transpose();
        dy_da = c.tail(nv_).transpose();
        traj->chain_rule(i, dy_dq, &dy_dv, &dy_da, row);
        grad_f += row.transpose();
    }
}

}  // namespace RAPTOR
