// Torque certification for every t: the interval RNEA encloses the library's RNEA at random
// states in random boxes (Gen3; the mimic Panda), a payload mass range holds the payload's
// gravity torque, a torque peak between two of 1000 samples is never certified, and a Fourier
// excitation trajectory's torques are certified for every t.
#include "CertifyTorques.h"
#include <boost/test/unit_test.hpp>

#include <random>

#include "DynamicsFixtures.h"
#include "FourierCurves.h"
#include "FrameKinematics.h"
#include "Polynomial.h"
#include "Rnea.h"
#include "TrajectoryChecks.h"

BOOST_AUTO_TEST_SUITE(test_CertifyTorques)

using namespace RAPTOR;

namespace {

std::vector<Interval> box(const VecX& x, double width) {
    std::vector<Interval> out;
    for (int j = 0; j < x.size(); j++) {
        out.emplace_back(x(j), x(j) + width);
    }
    return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(interval_rnea_encloses_the_point_rnea) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> f(0.0, 1.0);
    int model_index = 0;
    // The Gen3, the mimic Panda and random chains (revolute, continuous and prismatic joints in
    // any direction, fixed joints between, random inertias, damping, armature and friction).
    for (auto model :
         {test::kinova(),
          test::load(std::string(RAPTOR_ROBOTS_DIR) + "/franka-panda/panda_mimic.urdf"),
          test::load(
              test::write_urdf("interval_rnea_chain_31", test::random_chain_urdf(31, 6, true))),
          test::load(
              test::write_urdf("interval_rnea_chain_32", test::random_chain_urdf(32, 8, true)))}) {
        IntervalRnea rnea(model);
        const int nv = model->nv();
        const bool real_arm = model_index++ < 2;  // random chains: heavy links, friction
        for (int trial = 0; trial < 20; trial++) {
            const double width = trial < 10 ? 1e-4 : 0.05;
            const VecX q0 = test::random_vector(nv, trial, -2, 2),
                       v0 = test::random_vector(nv, trial + 100, -1.5, 1.5),
                       a0 = test::random_vector(nv, trial + 200, -5, 5);
            rnea.compute(box(q0, width), box(v0, width), box(a0, width));
            for (int sample = 0; sample < 10; sample++) {
                VecX q = q0, v = v0, a = a0;
                for (int j = 0; j < nv; j++) {
                    q(j) += f(rng) * width;
                    v(j) += f(rng) * width;
                    a(j) += f(rng) * width;
                }
                const VecX tau = RAPTOR::rnea(model, q, v, a);
                for (int j = 0; j < nv; j++) {
                    BOOST_REQUIRE(rnea.tau[j].lo <= tau(j) + 1e-9);
                    BOOST_REQUIRE(tau(j) - 1e-9 <= rnea.tau[j].hi);
                }
            }
            if (trial < 10 && real_arm) {  // narrow boxes, narrow enclosures (the naive products
                                           // overestimate)
                for (int j = 0; j < nv; j++) {
                    BOOST_TEST(rnea.tau[j].width() < 0.5);
                }
            }
        }
    }
    BOOST_CHECK_THROW(IntervalRnea(test::kinova(), {-0.1}), RaptorError);
}

BOOST_AUTO_TEST_CASE(a_payload_range_holds_the_payload_torque) {
    // At rest the payload's torque is J_p^T m (-g), J_p its point's position Jacobian.
    auto model = test::kinova();
    const int nv = model->nv();
    const VecX q = test::random_vector(nv, 4, -1.5, 1.5), zero = VecX::Zero(nv);
    const int body = nv - 1;
    const Eigen::Vector3d offset(0.0, 0.02, 0.1);
    const std::string frame = model->frames()[0].name;
    int frame_of_body = -1;
    for (size_t k = 0; k < model->frames().size(); k++) {
        if (model->frames()[k].body == body) {
            frame_of_body = static_cast<int>(k);
            break;
        }
    }
    BOOST_REQUIRE(frame_of_body >= 0);
    const Frame& fr = model->frames()[frame_of_body];
    // The payload point in that frame: the frame's placement inverted onto the body offset.
    const Transform to_point =
        fr.placement.inverse() * Transform(Eigen::Matrix3d::Identity(), offset);
    FrameKinematics point(model, fr.name, to_point);
    point.compute(q, true);
    const VecX nominal = RAPTOR::rnea(model, q, zero, zero);
    for (double mass : {0.5, 1.2}) {
        const VecX expected =
            nominal + point.jacobian_position.transpose() * (mass * -model->gravity());
        InertiaUncertainty payload;
        payload.payload_body = body;
        payload.payload_offset = offset;
        payload.payload_mass_lo = 0.5;
        payload.payload_mass_hi = 1.2;
        IntervalRnea rnea(model, payload);
        rnea.compute(box(q, 0.0), box(zero, 0.0), box(zero, 0.0));
        for (int j = 0; j < nv; j++) {
            BOOST_TEST(rnea.tau[j].lo <= expected(j) + 1e-9);
            BOOST_TEST(expected(j) <= rnea.tau[j].hi + 1e-9);
        }
    }
    // A 10 % range on every link holds the nominal torques and is wider than none.
    IntervalRnea exact(model), uncertain(model, {0.1});
    exact.compute(box(q, 0.0), box(zero, 0.0), box(zero, 0.0));
    uncertain.compute(box(q, 0.0), box(zero, 0.0), box(zero, 0.0));
    for (int j = 0; j < nv; j++) {
        BOOST_TEST(uncertain.tau[j].contains(nominal(j)));
        BOOST_TEST(uncertain.tau[j].width() >= exact.tau[j].width());
    }
    BOOST_TEST(uncertain.tau[1].width() > 0.1 * std::abs(nominal(1)));
}

BOOST_AUTO_TEST_CASE(a_torque_peak_between_samples_is_never_certified) {
    // A fast swing of the Gen3: the bound halfway between the largest |tau_j| of 1000 samples
    // and its certified maximum (the samples call it clean) is violated or undecided.
    auto model = test::kinova();
    const int nv = model->nv();
    auto traj = std::make_shared<Polynomial>(1.0, 16, nv, Chebyshev, 5);
    VecX z = VecX::Zero(traj->varLength);
    for (int j = 0; j < nv; j++) {
        z(j * 6 + 0) = 0.2 * j;
        z(j * 6 + 2) = 3.0 * std::cos(1.0 + j);
        z(j * 6 + 3) = -4.0 * std::sin(2.0 * j);
    }
    auto dynamics = std::make_shared<InverseDynamics>(model, traj);
    const VecX big = VecX::Constant(nv, 1e6);
    TorqueLimits loose(dynamics, big);
    int peaks = 0;
    for (int j = 0; j < nv; j++) {
        double sampled = -1e300;
        VecX q, q_d, q_dd;
        for (int k = 0; k < 1000; k++) {
            traj->compute(z, k / 999.0, q, q_d, q_dd);
            sampled = std::max(sampled, RAPTOR::rnea(model, q, q_d, q_dd)(j));
        }
        // The true maximum of tau_j: the certified margin against a far upper bound.
        VecX upper = big, lower = -big;
        const double far = 1e3;
        upper(j) = far;
        TorqueLimits probe(dynamics, lower, upper);
        CertifySettings fine;
        fine.torque_tolerance = 1e-6;
        fine.torque_relative_tolerance = 0.0;
        const FamilyCertificate p = certify_torques(probe, z, fine);
        BOOST_REQUIRE(p.verdict == Verdict::Certified);
        const double true_max_lo = far - p.worst.margin_attained;  // attained: a lower bound
        if (p.worst.joint != j || true_max_lo - sampled < 1e-7) {
            continue;  // the maximum sits at a sample (an end)
        }
        peaks++;
        upper(j) = 0.5 * (sampled + true_max_lo);
        TorqueLimits tight(dynamics, lower, upper);
        const FamilyCertificate f = certify_torques(tight, z);
        BOOST_TEST(f.verdict != Verdict::Certified, "joint " << j << ": " << f.describe());
    }
    BOOST_TEST_MESSAGE(peaks << " torque maxima between samples");
    BOOST_TEST(peaks >= 2);
}

BOOST_AUTO_TEST_CASE(an_excitation_trajectory_is_certified_for_every_t) {
    // An identification excitation (a fixed-frequency Fourier series: enclosing pieces with a
    // Taylor remainder): limits 5 % above the dense-sampled |tau_j| are certified, and the
    // certified margin holds at 100,000 random times.
    auto model = test::kinova();
    const int nv = model->nv();
    const double T = 2.0;
    auto traj = std::make_shared<FixedFrequencyFourierCurves>(T, 9, nv, Uniform, 3, M_PI);
    const VecX z = 0.3 * test::random_vector(traj->varLength, 17);
    auto dynamics = std::make_shared<InverseDynamics>(model, traj);
    VecX dense = VecX::Zero(nv), q, q_d, q_dd;
    for (int k = 0; k <= 2000; k++) {
        traj->compute(z, T * k / 2000, q, q_d, q_dd);
        dense = dense.cwiseMax(RAPTOR::rnea(model, q, q_d, q_dd).cwiseAbs());
    }
    const VecX limit = 1.05 * dense + VecX::Constant(nv, 0.5);
    TorqueLimits block(dynamics, limit);
    const FamilyCertificate f = certify_torques(block, z);
    BOOST_REQUIRE(f.verdict == Verdict::Certified);
    BOOST_TEST(f.worst.margin <= (limit - dense).minCoeff());
    BOOST_TEST(f.worst.margin > 0.0);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> uniform(0.0, T);
    for (int k = 0; k < 100000; k++) {
        traj->compute(z, uniform(rng), q, q_d, q_dd);
        const VecX tau = RAPTOR::rnea(model, q, q_d, q_dd);
        BOOST_TEST((limit - tau.cwiseAbs()).minCoeff() >= f.worst.margin - 1e-9);
    }
}

BOOST_AUTO_TEST_SUITE_END()
