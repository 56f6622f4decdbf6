#ifndef RAPTOR_JOINT_SAMPLES_H
#define RAPTOR_JOINT_SAMPLES_H

#include <string>

#include "Utils.h"

namespace RAPTOR {

/// Samples of an experiment in joint space: row s of each matrix is the sample at time t(s).
///   t     dim S (seconds, increasing)
///   q     S x nv  positions
///   q_d   S x nv  velocities      (0 x 0 unless has_velocities)
///   q_dd  S x nv  accelerations   (0 x 0 unless has_accelerations)
///   tau   S x nv  measured joint torques (forces for prismatic joints)
struct JointSamples {
    VecX t;
    MatX q, q_d, q_dd, tau;
    bool has_velocities = false;
    bool has_accelerations = false;

    int size() const { return static_cast<int>(t.size()); }
    int nv() const { return static_cast<int>(q.cols()); }
    /// Samples [begin, begin + count), for a training / held-out split.
    JointSamples segment(int begin, int count) const;
};

/// Reads a CSV file with a header line naming the columns, in this order:
///   t, q1 .. qn, [qd1 .. qdn, [qdd1 .. qddn]], tau1 .. taun
/// (n = nv, joints in the model's order; velocities and accelerations are optional, in that
/// order). Lines starting with '#' and empty lines are skipped. RaptorError names the file,
/// the line and the column for a wrong header, a wrong number of fields, a field that is not a
/// finite number, or a time that does not increase.
JointSamples read_joint_samples(const std::string& path, int nv);
/// Writes the same format (full precision), with the velocity / acceleration columns present
/// when the samples have them.
void write_joint_samples(const std::string& path, const JointSamples& samples,
                         const std::string& comment = "");

/// Zero-phase low-pass filter: a second-order Butterworth section (bilinear transform with
/// pre-warping) run forward and then backward over each column, so that the result has no
/// delay and the magnitude of a 4th-order filter (|H|^2 of the section: -6 dB at the cutoff).
/// The ends are padded by odd reflection (round(3 fs / fc) samples, at most the data length - 1)
/// and the filter starts in its steady state, to keep the ends from ringing.
/// x: S x n, one signal per column; sample_rate and cutoff in Hz, 0 < cutoff < sample_rate / 2.
MatX zero_phase_lowpass(const MatX& x, double sample_rate, double cutoff);

/// Filters and differentiates what is missing: without velocities, q is filtered and
/// differentiated twice (central differences, second-order one-sided at the ends); with
/// velocities but no accelerations, q_d is filtered and differentiated once (and q filtered too).
/// The torques are left as measured unless filter_torques: their noise is white and averages
/// out in least squares, while filtering them smears the step that Coulomb friction makes at
/// each velocity reversal into a ramp that the fit reads as viscous friction (measured on the
/// simulated Gen3, tests/Identification.cpp: filtered at 4 Hz, Coulomb friction came out 6-12%
/// low, viscous 8-50% high and the payload's centre of mass 11 mm off; unfiltered, within 1%,
/// 1% and 0.8 mm). Then trim samples are dropped at each end, where the
/// filter's padding and the one-sided differences are least accurate (default: one period of
/// the cutoff, round(fs / fc)). Needs uniform sampling (within 1e-6 relative): RaptorError
/// naming the first sample whose interval differs.
JointSamples estimate_derivatives(const JointSamples& samples, double cutoff, int trim = -1,
                                  bool filter_torques = false);

}  // namespace RAPTOR

#endif
