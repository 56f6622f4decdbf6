#include "SimulatedExperiment.h"

#include <cmath>
#include <random>

#include "Rnea.h"

namespace RAPTOR {

JointSamples simulate_experiment(std::shared_ptr<const Model> truth, const Trajectories& trajectory,
                                 const VecX& z, double duration, double sample_rate,
                                 const VecX& offsets, const MeasurementNoise& noise) {
    if (!truth) {
        throw RaptorError("simulate_experiment: model is null");
    }
    const int nv = truth->nv();
    check_size("simulate_experiment", "trajectory joints", trajectory.Nact, nv);
    if (offsets.size() != 0) {
        check_size("simulate_experiment", "offsets", offsets.size(), nv);
    }
    if (!(duration > 0.0) || !(sample_rate > 0.0)) {
        throw RaptorError("simulate_experiment: duration and sample_rate must be positive");
    }
    if (noise.torque_std < 0.0 || noise.torque_resolution < 0.0 ||
        noise.position_resolution < 0.0) {
        throw RaptorError("simulate_experiment: noise sizes must be >= 0");
    }
    const int S = static_cast<int>(std::floor(duration * sample_rate + 1e-9)) + 1;
    JointSamples out;
    out.t.resize(S);
    out.q.resize(S, nv);
    out.tau.resize(S, nv);
    Rnea rnea(truth);
    std::mt19937 rng(noise.seed);
    std::normal_distribution<double> gauss(0.0, 1.0);
    const auto quantize = [](double x, double step) {
        return step > 0.0 ? step * std::round(x / step) : x;
    };
    VecX q, q_d, q_dd;
    for (int s = 0; s < S; s++) {
        const double t = s / sample_rate;
        trajectory.compute(z, t, q, q_d, q_dd);
        rnea.compute(q, q_d, q_dd);
        out.t(s) = t;
        for (int j = 0; j < nv; j++) {
            out.q(s, j) = quantize(q(j), noise.position_resolution);
            const double tau =
                rnea.tau(j) + (offsets.size() ? offsets(j) : 0.0) + noise.torque_std * gauss(rng);
            out.tau(s, j) = quantize(tau, noise.torque_resolution);
        }
    }
    return out;
}

}  // namespace RAPTOR
