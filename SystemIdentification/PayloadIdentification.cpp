#include "PayloadIdentification.h"

#include <cmath>

#include "LogCholesky.h"
#include "Plain.h"

namespace RAPTOR {

LogCholeskyLeastSquares::LogCholeskyLeastSquares(const MatX& C, const VecX& r)
    : Costs("LogCholeskyLeastSquares", static_cast<int>(C.cols())), C_(C), r_(r) {
    check_size("LogCholeskyLeastSquares", "r", r.size(), C.rows());
    if (C.cols() < kLogCholeskyParameters) {
        throw RaptorError("LogCholeskyLeastSquares: need at least the 10 payload unknowns, got " +
                          std::to_string(C.cols()));
    }
    H_ = C_.transpose() * C_;
    jacobian_.resize(10, 10);
}

void LogCholeskyLeastSquares::evaluate(const VecX& z, bool compute_derivatives,
                                       bool compute_hessian) {
    const int n = varLength, nj = n - kLogCholeskyParameters;
    VecX u = z;
    u.head<10>() =
        log_cholesky_to_parameters(z.head<10>(), compute_derivatives ? &jacobian_ : nullptr,
                                   compute_hessian ? &hessians_ : nullptr);
    const VecX e = C_ * u - r_;
    f = 0.5 * e.squaredNorm();
    if (!compute_derivatives) {
        return;
    }
    const VecX d = C_.transpose() * e;
    grad_f.head<10>() = jacobian_.transpose() * d.head<10>();
    grad_f.tail(nj) = d.tail(nj);
    if (!compute_hessian) {
        return;
    }
    hess_f.topLeftCorner<10, 10>() = jacobian_.transpose() * H_.topLeftCorner<10, 10>() * jacobian_;
    for (int k = 0; k < 10; k++) {
        hess_f.topLeftCorner<10, 10>() += d(k) * hessians_[k];
    }
    hess_f.topRightCorner(10, nj) = jacobian_.transpose() * H_.topRightCorner(10, nj);
    hess_f.bottomLeftCorner(nj, 10) = hess_f.topRightCorner(10, nj).transpose();
    hess_f.bottomRightCorner(nj, nj) = H_.bottomRightCorner(nj, nj);
}

PayloadProblem::PayloadProblem(const MatX& C, const VecX& r, const VecX& initial) {
    traj = std::make_shared<Plain>(static_cast<int>(C.cols()));
    add_cost(std::make_shared<LogCholeskyLeastSquares>(C, r));
    initial_guess = initial;
}

PayloadEstimate identify_payload(std::shared_ptr<const Model> model, int body,
                                 const ObservationRows& rows, const PayloadSettings& settings) {
    if (!model) {
        throw RaptorError("identify_payload: model is null");
    }
    const int nb = model->nb(), nv = model->nv();
    if (body < 0 || body >= nb) {
        throw RaptorError("identify_payload: body " + std::to_string(body) + " outside [0, " +
                          std::to_string(nb) + ")");
    }
    const int P = kBodyParameters * nb + kJointParameters * nv;
    check_size("identify_payload", "rows' columns", rows.A.cols(), P);
    // Known: the robot's inertial parameters; unknown: the payload's and every joint term.
    VecX known = model_parameters(*model);
    known.tail(kJointParameters * nv).setZero();
    const VecX r = rows.b - rows.A * known;
    const int nu = kBodyParameters + kJointParameters * nv;
    MatX C(rows.rows(), nu);
    C.leftCols(kBodyParameters) = rows.A.middleCols(kBodyParameters * body, kBodyParameters);
    C.rightCols(kJointParameters * nv) = rows.A.rightCols(kJointParameters * nv);

    PayloadEstimate out;
    out.linear = least_squares(C, r, rows.dof, nv, settings.weighted);
    // The Ipopt problem uses the same weights as the linear fit.
    VecX scale = VecX::Ones(rows.rows());
    if (settings.weighted) {
        for (int i = 0; i < rows.rows(); i++) {
            scale(i) = 1.0 / std::max(out.linear.residual_std(rows.dof[i]), 1e-12);
        }
    }
    // Weighted rows, scaled by 1 / sqrt(rows) so that f is about 1/2 at a fit to the noise.
    scale /= std::sqrt(static_cast<double>(rows.rows()));
    const MatX Cw = scale.asDiagonal() * C;
    const VecX rw = scale.cwiseProduct(r);

    const VecX linear_payload = out.linear.estimate.head<10>();
    out.linear_is_consistent = pseudo_inertia_min_eigenvalue(linear_payload) > 0.0;
    VecX initial(nu);
    if (out.linear_is_consistent) {
        initial.head<10>() = parameters_to_log_cholesky(linear_payload);
    } else {
        // A point mass at the linear fit's centre of mass, with a small sphere's inertia.
        const double m = std::max(linear_payload(0), 0.1);
        RigidBodyInertia guess;
        guess.mass = m;
        guess.com = linear_payload(0) > 0.0
                        ? Eigen::Vector3d(linear_payload.segment<3>(1) / linear_payload(0))
                        : Eigen::Vector3d::Zero();
        guess.inertia_com = 0.4 * m * 0.05 * 0.05 * Eigen::Matrix3d::Identity();
        initial.head<10>() = parameters_to_log_cholesky(body_parameters(guess));
    }
    initial.tail(kJointParameters * nv) = out.linear.estimate.tail(kJointParameters * nv);

    Ipopt::SmartPtr<PayloadProblem> problem = new PayloadProblem(Cw, rw, initial);
    RepairSettings no_repair;
    no_repair.enabled = false;
    out.status = problem->solve(settings.solver, no_repair);
    if (settings.solver.derivative_test) {
        return out;  // the checker's run does not iterate: no estimate
    }
    if (out.status != Ipopt::Solve_Succeeded && out.status != Ipopt::Solved_To_Acceptable_Level) {
        throw RaptorError("identify_payload: Ipopt did not converge (status " +
                          std::to_string(static_cast<int>(out.status)) + ")");
    }
    out.iterations = problem->iterations_all_rounds;
    out.solve_time = problem->solve_time;
    out.objective = problem->obj_value;
    out.parameters = log_cholesky_to_parameters(problem->solution.head<10>());
    out.joint_parameters = problem->solution.tail(kJointParameters * nv);
    out.inertia = inertia_from_parameters(out.parameters);
    out.standard_error = out.linear.standard_error;
    // c = h / m: dc/dm = -h / m^2, dc/dh = 1 / m.
    const double m = out.parameters(0);
    const Eigen::Vector3d h = out.parameters.segment<3>(1);
    Eigen::Matrix<double, 3, 4> G;
    G.col(0) = -h / (m * m);
    G.rightCols<3>() = Eigen::Matrix3d::Identity() / m;
    const Eigen::Matrix4d cov = out.linear.covariance.topLeftCorner<4, 4>();
    out.com_standard_error = (G * cov * G.transpose()).diagonal().cwiseSqrt();
    return out;
}

}  // namespace RAPTOR
