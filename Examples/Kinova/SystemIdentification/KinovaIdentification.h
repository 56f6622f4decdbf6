#ifndef RAPTOR_KINOVA_IDENTIFICATION_H
#define RAPTOR_KINOVA_IDENTIFICATION_H

// The Gen3 identification set-up shared by the two examples and the tests: the exciting
// trajectory's settings, and the simulated robot with a known answer (a payload, friction,
// armature and torque offsets) with the logger's noise.

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "KinovaCollisionSpheres.h"
#include "KinovaConstants.h"
#include "RAPTOR.h"

namespace RAPTOR {
namespace Kinova {

inline VecX from_array7(const double* x) {
    return Eigen::Map<const VecX>(x, NUM_JOINTS);
}

/// Base parameters as the experiments see them: the published Gen3's 72 include three
/// combinations with singular values 1e-6 of the largest (BaseParameters.h, its README); a
/// threshold of 1e-5 keeps the 69 that data can identify.
constexpr double BASE_THRESHOLD = 1e-5;

/// The exciting trajectory (the peer's set-up: T = 10 s, N = 128): the Gen3 starts at rest at
/// its home pose, within the user guide's limits (taken on 2N instances, tightened there by
/// 0.01 rad, 0.02 rad/s, 0.05 rad/s^2 and 0.5 N m so that they hold between them), its spheres
/// above the table (z = 0) by 2 cm.
inline ExcitationSettings excitation_settings(int N = 128, int harmonics = 5) {
    ExcitationSettings s;
    s.duration = 10.0;
    s.instances = N;
    s.constraint_instances = 2 * N;
    s.position_margin = 0.01;
    s.velocity_margin = 0.02;
    s.acceleration_margin = 0.05;
    s.torque_margin = 0.5;
    s.harmonics = harmonics;
    s.q_start = (VecX(7) << 0.0, 0.26, M_PI, -2.27, 0.0, 0.96, M_PI / 2).finished();
    s.position_lower = from_array7(JOINT_LIMITS_LOWER);
    s.position_upper = from_array7(JOINT_LIMITS_UPPER);
    s.velocity_limit = from_array7(VELOCITY_LIMITS);
    s.acceleration_limit = from_array7(ACCELERATION_LIMITS);
    s.torque_limit = from_array7(TORQUE_LIMITS);
    s.spheres = collision_spheres();
    BoxObstacle table;
    table.center = Eigen::Vector3d(0.0, 0.0, -0.25);
    table.half_sizes = Eigen::Vector3d(1.5, 1.5, 0.25);
    table.name = "table";
    s.boxes = {table};
    s.safety_margin = 0.02;
    return s;
}

/// The known answer of the simulated experiment: a 1.2 kg payload 6 cm out from the tool
/// flange (end_effector_link), slightly off-axis, and friction, armature and offsets on every
/// joint (viscous and Coulomb friction of the size Gen3 actuators show, armature from the
/// gear ratio and rotor inertia of the large and small actuators).
struct SimulatedGen3 {
    RigidBodyInertia payload_in_flange;
    VecX coulomb, viscous, armature, offsets;
    std::string urdf;                    // the Gen3 with the payload and the friction, as URDF text
    std::shared_ptr<const Model> model;  // ... loaded, with the armature

    /// payload_mass: 1.2 kg for the shipped data set; another to simulate another payload.
    /// The model is loaded from a scratch URDF in the temporary folder, named after the process
    /// (tests run in parallel, with other masses).
    explicit SimulatedGen3(const std::string& gen3_urdf = std::string(RAPTOR_ROBOTS_DIR) +
                                                          "/kinova-gen3/gen3.urdf",
                           double payload_mass = 1.2) {
        const std::string scratch_path =
            (std::filesystem::temp_directory_path() /
             ("raptor_gen3_true_payload_" + std::to_string(::getpid()) + ".urdf"))
                .string();
        payload_in_flange.mass = payload_mass;
        payload_in_flange.com = Eigen::Vector3d(0.015, -0.01, 0.06);
        payload_in_flange.inertia_com = Eigen::Vector3d(2.2e-3, 1.8e-3, 1.2e-3).asDiagonal();
        payload_in_flange.inertia_com(0, 1) = payload_in_flange.inertia_com(1, 0) = 2e-4;
        coulomb = (VecX(7) << 1.4, 1.6, 1.2, 1.3, 0.8, 0.7, 0.75).finished();
        viscous = (VecX(7) << 3.0, 2.8, 2.2, 2.5, 1.2, 1.1, 1.0).finished();
        armature = from_array7(ARMATURE_ESTIMATE);
        offsets = (VecX(7) << 0.3, -0.5, 0.2, 0.1, -0.15, 0.05, 0.1).finished();
        IdentifiedChanges changes;
        changes.payload_parent = "end_effector_link";
        changes.payload_name = "true_payload";
        changes.payload = payload_in_flange;
        const Model published = Model::from_urdf(gen3_urdf);
        for (int j = 0; j < 7; j++) {
            changes.friction[published.joint_names()[j]] = coulomb(j);
            changes.damping[published.joint_names()[j]] = viscous(j);
        }
        urdf = identified_urdf(gen3_urdf, changes);
        std::ofstream(scratch_path) << urdf;
        model =
            std::make_shared<const Model>(Model::from_urdf(scratch_path).with_armature(armature));
    }
    /// The payload in the frame of the Gen3's last body (bracelet_link), where it is identified.
    RigidBodyInertia payload_in_last_body(const Model& published) const {
        const Frame& flange = published.frames()[published.frame_id("end_effector_link")];
        return payload_in_flange.transformed(flange.placement);
    }
};

/// The logger: torque sensors with 0.05 N m rms noise read in 0.01 N m steps; 16-bit encoders
/// (2 pi / 65536 = 9.6e-5 rad). scale multiplies the noise (for the noise study).
inline MeasurementNoise logger_noise(double scale = 1.0, unsigned seed = 7) {
    MeasurementNoise noise;
    noise.torque_std = 0.05 * scale;
    noise.torque_resolution = 0.01;
    noise.position_resolution = scale > 0.0 ? scale * 2.0 * M_PI / 65536.0 : 0.0;
    noise.seed = seed;
    return noise;
}

/// Writes / reads an exciting trajectory: "T harmonics" then z, one number per line.
inline void write_excitation(const std::string& path, double T, int harmonics, const VecX& z) {
    std::ofstream out(path);
    if (!out) {
        throw RaptorError(path + ": cannot write the file");
    }
    out.precision(17);
    out << "# FixedFrequencyFourierCurves of the Gen3: T (s), harmonics, then z\n"
        << T << " " << harmonics << "\n";
    for (int k = 0; k < z.size(); k++) {
        out << z(k) << "\n";
    }
}
inline VecX read_excitation(const std::string& path, double& T, int& harmonics) {
    std::ifstream in(path);
    if (!in) {
        throw RaptorError(path + ": cannot open the file");
    }
    std::string line;
    std::getline(in, line);  // the comment
    if (!(in >> T >> harmonics) || !(T > 0.0) || harmonics < 1) {
        throw RaptorError(path + ": line 2 must hold T > 0 and harmonics >= 1");
    }
    const int n = NUM_JOINTS * (2 * harmonics + 1);
    VecX z(n);
    for (int k = 0; k < n; k++) {
        if (!(in >> z(k))) {
            throw RaptorError(path + ": " + std::to_string(k) + " coefficients, expected " +
                              std::to_string(n));
        }
    }
    return z;
}

}  // namespace Kinova
}  // namespace RAPTOR

#endif
