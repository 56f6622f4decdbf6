// Identification on simulated data with a known answer: the Gen3 carrying a payload.
#define BOOST_TEST_MODULE Identification
#include <boost/test/unit_test.hpp>

#include "LeastSquares.h"
#include "LogCholesky.h"
#include "PayloadIdentification.h"
#include "Rnea.h"
#include "SystemIdentificationFixtures.h"

using namespace RAPTOR;

namespace {

/// Noise of the stated size: torque sensors 0.05 N m rms, read in 0.01 N m steps; 16-bit
/// encoders (2 pi / 65536 = 9.6e-5 rad).
MeasurementNoise stated_noise() {
    MeasurementNoise noise;
    noise.torque_std = 0.05;
    noise.torque_resolution = 0.01;
    noise.position_resolution = 2.0 * M_PI / 65536.0;
    noise.seed = 7;
    return noise;
}

struct Experiment {
    test::Gen3Truth truth;
    std::shared_ptr<const Model> published = test::kinova();
    JointSamples raw, samples;
    Experiment(const MeasurementNoise& noise, double cutoff = 4.0) {
        const double T = 10.0;
        FixedFrequencyFourierCurves traj(T, 2, 7, TimeDiscretization::Uniform, 5, 2.0 * M_PI / T);
        raw = simulate_experiment(truth.model, traj, test::excitation_coefficients(3), T, 200.0,
                                  truth.offsets, noise);
        samples = estimate_derivatives(raw, cutoff);
    }
};

void check_payload(const PayloadEstimate& estimate, const Experiment& e, const char* method,
                   double mass_tolerance, double com_tolerance) {
    const RigidBodyInertia truth = e.truth.payload_in_last_body(*e.published);
    const double mass_error = std::abs(estimate.inertia.mass - truth.mass) / truth.mass;
    const double com_error = (estimate.inertia.com - truth.com).norm();
    BOOST_TEST_MESSAGE(method << ": mass " << estimate.inertia.mass << " (true " << truth.mass
                              << ", " << 100 * mass_error << "%, se " << estimate.standard_error(0)
                              << "), com error " << 1000 * com_error << " mm, "
                              << estimate.iterations << " iterations, " << estimate.solve_time
                              << " s");
    BOOST_TEST(mass_error < mass_tolerance, method << ": mass error " << mass_error);
    BOOST_TEST(com_error < com_tolerance, method << ": com error " << com_error);
    for (int j = 0; j < 7; j++) {
        const VecX phi = estimate.joint_parameters.segment(4 * j, 4);
        BOOST_TEST_MESSAGE("  joint " << j + 1 << ": coulomb " << phi(0) << " ("
                                      << e.truth.coulomb(j) << "), viscous " << phi(1) << " ("
                                      << e.truth.viscous(j) << "), armature " << phi(2) << " ("
                                      << e.truth.armature(j) << "), offset " << phi(3) << " ("
                                      << e.truth.offsets(j) << ")");
        BOOST_TEST(std::abs(phi(0) - e.truth.coulomb(j)) < 0.1 * e.truth.coulomb(j),
                   method << ": Coulomb friction of joint " << j + 1);
        BOOST_TEST(std::abs(phi(1) - e.truth.viscous(j)) < 0.1 * e.truth.viscous(j),
                   method << ": viscous friction of joint " << j + 1);
    }
    BOOST_TEST(pseudo_inertia_min_eigenvalue(estimate.parameters) > 0.0);
}

}  // namespace

BOOST_AUTO_TEST_CASE(payload_and_friction_from_accelerations) {
    const Experiment e(stated_noise());
    Regressor regressor(e.published);
    const ObservationRows rows = dynamics_rows(regressor, e.samples);
    const PayloadEstimate estimate = identify_payload(e.published, 6, rows);
    check_payload(estimate, e, "accelerations", 0.02, 0.005);
}

BOOST_AUTO_TEST_CASE(payload_and_friction_from_momentum) {
    const Experiment e(stated_noise());
    Regressor regressor(e.published);
    const ObservationRows rows = momentum_rows(regressor, e.samples, 20);
    const PayloadEstimate estimate = identify_payload(e.published, 6, rows);
    check_payload(estimate, e, "momentum", 0.02, 0.005);
}
