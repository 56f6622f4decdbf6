#ifndef RAPTOR_KINOVA_CONSTANTS_H
#define RAPTOR_KINOVA_CONSTANTS_H

// Limits of the Kinova Gen3 7-DOF arm from the Gen3 user guide, as trajectory planners for this
// arm use them (shared/reference/kinova-gen3-parameters.md). The URDF's own effort and velocity
// figures (39 / 9 N m, 1.3963 / 1.2218 rad/s) are more conservative; both are available: the
// URDF's through Model, these here.

#include <cmath>
#include <limits>

namespace RAPTOR {
namespace Kinova {

constexpr int NUM_JOINTS = 7;
constexpr double DEG = M_PI / 180.0;
constexpr double INF = std::numeric_limits<double>::infinity();

/// Position limits (rad); joints 1, 3, 5, 7 are continuous.
constexpr double JOINT_LIMITS_LOWER[NUM_JOINTS] = {-INF, -128.9 * DEG, -INF, -147.8 * DEG,
                                                   -INF, -120.3 * DEG, -INF};
constexpr double JOINT_LIMITS_UPPER[NUM_JOINTS] = {INF, 128.9 * DEG, INF, 147.8 * DEG,
                                                   INF, 120.3 * DEG, INF};
/// Velocity limits (rad/s), symmetric.
constexpr double VELOCITY_LIMITS[NUM_JOINTS] = {100 * DEG, 100 * DEG, 100 * DEG, 100 * DEG,
                                                180 * DEG, 180 * DEG, 180 * DEG};
/// Acceleration limits (rad/s^2), symmetric.
constexpr double ACCELERATION_LIMITS[NUM_JOINTS] = {297.94 * DEG, 297.94 * DEG, 297.94 * DEG,
                                                    297.94 * DEG, 572.95 * DEG, 572.95 * DEG,
                                                    572.95 * DEG};
/// Torque limits (N m): 0.9 times the hard limits, symmetric.
constexpr double TORQUE_LIMITS[NUM_JOINTS] = {90.0, 90.0, 90.0, 90.0, 45.0, 45.0, 45.0};
/// Armature (reflected motor inertia, kg m^2): the project's estimate from the gear ratio and
/// rotor inertia of the large and small actuators, which the identification example's simulated
/// Gen3 uses. The URDF has no armature: torques computed from it alone leave out a_j * q_dd_j.
constexpr double ARMATURE_ESTIMATE[NUM_JOINTS] = {0.43, 0.43, 0.43, 0.43, 0.24, 0.24, 0.24};

}  // namespace Kinova
}  // namespace RAPTOR

#endif
