#include "LeastSquares.h"

#include <cmath>

namespace RAPTOR {

namespace {

VecX residual_std_per_dof(const VecX& r, const std::vector<int>& dof, int nv) {
    VecX sum = VecX::Zero(nv), count = VecX::Zero(nv);
    for (int i = 0; i < r.size(); i++) {
        sum(dof[i]) += r(i) * r(i);
        count(dof[i]) += 1.0;
    }
    VecX out(nv);
    for (int j = 0; j < nv; j++) {
        out(j) = count(j) > 0 ? std::sqrt(sum(j) / count(j)) : 0.0;
    }
    return out;
}

/// Solves the row-scaled problem; returns the estimate and (R^T R)^-1.
void qr_solve(const MatX& A, const VecX& b, VecX& x, MatX& inverse_normal) {
    Eigen::HouseholderQR<MatX> qr(A);
    const int p = static_cast<int>(A.cols());
    const MatX R = qr.matrixQR().topRows(p).triangularView<Eigen::Upper>();
    const VecX d = R.diagonal().cwiseAbs();
    if (d.minCoeff() < 1e-12 * d.maxCoeff()) {
        throw RaptorError("least_squares: the regressor is rank deficient (pivot ratio " +
                          std::to_string(d.minCoeff() / d.maxCoeff()) +
                          "): use base parameters, or a more exciting trajectory");
    }
    x = qr.solve(b);
    const MatX R_inv = R.triangularView<Eigen::Upper>().solve(MatX::Identity(p, p));
    inverse_normal = R_inv * R_inv.transpose();
}

}  // namespace

LinearFit least_squares(const MatX& A, const VecX& b, const std::vector<int>& dof, int nv,
                        bool weighted) {
    const int n = static_cast<int>(A.rows()), p = static_cast<int>(A.cols());
    check_size("least_squares", "b", b.size(), n);
    check_size("least_squares", "dof", static_cast<Eigen::Index>(dof.size()), n);
    if (n <= p) {
        throw RaptorError("least_squares: " + std::to_string(n) + " rows for " + std::to_string(p) +
                          " unknowns; more data are needed");
    }
    for (int d : dof) {
        if (d < 0 || d >= nv) {
            throw RaptorError("least_squares: a row's DOF " + std::to_string(d) +
                              " is outside [0, " + std::to_string(nv) + ")");
        }
    }
    LinearFit fit;
    fit.rows = n;
    MatX inverse_normal;
    qr_solve(A, b, fit.estimate, inverse_normal);
    VecX r = b - A * fit.estimate;
    fit.residual_std = residual_std_per_dof(r, dof, nv);
    if (!weighted) {
        fit.covariance = (r.squaredNorm() / (n - p)) * inverse_normal;
    } else {
        VecX scale(n);
        for (int i = 0; i < n; i++) {
            const double sigma = fit.residual_std(dof[i]);
            scale(i) = sigma > 0.0 ? 1.0 / sigma : 1.0;
        }
        qr_solve(scale.asDiagonal() * A, scale.cwiseProduct(b), fit.estimate, fit.covariance);
        r = b - A * fit.estimate;
        fit.residual_std = residual_std_per_dof(r, dof, nv);
    }
    fit.standard_error = fit.covariance.diagonal().cwiseSqrt();
    return fit;
}

LinearFit fit_base_parameters(const BaseParameters& base, const ObservationRows& rows,
                              bool weighted) {
    check_size("fit_base_parameters", "rows' columns", rows.A.cols(), base.num_parameters());
    return least_squares(base.base_regressor(rows.A), rows.b, rows.dof, base.model->nv(), weighted);
}

PredictionError prediction_error(const MatX& A, const VecX& b, const std::vector<int>& dof, int nv,
                                 const VecX& x) {
    check_size("prediction_error", "x", x.size(), A.cols());
    check_size("prediction_error", "b", b.size(), A.rows());
    const VecX r = b - A * x;
    PredictionError out;
    out.rms = residual_std_per_dof(r, dof, nv);
    const VecX b_rms = residual_std_per_dof(b, dof, nv);
    out.relative = out.rms.cwiseQuotient(b_rms.cwiseMax(1e-300));
    out.total_relative = r.norm() / std::max(b.norm(), 1e-300);
    return out;
}

PredictionError prediction_error(const BaseParameters& base, const ObservationRows& rows,
                                 const VecX& base_estimate) {
    return prediction_error(base.base_regressor(rows.A), rows.b, rows.dof, base.model->nv(),
                            base_estimate);
}

}  // namespace RAPTOR
