#include "ObservationRows.h"

namespace RAPTOR {

ObservationRows dynamics_rows(Regressor& regressor, const JointSamples& samples) {
    const int nv = regressor.model->nv(), S = samples.size();
    check_size("dynamics_rows", "samples' joints", samples.nv(), nv);
    if (!samples.has_velocities || !samples.has_accelerations) {
        throw RaptorError(
            "dynamics_rows: the samples have no velocities or accelerations (estimate them with "
            "estimate_derivatives, or use momentum_rows, which needs no accelerations)");
    }
    ObservationRows rows;
    rows.A.resize(S * nv, regressor.num_parameters());
    rows.b.resize(S * nv);
    rows.dof.resize(S * nv);
    for (int s = 0; s < S; s++) {
        regressor.compute(samples.q.row(s).transpose(), samples.q_d.row(s).transpose(),
                          samples.q_dd.row(s).transpose());
        rows.A.middleRows(s * nv, nv) = regressor.Y;
        rows.b.segment(s * nv, nv) = samples.tau.row(s).transpose();
        for (int j = 0; j < nv; j++) {
            rows.dof[s * nv + j] = j;
        }
    }
    return rows;
}

ObservationRows momentum_rows(Regressor& regressor, const JointSamples& samples, int window) {
    const int nv = regressor.model->nv(), S = samples.size(), nb = regressor.model->nb();
    const int P = regressor.num_parameters();
    check_size("momentum_rows", "samples' joints", samples.nv(), nv);
    if (!samples.has_velocities) {
        throw RaptorError(
            "momentum_rows: the samples have no velocities (estimate them with "
            "estimate_derivatives)");
    }
    if (window < 1 || window > S - 1) {
        throw RaptorError("momentum_rows: window of " + std::to_string(window) +
                          " intervals, need 1 .. " + std::to_string(S - 1) + " for " +
                          std::to_string(S) + " samples");
    }
    // Per sample: the momentum regressor, and the integrand (joint-space columns less the
    // momentum rate).
    std::vector<MatX> momentum(S), integrand(S);
    for (int s = 0; s < S; s++) {
        const VecX q = samples.q.row(s).transpose(), v = samples.q_d.row(s).transpose();
        regressor.compute_momentum(q, v);
        momentum[s] = regressor.Y_momentum;
        integrand[s] = -regressor.Y_momentum_rate;
        for (int j = 0; j < nv; j++) {
            const int c = kBodyParameters * nb + kJointParameters * j;
            integrand[s](j, c) += sign(v(j));
            integrand[s](j, c + 1) += v(j);
            integrand[s](j, c + 3) += 1.0;
        }
    }
    const int windows = (S - 1) / window;
    ObservationRows rows;
    rows.A = MatX::Zero(windows * nv, P);
    rows.b = VecX::Zero(windows * nv);
    rows.dof.resize(windows * nv);
    for (int w = 0; w < windows; w++) {
        const int s0 = w * window, s1 = s0 + window;
        auto A = rows.A.middleRows(w * nv, nv);
        auto b = rows.b.segment(w * nv, nv);
        A = momentum[s1] - momentum[s0];
        for (int s = s0; s < s1; s++) {
            const double dt = samples.t(s + 1) - samples.t(s);
            A += 0.5 * dt * (integrand[s] + integrand[s + 1]);
            b += 0.5 * dt * (samples.tau.row(s) + samples.tau.row(s + 1)).transpose();
        }
        for (int j = 0; j < nv; j++) {
            rows.dof[w * nv + j] = j;
        }
    }
    return rows;
}

}  // namespace RAPTOR
