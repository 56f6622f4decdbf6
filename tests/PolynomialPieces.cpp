// Certification's foundations: outward-rounded intervals enclose the exact results, and every
// polynomial trajectory class's Bernstein pieces reproduce the class's own q, q_d, q_dd.
#include "PolynomialPieces.h"
#include <boost/test/unit_test.hpp>

#include <random>

#include "ArmourBezierCurves.h"
#include "BSplineCurves.h"
#include "BezierCurves.h"
#include "FourierCurves.h"
#include "Plain.h"
#include "Polynomial.h"
#include "TimeScaled.h"
#include "TimeSubdivision.h"
#include "TrajectoryChecks.h"
#include "TrajectoryGroup.h"

BOOST_AUTO_TEST_SUITE(test_PolynomialPieces)

using namespace RAPTOR;

namespace {

Interval piece_hull(const BernsteinPiece& piece) {
    return piece_values(piece, 2);
}

/// The trajectories certification has pieces for, with a random z each.
std::vector<std::pair<std::shared_ptr<Trajectories>, VecX>> polynomial_classes(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<std::pair<std::shared_ptr<Trajectories>, VecX>> out;
    auto add = [&](std::shared_ptr<Trajectories> t, VecX z) { out.emplace_back(t, z); };
    auto poly = std::make_shared<Polynomial>(1.3, 5, 3, Uniform, 6);
    add(poly, test::random_vector(poly->varLength, seed));
    auto bezier = std::make_shared<BezierCurves>(0.8, 5, 3, Uniform, 7);
    add(bezier, test::random_vector(bezier->varLength, seed + 1));
    const VecX q0 = test::random_vector(3, seed + 2), v0 = test::random_vector(3, seed + 3),
               a0 = test::random_vector(3, seed + 4);
    auto armour = std::make_shared<ArmourBezierCurves>(1.1, 5, 3, Uniform, q0, v0, a0);
    add(armour, test::random_vector(3, seed + 5));
    auto spline = std::make_shared<BSplineCurves>(2.0, 5, 3, Uniform, 5, 12);
    add(spline, test::random_vector(spline->varLength, seed + 6));
    auto cubic = std::make_shared<BSplineCurves>(1.0, 5, 2, Uniform, 3, 9);
    add(cubic, test::random_vector(cubic->varLength, seed + 7));
    for (std::shared_ptr<Trajectories> path : std::vector<std::shared_ptr<Trajectories>>{
             std::make_shared<BSplineCurves>(1.0, 6, 3, Uniform, 5, 10),
             std::make_shared<BezierCurves>(1.0, 6, 3, Uniform, 5),
             std::make_shared<Polynomial>(1.0, 6, 3, Uniform, 4)}) {
        auto scaled = std::make_shared<TimeScaled>(path, 1.0);
        add(scaled,
            scaled->join(test::random_vector(path->varLength, seed + 8), 0.7 + u(rng) * 0.3 + 0.5));
    }
    // Fourier (enclosing pieces): the base frequency in z, then fixed; 4 and 3 harmonics.
    auto fourier = std::make_shared<FourierCurves>(1.4, 5, 3, Uniform, 4);
    VecX zf = test::random_vector(fourier->varLength, seed + 9);
    zf(fourier->varLength - 1) = 2.0 * M_PI / 1.4 * (1.0 + 0.2 * u(rng));
    add(fourier, zf);
    auto fixed = std::make_shared<FixedFrequencyFourierCurves>(0.9, 5, 3, Uniform, 3, 5.0);
    add(fixed, test::random_vector(fixed->varLength, seed + 10));
    auto unit = std::make_shared<FixedFrequencyFourierCurves>(1.0, 5, 3, Uniform, 3, 5.0);
    auto scaled_fourier = std::make_shared<TimeScaled>(unit, 1.0);
    add(scaled_fourier, scaled_fourier->join(test::random_vector(unit->varLength, seed + 11), 1.3));
    // A group: a Bezier curve, then a fixed-frequency Fourier series, then a B-spline.
    auto group = std::make_shared<TrajectoryGroup>(std::vector<std::shared_ptr<Trajectories>>{
        std::make_shared<BezierCurves>(0.6, 4, 3, Uniform, 5),
        std::make_shared<FixedFrequencyFourierCurves>(0.5, 4, 3, Uniform, 2, 7.0),
        std::make_shared<BSplineCurves>(0.7, 4, 3, Uniform, 4, 8)});
    add(group, test::random_vector(group->varLength, seed + 12));
    return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(intervals_enclose_the_exact_results) {
    // long double (64-bit mantissa) stands in for the exact value: its own error is 2^-11 of a
    // double's unit, far inside the one-unit widening.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
    std::uniform_int_distribution<int> exponent(-40, 40);
    auto draw = [&] { return std::ldexp(mantissa(rng), exponent(rng)); };
    for (int k = 0; k < 200000; k++) {
        const double a = draw(), b = draw(), c = draw(), d = draw();
        const Interval A(std::min(a, b), std::max(a, b)), B(std::min(c, d), std::max(c, d));
        const long double corners[2][2] = {{A.lo, A.hi}, {B.lo, B.hi}};
        for (int i = 0; i < 2; i++) {
            for (int j = 0; j < 2; j++) {
                const long double x = corners[0][i], y = corners[1][j];
                BOOST_REQUIRE((A + B).lo <= x + y && x + y <= (A + B).hi);
                BOOST_REQUIRE((A - B).lo <= x - y && x - y <= (A - B).hi);
                BOOST_REQUIRE((A * B).lo <= x * y && x * y <= (A * B).hi);
                if (!B.contains(0.0)) {
                    BOOST_REQUIRE((A / B).lo <= x / y && x / y <= (A / B).hi);
                }
            }
        }
        // Not wider than it must be: points stay within a few units.
        const Interval p = Interval(a) * Interval(c);
        BOOST_REQUIRE(p.hi - p.lo <= 4 * std::abs(a * c) * std::numeric_limits<double>::epsilon() +
                                         4 * std::numeric_limits<double>::denorm_min());
    }
    const Interval z = Interval(1.0) / Interval(-1.0, 2.0);  // divides by an interval holding 0
    BOOST_TEST((std::isinf(z.lo) && std::isinf(z.hi)));
}

BOOST_AUTO_TEST_CASE(pieces_reproduce_every_polynomial_class) {
    for (unsigned seed : {1u, 2u}) {
        for (const auto& [traj, z] : polynomial_classes(seed)) {
            BOOST_TEST_CONTEXT(traj->name() << ", seed " << seed) {
                const PolynomialPieces pieces = polynomial_pieces(*traj, z);
                BOOST_REQUIRE(pieces.unsupported.empty());
                BOOST_REQUIRE(static_cast<int>(pieces.joints.size()) == traj->Nact);
                const double T = traj->duration_index() >= 0 ? z(traj->duration_index()) : traj->T;
                const PolynomialPieces d1 = pieces.derivative(1), d2 = pieces.derivative(2);
                for (int j = 0; j < traj->Nact; j++) {
                    const auto& p = pieces.joints[j];
                    // The pieces tile [0, T].
                    BOOST_TEST(p.front().start.contains(0.0));
                    BOOST_TEST((p.back().start + p.back().length).contains(T));
                    for (size_t k = 1; k < p.size(); k++) {
                        const Interval previous_end = p[k - 1].start + p[k - 1].length;
                        BOOST_TEST(std::abs(previous_end.mid() - p[k].start.mid()) < 1e-14 * T);
                    }
                }
                std::mt19937 rng(seed);
                std::uniform_real_distribution<double> uniform(0.0, T);
                VecX q, q_d, q_dd;
                for (int sample = 0; sample < 300; sample++) {
                    const double t = sample == 0 ? 0.0 : sample == 1 ? T : uniform(rng);
                    traj->compute(z, t, q, q_d, q_dd);
                    for (int j = 0; j < traj->Nact; j++) {
                        const auto& p = pieces.joints[j];
                        size_t k = 0;
                        while (k + 1 < p.size() && t >= p[k + 1].start.mid()) {
                            k++;
                        }
                        const double u =
                            std::clamp((t - p[k].start.mid()) / p[k].length.mid(), 0.0, 1.0);
                        const double scale = 1.0 + q.cwiseAbs().maxCoeff() +
                                             q_d.cwiseAbs().maxCoeff() + q_dd.cwiseAbs().maxCoeff();
                        BOOST_TEST(std::abs(p[k].at(u).mid() - q(j)) <= 1e-11 * scale);
                        BOOST_TEST(std::abs(d1.joints[j][k].at(u).mid() - q_d(j)) <= 1e-10 * scale);
                        BOOST_TEST(std::abs(d2.joints[j][k].at(u).mid() - q_dd(j)) <= 1e-9 * scale);
                        BOOST_TEST(p[k].at(u).width() <= 1e-12 * scale);
                    }
                }
            }
        }
    }
}

BOOST_AUTO_TEST_CASE(split_halves_are_the_same_polynomial) {
    auto spline = std::make_shared<BSplineCurves>(1.5, 5, 1, Uniform, 5, 8);
    const VecX z = test::random_vector(spline->varLength, 3);
    const BernsteinPiece piece = polynomial_pieces(*spline, z).joints[0][1];
    BernsteinPiece left, right;
    piece.split(left, right);
    for (double u : {0.0, 0.1, 0.37, 0.5, 0.81, 1.0}) {
        BOOST_TEST(std::abs(left.at(u).mid() - piece.at(0.5 * u).mid()) < 1e-13);
        BOOST_TEST(std::abs(right.at(u).mid() - piece.at(0.5 + 0.5 * u).mid()) < 1e-13);
    }
    BOOST_TEST(std::abs(right.start.mid() - (piece.start.mid() + 0.5 * piece.length.mid())) <
               1e-15);
}

BOOST_AUTO_TEST_CASE(fourier_pieces_enclose_with_their_remainder) {
    // The remainder widening holds the class's values at 20,000 random times, and the pieces'
    // halves (de Casteljau on widened coefficients) still hold them; no third derivative.
    auto fourier = std::make_shared<FourierCurves>(2.0, 5, 2, Uniform, 5);
    VecX z = test::random_vector(fourier->varLength, 21);
    z(fourier->varLength - 1) = 3.0;
    const PolynomialPieces pieces = polynomial_pieces(*fourier, z);
    BOOST_REQUIRE(pieces.unsupported.empty());
    // 5 harmonics of w = 3 over 2 s: 5 * 3 * 2 / 0.25 = 120 pieces.
    BOOST_TEST(pieces.joints[0].size() == 120u);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> uniform(0.0, 2.0);
    VecX q, q_d, q_dd;
    for (int sample = 0; sample < 20000; sample++) {
        const double t = uniform(rng);
        fourier->compute(z, t, q, q_d, q_dd);
        for (int j = 0; j < 2; j++) {
            const auto& p = pieces.joints[j];
            size_t k = 0;
            while (k + 1 < p.size() && t >= p[k + 1].start.hi) {
                k++;
            }
            BernsteinPiece left, right;
            p[k].split(left, right);
            const double u = (t - p[k].start.mid()) / p[k].length.mid();
            const Interval hull_q = piece_hull(u < 0.5 ? left : right);
            const Interval hull_v = piece_hull((u < 0.5 ? left : right).derivative());
            const Interval hull_a = piece_hull((u < 0.5 ? left : right).derivative().derivative());
            BOOST_TEST(hull_q.lo - 1e-13 <= q(j));
            BOOST_TEST(q(j) <= hull_q.hi + 1e-13);
            BOOST_TEST(hull_v.lo - 1e-12 <= q_d(j));
            BOOST_TEST(q_d(j) <= hull_v.hi + 1e-12);
            BOOST_TEST(hull_a.lo - 1e-11 <= q_dd(j));
            BOOST_TEST(q_dd(j) <= hull_a.hi + 1e-11);
        }
    }
    BOOST_CHECK_THROW(pieces.joints[0][0].derivative().derivative().derivative(), RaptorError);
    // w = 0 is no Fourier series: named, not divided by.
    z(fourier->varLength - 1) = 0.0;
    BOOST_TEST(polynomial_pieces(*fourier, z).unsupported.find("base frequency") !=
               std::string::npos);
}

BOOST_AUTO_TEST_CASE(other_classes_are_named_unsupported) {
    Plain plain(2);
    const PolynomialPieces f = polynomial_pieces(plain, VecX::Zero(plain.varLength));
    BOOST_TEST(f.joints.empty());
    BOOST_TEST(f.unsupported.find("Plain") != std::string::npos);
    // A user's subclass may compute something else than its base: not taken for it.
    struct Shifted : Polynomial {
        using Polynomial::Polynomial;
        std::string name() const override { return "Shifted"; }
    };
    Shifted shifted(1.0, 5, 1, Uniform, 3);
    BOOST_TEST(polynomial_pieces(shifted, VecX::Zero(4)).unsupported.find("Shifted") !=
               std::string::npos);
    auto group = std::make_shared<TrajectoryGroup>(std::vector<std::shared_ptr<Trajectories>>{
        std::make_shared<Polynomial>(1.0, 3, 1, Uniform, 2),
        std::make_shared<Shifted>(1.0, 3, 1, Uniform, 2)});
    BOOST_TEST(polynomial_pieces(*group, VecX::Zero(group->varLength))
                   .unsupported.find("TrajectoryGroup: member 1: Shifted") != std::string::npos);
    auto poly = std::make_shared<Polynomial>(1.0, 5, 2, Uniform, 3);
    BOOST_CHECK_THROW(polynomial_pieces(*poly, VecX::Zero(3)), RaptorError);
    VecX bad = VecX::Zero(8);
    bad(2) = std::nan("");
    BOOST_CHECK_THROW(polynomial_pieces(*poly, bad), RaptorError);
}

BOOST_AUTO_TEST_SUITE_END()
