// The simulated Gen3-with-payload experiment shared by the identification tests.
#ifndef RAPTOR_TESTS_SYSTEM_IDENTIFICATION_FIXTURES_H
#define RAPTOR_TESTS_SYSTEM_IDENTIFICATION_FIXTURES_H

#include <random>

#include "DynamicsFixtures.h"
#include "FourierCurves.h"
#include "IdentifiedUrdf.h"
#include "SimulatedExperiment.h"

namespace RAPTOR {
namespace test {

inline std::string gen3_path() {
    return std::string(RAPTOR_ROBOTS_DIR) + "/kinova-gen3/gen3.urdf";
}

/// The known answer: a 1.2 kg payload 6 cm out from the tool flange (end_effector_link),
/// slightly off-axis, and friction, armature and offsets on every joint.
struct Gen3Truth {
    RigidBodyInertia payload_in_flange;
    VecX coulomb, viscous, armature, offsets;
    std::shared_ptr<const Model> model;  // the Gen3 with all of the above
    Gen3Truth() {
        payload_in_flange.mass = 1.2;
        payload_in_flange.com = Eigen::Vector3d(0.015, -0.01, 0.06);
        payload_in_flange.inertia_com = Eigen::Vector3d(2.2e-3, 1.8e-3, 1.2e-3).asDiagonal();
        payload_in_flange.inertia_com(0, 1) = payload_in_flange.inertia_com(1, 0) = 2e-4;
        coulomb.resize(7);
        coulomb << 1.4, 1.6, 1.2, 1.3, 0.8, 0.7, 0.75;
        viscous.resize(7);
        viscous << 3.0, 2.8, 2.2, 2.5, 1.2, 1.1, 1.0;
        armature.resize(7);
        armature << 0.43, 0.43, 0.43, 0.43, 0.24, 0.24, 0.24;
        offsets.resize(7);
        offsets << 0.3, -0.5, 0.2, 0.1, -0.15, 0.05, 0.1;
        IdentifiedChanges changes;
        changes.payload_parent = "end_effector_link";
        changes.payload_name = "true_payload";
        changes.payload = payload_in_flange;
        const Model published = Model::from_urdf(gen3_path());
        for (int j = 0; j < 7; j++) {
            changes.friction[published.joint_names()[j]] = coulomb(j);
            changes.damping[published.joint_names()[j]] = viscous(j);
        }
        const std::string path =
            write_urdf("gen3_true_payload", identified_urdf(gen3_path(), changes));
        model = std::make_shared<const Model>(Model::from_urdf(path).with_armature(armature));
    }
    /// The payload in the frame of the Gen3's last body (bracelet_link), where it is identified.
    RigidBodyInertia payload_in_last_body(const Model& published) const {
        const Frame& flange = published.frames()[published.frame_id("end_effector_link")];
        return payload_in_flange.transformed(flange.placement);
    }
};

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
