// Excitation coefficients shared by the identification tests (the simulated Gen3 with its
// payload is Examples/Kinova/SystemIdentification/KinovaIdentification.h).
#ifndef RAPTOR_TESTS_SYSTEM_IDENTIFICATION_FIXTURES_H
#define RAPTOR_TESTS_SYSTEM_IDENTIFICATION_FIXTURES_H

#include <random>

#include "DynamicsFixtures.h"
#include "FourierCurves.h"

namespace RAPTOR {
namespace test {

/// A Fourier excitation over T = 10 s (w = 2 pi / T, 5 harmonics) with random coefficients:
/// velocities under 1 rad/s, positions within about 1.5 rad of zero.
inline VecX excitation_coefficients(unsigned seed, int nv = 7, int degree = 5) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    VecX z(nv * (2 * degree + 1));
    for (int j = 0; j < nv; j++) {
        for (int l = 1; l <= degree; l++) {
            z(j * (2 * degree + 1) + 2 * (l - 1)) = 0.4 * u(rng) / l;
            z(j * (2 * degree + 1) + 2 * (l - 1) + 1) = 0.4 * u(rng) / l;
        }
        z(j * (2 * degree + 1) + 2 * degree) = 0.3 * u(rng);
    }
    return z;
}

}  // namespace test
}  // namespace RAPTOR

#endif
