// certify_limits: soundness (a certified family never violates at 100,000 random times; a peak
// between the 1000 samples that the samples call clean is never certified), tightness (the
// extremes' enclosures against dense sampling), violations with their time, value and bound,
// and bad input.
#include "CertifyLimits.h"
#include <boost/test/unit_test.hpp>

#include <random>

#include "ArmourBezierCurves.h"
#include "BSplineCurves.h"
#include "BezierCurves.h"
#include "FourierCurves.h"
#include "Plain.h"
#include "Polynomial.h"
#include "TimeScaled.h"
#include "TrajectoryChecks.h"
#include "TrajectoryGroup.h"

BOOST_AUTO_TEST_SUITE(test_CertifyLimits)

using namespace RAPTOR;

namespace {

const double inf = std::numeric_limits<double>::infinity();
const LimitedQuantity kQuantities[3] = {LimitedQuantity::Position, LimitedQuantity::Velocity,
                                        LimitedQuantity::Acceleration};

struct Case {
    std::shared_ptr<Trajectories> traj;
    VecX z;
    double T;
};

/// A trajectory of every class with polynomial pieces, random z (fixed seeds).
std::vector<Case> cases(unsigned seed) {
    std::vector<Case> out;
    auto add = [&](std::shared_ptr<Trajectories> t, const VecX& z) {
        out.push_back({t, z, t->duration_index() >= 0 ? z(t->duration_index()) : t->T});
    };
    auto poly = std::make_shared<Polynomial>(1.2, 5, 2, Uniform, 7);
    add(poly, test::random_vector(poly->varLength, seed));
    auto bezier = std::make_shared<BezierCurves>(0.9, 5, 2, Uniform, 6);
    add(bezier, test::random_vector(bezier->varLength, seed + 1));
    auto armour = std::make_shared<ArmourBezierCurves>(
        1.0, 5, 2, Uniform, test::random_vector(2, seed + 2), test::random_vector(2, seed + 3),
        test::random_vector(2, seed + 4));
    add(armour, test::random_vector(2, seed + 5));
    auto spline = std::make_shared<BSplineCurves>(1.7, 5, 2, Uniform, 5, 14);
    add(spline, test::random_vector(spline->varLength, seed + 6));
    auto path = std::make_shared<BSplineCurves>(1.0, 6, 2, Uniform, 5, 9);
    auto scaled = std::make_shared<TimeScaled>(path, 1.0);
    add(scaled, scaled->join(test::random_vector(path->varLength, seed + 7), 1.4));
    // Enclosing pieces (a Taylor remainder on each): Fourier with w in z, a group.
    auto fourier = std::make_shared<FourierCurves>(1.5, 5, 2, Uniform, 3);
    VecX zf = test::random_vector(fourier->varLength, seed + 8);
    zf(fourier->varLength - 1) = 2.0 * M_PI / 1.5;
    add(fourier, zf);
    auto group = std::make_shared<TrajectoryGroup>(std::vector<std::shared_ptr<Trajectories>>{
        std::make_shared<FixedFrequencyFourierCurves>(0.8, 4, 2, Uniform, 2, 4.0),
        std::make_shared<BezierCurves>(0.7, 4, 2, Uniform, 6)});
    add(group, test::random_vector(group->varLength, seed + 9));
    return out;
}

double quantity_at(Trajectories& traj, const VecX& z, double t, LimitedQuantity quantity, int j) {
    VecX q, q_d, q_dd;
    traj.compute(z, t, q, q_d, q_dd);
    return quantity == LimitedQuantity::Position   ? q(j)
           : quantity == LimitedQuantity::Velocity ? q_d(j)
                                                   : q_dd(j);
}

}  // namespace

