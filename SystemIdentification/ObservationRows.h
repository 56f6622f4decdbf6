#ifndef RAPTOR_OBSERVATION_ROWS_H
#define RAPTOR_OBSERVATION_ROWS_H

#include <vector>

#include "JointSamples.h"
#include "Regressor.h"

namespace RAPTOR {

/// The linear observation model A pi = b + noise over an experiment, with the full parameter
/// vector's columns (Regressor's layout, dim P = 10 nb + 4 nv):
///   A    rows x P
///   b    dim rows (measured torques, or their integrals)
///   dof  dim rows, the DOF each row belongs to (for per-joint weights and errors)
struct ObservationRows {
    MatX A;
    VecX b;
    std::vector<int> dof;
    int rows() const { return static_cast<int>(b.size()); }
};

/// Inverse-dynamics rows: per sample s and DOF j, A = Y(q_s, q_d_s, q_dd_s), b = tau_s.
/// The samples need velocities and accelerations (estimate_derivatives); RaptorError otherwise.
ObservationRows dynamics_rows(Regressor& regressor, const JointSamples& samples);

/// Momentum rows, which need no accelerations (Gautier, "Dynamic identification of robots with
/// power model", 1997, in its momentum form; Khalil and Dombre 2002, 12.6): over each window
/// [t0, t1] of `window` sample intervals (consecutive windows share an end sample),
///   int tau dt = [Y_momentum pi]_t0^t1 - int Y_momentum_rate pi dt
///                + int (f_c sign(v) + f_v v + tau_0) dt,
/// from tau_rigid = dp/dt - (C^T v - g) with p = M(q) v (armature included). Integrals by the
/// trapezoidal rule on the samples; b = int tau dt. The samples need velocities.
ObservationRows momentum_rows(Regressor& regressor, const JointSamples& samples, int window);

}  // namespace RAPTOR

#endif
