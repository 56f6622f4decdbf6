#include "BaseParameters.h"

#include <cmath>
#include <random>
#include <sstream>

namespace RAPTOR {

BaseParameters::BaseParameters(std::shared_ptr<const Model> model_in, int samples, unsigned seed,
                               double threshold)
    : model(std::move(model_in)) {
    if (!model) {
        throw RaptorError("BaseParameters: model is null");
    }
    if (samples < 1) {
        throw RaptorError("BaseParameters: samples must be positive, got " +
                          std::to_string(samples));
    }
    Regressor regressor(model);
    const int nv = model->nv(), P = regressor.num_parameters();
    MatX W(samples * nv, P);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    VecX q(nv), v(nv), a(nv);
    for (int s = 0; s < samples; s++) {
        for (int j = 0; j < nv; j++) {
            double lo = model->position_lower()(j), hi = model->position_upper()(j);
            if (!std::isfinite(lo) || !std::isfinite(hi)) {
                lo = -M_PI;
                hi = M_PI;
            }
            const double vmax =
                std::isfinite(model->velocity_limits()(j)) ? model->velocity_limits()(j) : 2.0;
            q(j) = lo + (hi - lo) * unit(rng);
            v(j) = vmax * (2.0 * unit(rng) - 1.0);
            a(j) = 5.0 * (2.0 * unit(rng) - 1.0);
        }
        regressor.compute(q, v, a);
        W.middleRows(s * nv, nv) = regressor.Y;
    }
    Eigen::ColPivHouseholderQR<MatX> qr(W);
    qr.setThreshold(threshold);
    const int r = static_cast<int>(qr.rank());
    const Eigen::VectorXi perm = qr.colsPermutation().indices();
    const MatX R = qr.matrixR().topRows(r).template triangularView<Eigen::Upper>();
    const MatX R11 = qr.matrixR().topLeftCorner(r, r).template triangularView<Eigen::Upper>();
    MatX beta = R11.triangularView<Eigen::Upper>().solve(qr.matrixR().topRightCorner(r, P - r));
    beta = beta.unaryExpr([](double x) { return std::abs(x) < 1e-10 ? 0.0 : x; });
    independent.resize(r);
    K = MatX::Zero(r, P);
    for (int k = 0; k < r; k++) {
        independent[k] = perm(k);
        K(k, perm(k)) = 1.0;
        for (int d = 0; d < P - r; d++) {
            K(k, perm(r + d)) = beta(k, d);
        }
    }
    full_names = parameter_names(*model);
}

MatX BaseParameters::base_regressor(const MatX& Y) const {
    check_size("BaseParameters::base_regressor", "Y columns", Y.cols(), num_parameters());
    MatX out(Y.rows(), num_base());
    for (int k = 0; k < num_base(); k++) {
        out.col(k) = Y.col(independent[k]);
    }
    return out;
}

std::string BaseParameters::describe(int k) const {
    if (k < 0 || k >= num_base()) {
        throw RaptorError("BaseParameters::describe: index " + std::to_string(k) +
                          " out of range (" + std::to_string(num_base()) + " base parameters)");
    }
    std::ostringstream out;
    out.precision(4);
    out << full_names[independent[k]];
    for (int c = 0; c < num_parameters(); c++) {
        const double x = K(k, c);
        if (c == independent[k] || std::abs(x) < 1e-6) {
            continue;
        }
        out << (x < 0 ? " - " : " + ");
        if (std::abs(std::abs(x) - 1.0) > 1e-12) {
            out << std::abs(x) << " ";
        }
        out << full_names[c];
    }
    return out.str();
}

}  // namespace RAPTOR