BOOST_AUTO_TEST_CASE(certified_families_hold_at_random_times_and_are_tight) {
    // Bounds 5 % of the range outside the sampled extremes: certifiable; then 100,000 random
    // times of the class's own evaluation stay inside, and the extremes' enclosures hold the
    // dense maxima to 1e-8.
    std::mt19937 rng(7);
    for (const Case& c : cases(1)) {
        for (LimitedQuantity quantity : kQuantities) {
            const int joints = c.traj->Nact;
            VecX lower(joints), upper(joints), dense_max(joints), dense_min(joints);
            std::uniform_real_distribution<double> uniform(0.0, c.T);
            std::vector<double> times(100000);
            for (double& t : times) {
                t = uniform(rng);
            }
            times[0] = 0.0;  // the extremes are often at the ends
            times[1] = c.T;
            for (int j = 0; j < joints; j++) {
                double hi = -inf, lo = inf;
                for (int k = 0; k <= 2000; k++) {
                    const double x = quantity_at(*c.traj, c.z, c.T * k / 2000, quantity, j);
                    hi = std::max(hi, x);
                    lo = std::min(lo, x);
                }
                lower(j) = lo - 0.05 * (hi - lo) - 1e-6;
                upper(j) = hi + 0.05 * (hi - lo) + 1e-6;
            }
            const FamilyCertificate f =
                certify_limits(*c.traj, c.z, quantity, lower, upper, {}, {}, "test");
            BOOST_TEST_CONTEXT(c.traj->name() << " " << f.family) {
                BOOST_REQUIRE(f.verdict == Verdict::Certified);
                BOOST_TEST(f.worst.margin > 0.0);
                for (int j = 0; j < joints; j++) {
                    dense_max(j) = -inf;
                    dense_min(j) = inf;
                    for (double t : times) {
                        const double x = quantity_at(*c.traj, c.z, t, quantity, j);
                        dense_max(j) = std::max(dense_max(j), x);
                        dense_min(j) = std::min(dense_min(j), x);
                    }
                    const JointCertificate& jc = f.joints[j];
                    BOOST_TEST(jc.verdict == Verdict::Certified);
                    BOOST_TEST(dense_max(j) <= upper(j));
                    BOOST_TEST(dense_min(j) >= lower(j));
                    const double scale = 1.0 + std::abs(dense_max(j)) + std::abs(dense_min(j));
                    // The bounds hold the values (to the class's own rounding), refined tightly.
                    BOOST_TEST(dense_max(j) <= jc.maximum.hi + 1e-12 * scale);
                    BOOST_TEST(dense_min(j) >= jc.minimum.lo - 1e-12 * scale);
                    BOOST_TEST(jc.maximum.hi - jc.maximum.lo <= 2e-9);
                    BOOST_TEST(jc.minimum.hi - jc.minimum.lo <= 2e-9);
                    // 100,000 random times come within 1e-4 of the true extremes.
                    BOOST_TEST(jc.maximum.hi - dense_max(j) <= 1e-4 * scale);
                    BOOST_TEST(dense_min(j) - jc.minimum.lo <= 1e-4 * scale);
                    BOOST_TEST(jc.margin <= jc.margin_attained);
                }
            }
        }
    }
}

BOOST_AUTO_TEST_CASE(a_peak_between_samples_is_never_certified) {
    // The bound halfway between the largest of 1000 uniform samples and the true maximum: the
    // samples call it clean, the trajectory exceeds it between two of them. Certification must
    // say violated (at a time where the class's own value is above the bound) or undecided.
    int peaks = 0;
    for (unsigned seed : {1u, 2u, 3u}) {
        for (const Case& c : cases(seed)) {
            for (LimitedQuantity quantity : kQuantities) {
                for (int j = 0; j < c.traj->Nact; j++) {
                    double sampled = -inf;
                    for (int k = 0; k < 1000; k++) {
                        sampled = std::max(sampled,
                                           quantity_at(*c.traj, c.z, c.T * k / 999, quantity, j));
                    }
                    VecX lower = VecX::Constant(c.traj->Nact, -inf);
                    VecX upper = VecX::Constant(c.traj->Nact, inf);
                    upper(j) = 1e300;  // bounded, far away: the joint's extremes
                    const FamilyCertificate loose =
                        certify_limits(*c.traj, c.z, quantity, lower, upper);
                    const double true_max = loose.joints[0].maximum.lo;
                    if (true_max - sampled < 1e-9 * (1.0 + std::abs(sampled))) {
                        continue;  // the maximum is at a sample (an end): no peak between
                    }
                    peaks++;
                    upper(j) = 0.5 * (sampled + true_max);
                    const FamilyCertificate f =
                        certify_limits(*c.traj, c.z, quantity, lower, upper);
                    BOOST_TEST_CONTEXT(c.traj->name() << " " << f.family << " joint " << j) {
                        BOOST_TEST(f.verdict != Verdict::Certified);
                        if (f.verdict == Verdict::Violated) {
                            BOOST_TEST(f.worst.value.lo > upper(j));
                            // A group jumps where its members meet (nothing here makes it
                            // continuous): there the violating value may be a one-sided limit.
                            double value = -inf;
                            for (double dt : {0.0, -1e-11, 1e-11}) {
                                const double t = std::clamp(f.worst.time + dt, 0.0, c.T);
                                value = std::max(value, quantity_at(*c.traj, c.z, t, quantity, j));
                            }
                            BOOST_TEST(value > upper(j) - 1e-9 * (1.0 + std::abs(upper(j))));
                            BOOST_TEST(f.worst.bound == upper(j));
                        }
                    }
                }
            }
        }
    }
    BOOST_TEST_MESSAGE(peaks << " maxima between samples");
    BOOST_TEST(peaks >= 20);  // the others are at an end (a sample)
}

