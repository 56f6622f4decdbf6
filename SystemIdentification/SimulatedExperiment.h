#ifndef RAPTOR_SIMULATED_EXPERIMENT_H
#define RAPTOR_SIMULATED_EXPERIMENT_H

#include <memory>

#include "JointSamples.h"
#include "Model.h"
#include "Trajectories.h"

namespace RAPTOR {

/// What a joint logger adds to the truth.
struct MeasurementNoise {
    double torque_std = 0.0;           // white Gaussian torque noise (N m, or N), per sample
    double torque_resolution = 0.0;    // the torque reading's quantization step (0: none)
    double position_resolution = 0.0;  // the encoders' quantization step (rad or m; 0: none)
    unsigned seed = 1;
};

/// A simulated experiment with a known answer: `trajectory` (at parameters z, evaluated with
/// compute(z, t, ...)) sampled at sample_rate Hz over [0, duration]; the torques are the truth
/// model's inverse dynamics (with its damping, friction and armature) plus offsets (dim nv, or
/// empty for none), then the noise: positions rounded to position_resolution, torques plus
/// Gaussian noise rounded to torque_resolution. Like a joint logger, it records positions and
/// torques only (has_velocities = false).
JointSamples simulate_experiment(std::shared_ptr<const Model> truth, const Trajectories& trajectory,
                                 const VecX& z, double duration, double sample_rate,
                                 const VecX& offsets, const MeasurementNoise& noise);

}  // namespace RAPTOR

#endif
