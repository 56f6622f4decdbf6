// Identification on simulated data with a known answer: the Gen3 carrying a payload.
#include <boost/test/unit_test.hpp>

#include "LeastSquares.h"
#include "LogCholesky.h"
#include "PayloadIdentification.h"
#include "Rnea.h"
#include "SystemIdentification/KinovaIdentification.h"
#include "SystemIdentificationFixtures.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_Identification)

using namespace RAPTOR;

namespace {

/// Noise of the stated size: torque sensors 0.05 N m rms, read in 0.01 N m steps; 16-bit
/// encoders (2 pi / 65536 = 9.6e-5 rad).
MeasurementNoise stated_noise() {
    return Kinova::logger_noise(1.0, 7);
}

struct Experiment {
    Kinova::SimulatedGen3 truth;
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

BOOST_AUTO_TEST_CASE(base_parameters_by_weighted_least_squares) {
    const Experiment e(stated_noise());
    const BaseParameters base(e.published, 200, 1, Kinova::BASE_THRESHOLD);
    Regressor regressor(e.published);
    const int training = static_cast<int>(0.7 * e.samples.size());
    const ObservationRows train = dynamics_rows(regressor, e.samples.segment(0, training));
    const ObservationRows held_out =
        dynamics_rows(regressor, e.samples.segment(training, e.samples.size() - training));
    const LinearFit fit = fit_base_parameters(base, train);
    const PredictionError error = prediction_error(base, held_out, fit.estimate);
    // The truth's base parameters: the model with the payload lumped into its last body.
    const VecX truth = base.base_parameters(model_parameters(*e.truth.model, e.truth.offsets));
    int within_3 = 0;
    double worst = 0.0;
    for (int k = 0; k < base.num_base(); k++) {
        const double z = std::abs(fit.estimate(k) - truth(k)) / fit.standard_error(k);
        within_3 += z < 3.0;
        worst = std::max(worst, z);
    }
    BOOST_TEST_MESSAGE("held-out relative torque error "
                       << error.total_relative << ", " << within_3 << " of " << base.num_base()
                       << " within 3 standard errors (worst " << worst << ")");
    BOOST_TEST(error.total_relative < 0.02);  // the noise floor is about 1.2%
    BOOST_TEST(within_3 >= 0.9 * base.num_base());
    // The unweighted fit gives the same estimate to within its errors.
    const LinearFit ordinary = fit_base_parameters(base, train, false);
    BOOST_TEST(prediction_error(base, held_out, ordinary.estimate).total_relative < 0.02);
}

BOOST_AUTO_TEST_CASE(identified_urdf_loads_and_matches_the_truth) {
    const Kinova::SimulatedGen3 truth;
    const auto published = test::kinova();
    // Writing the true payload (in the last body's frame) and friction back gives the truth.
    IdentifiedChanges changes;
    changes.payload_parent = published->body_names().back();
    changes.payload = truth.payload_in_last_body(*published);
    for (int j = 0; j < 7; j++) {
        changes.friction[published->joint_names()[j]] = truth.coulomb(j);
        changes.damping[published->joint_names()[j]] = truth.viscous(j);
    }
    const std::string path = "/tmp/raptor_test_identified.urdf";
    write_identified_urdf(published->source(), changes, path);
    const auto loaded =
        std::make_shared<const Model>(Model::from_urdf(path).with_armature(truth.armature));
    Rnea a(loaded), b(truth.model);
    std::mt19937 rng(21);
    double worst = 0.0;
    for (int trial = 0; trial < 10; trial++) {
        const VecX q = test::random_state(7, rng, 2.0), v = test::random_state(7, rng, 1.0),
                   acc = test::random_state(7, rng, 3.0);
        a.compute(q, v, acc);
        b.compute(q, v, acc);
        worst = std::max(worst, (a.tau - b.tau).cwiseAbs().maxCoeff());
    }
    BOOST_TEST(worst < 1e-9);
    // Refusals name what is wrong.
    const auto refused = [&](IdentifiedChanges c, const std::string& expected) {
        BOOST_CHECK_EXCEPTION(identified_urdf(published->source(), c), RaptorError,
                              [&](const RaptorError& e) {
                                  return std::string(e.what()).find(expected) != std::string::npos;
                              });
    };
    IdentifiedChanges c = changes;
    c.payload_parent = "no_such_link";
    refused(c, "no link 'no_such_link'");
    c = changes;
    c.payload_name = "bracelet_link";
    refused(c, "the payload's name 'bracelet_link' is taken");
    c = changes;
    c.friction["no_such_joint"] = 1.0;
    refused(c, "no joint 'no_such_joint'");
    c = changes;
    c.damping[published->joint_names()[0]] = -1.0;
    refused(c, "damping must be >= 0");
}

BOOST_AUTO_TEST_SUITE_END()