BOOST_AUTO_TEST_CASE(violations_name_the_time_value_and_bound) {
    // A rest-to-rest quintic (smoothstep) from 0 to 1 in 1 s: peak velocity 1.875 at t = 0.5.
    auto bezier = std::make_shared<BezierCurves>(1.0, 5, 1, Uniform, 5);
    VecX z(6);
    z << 0, 0, 0, 1, 1, 1;
    const VecX below = VecX::Constant(1, -10), upper = VecX::Constant(1, 1.8);
    const FamilyCertificate f = certify_limits(*bezier, z, LimitedQuantity::Velocity, below, upper,
                                               {}, {"joint_1"}, "VelocityLimits");
    BOOST_TEST(f.verdict == Verdict::Violated);
    BOOST_TEST(f.worst.value.lo > 1.8);
    BOOST_TEST(f.worst.bound == 1.8);
    BOOST_TEST(std::abs(f.worst.time - 0.5) < 0.2);
    BOOST_TEST(f.describe().find("VelocityLimits velocity: violated at t = ") == 0);
    BOOST_TEST(f.describe().find("joint_1") != std::string::npos);
    // Certified at 1.875 itself (the exact maximum touches the bound) and the margin is 0.
    const FamilyCertificate touching =
        certify_limits(*bezier, z, LimitedQuantity::Velocity, below, VecX::Constant(1, 1.875));
    BOOST_TEST((touching.verdict == Verdict::Certified || touching.verdict == Verdict::Undecided));
    BOOST_TEST(touching.worst.maximum.lo <= 1.875);
    BOOST_TEST(touching.worst.maximum.hi >= 1.875 - 1e-12);
    const FamilyCertificate inside =
        certify_limits(*bezier, z, LimitedQuantity::Velocity, below, VecX::Constant(1, 1.9));
    BOOST_TEST(inside.verdict == Verdict::Certified);
    BOOST_TEST(std::abs(inside.worst.margin - 0.025) < 1e-8);
    BOOST_TEST(inside.worst.margin <= 0.025);
    // Positions between 0 and 1 exactly: the hull touches both bounds, certified.
    const FamilyCertificate positions =
        certify_limits(*bezier, z, LimitedQuantity::Position, VecX::Zero(1), VecX::Ones(1));
    BOOST_TEST(positions.verdict == Verdict::Certified);
    BOOST_TEST(positions.worst.margin == 0.0);
    // An acceleration limit violated near the start: the earliest violation among joints.
    const FamilyCertificate acceleration = certify_limits(
        *bezier, z, LimitedQuantity::Acceleration, VecX::Constant(1, -5), VecX::Constant(1, 5));
    BOOST_TEST(acceleration.verdict == Verdict::Violated);  // peak 5.77 at t = 0.21
    BOOST_TEST(acceleration.worst.time < 0.5);
}

BOOST_AUTO_TEST_CASE(unsupported_classes_and_bad_input) {
    Plain plain(2);  // values at instants only: nothing between them to certify
    const FamilyCertificate f =
        certify_limits(plain, VecX::Zero(plain.varLength), LimitedQuantity::Velocity,
                       -VecX::Ones(2), VecX::Ones(2));
    BOOST_TEST(f.verdict == Verdict::Undecided);
    BOOST_TEST(f.describe().find("Plain: no piecewise polynomial enclosure") != std::string::npos);
    auto fourier = std::make_shared<FourierCurves>(1.0, 5, 2, Uniform, 3);
    const FamilyCertificate zero_w =
        certify_limits(*fourier, VecX::Zero(fourier->varLength), LimitedQuantity::Velocity,
                       -VecX::Ones(2), VecX::Ones(2));
    BOOST_TEST(zero_w.verdict == Verdict::Undecided);
    BOOST_TEST(zero_w.describe().find("base frequency 0") != std::string::npos);
    auto poly = std::make_shared<Polynomial>(1.0, 5, 2, Uniform, 3);
    const VecX z = VecX::Zero(8);
    BOOST_CHECK_THROW(
        certify_limits(*poly, z, LimitedQuantity::Position, VecX::Ones(2), VecX::Zero(2)),
        RaptorError);  // lower > upper
    BOOST_CHECK_THROW(
        certify_limits(*poly, z, LimitedQuantity::Position, VecX::Ones(3), VecX::Ones(3)),
        RaptorError);  // sizes
    BOOST_CHECK_THROW(certify_limits(*poly, VecX::Zero(7), LimitedQuantity::Position,
                                     -VecX::Ones(2), VecX::Ones(2)),
                      RaptorError);
    // Unbounded joints have nothing to certify.
    const FamilyCertificate none = certify_limits(*poly, z, LimitedQuantity::Position,
                                                  VecX::Constant(2, -inf), VecX::Constant(2, inf));
    BOOST_TEST(none.verdict == Verdict::Certified);
    BOOST_TEST(none.joints.empty());
}

BOOST_AUTO_TEST_SUITE_END()
