#include "ControlPointLimits.h"
#include <boost/test/unit_test.hpp>

#include "ConstraintChecks.h"
#include "Polynomial.h"
#include "TrajectoryChecks.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_ControlPointLimits)

using namespace RAPTOR;

namespace {

const double inf = std::numeric_limits<double>::infinity();

/// A TimeScaled around a degree-5 B-spline on [0, 1] with z = (random control points, T).
std::pair<std::shared_ptr<TimeScaled>, VecX> scaled_spline(int joints, int control_points, double T,
                                                           unsigned seed) {
    auto path = std::make_shared<BSplineCurves>(1.0, 6, joints, Uniform, 5, control_points);
    auto traj = std::make_shared<TimeScaled>(path, T);
    return {traj, traj->join(test::random_vector(path->varLength, seed), T)};
}

}  // namespace

BOOST_AUTO_TEST_CASE(derivatives_fixed_and_free_duration) {
    const Eigen::Vector3d limit(1.5, 2.0, 0.7);
    for (unsigned seed : {1u, 2u, 3u}) {
        for (int order : {1, 2, 3}) {
            auto fixed = std::make_shared<BSplineCurves>(1.3, 7, 3, Uniform, 5, 11);
            ControlPointLimits on_fixed(fixed, order, limit);
            BOOST_TEST(on_fixed.m == 3 * (11 - order));
            test::check_constraint(on_fixed, test::random_vector(fixed->varLength, seed), 1e-6,
                                   seed);
            auto [scaled, z] = scaled_spline(3, 11, 0.8 + 0.3 * seed, seed);
            ControlPointLimits on_scaled(scaled, order, limit);
            BOOST_TEST(on_scaled.m == 2 * 3 * (11 - order));
            test::check_constraint(on_scaled, z, 1e-6, seed);
        }
    }
}

BOOST_AUTO_TEST_CASE(rows_bound_the_motion_for_every_t) {
    // With the limit set to the largest |D| of each joint, every row holds with equality
    // somewhere, and 20001 samples of the trajectory stay within the limit.
    for (unsigned seed : {4u, 5u}) {
        auto [scaled, z] = scaled_spline(2, 9, 1.7, seed);
        auto spline = std::dynamic_pointer_cast<BSplineCurves>(scaled->path);
        const double T = 1.7;
        for (int order : {1, 2}) {
            const MatX D = spline->derivative_control_points(z.head(spline->varLength), order) /
                           std::pow(T, order);
            const VecX limit = D.cwiseAbs().rowwise().maxCoeff();
            ControlPointLimits rows(scaled, order, limit);
            rows.compute(z, false);
            rows.compute_bounds();
            for (int k = 0; k < rows.m; k++) {
                BOOST_TEST(rows.g(k) >= rows.g_lb(k) - 1e-12);
                BOOST_TEST(rows.g(k) <= rows.g_ub(k) + 1e-12);
            }
            // The fixed-duration block on BSplineCurves(T) gives the same D.
            auto timed = std::make_shared<BSplineCurves>(T, 5, 2, Uniform, 5, 9);
            ControlPointLimits fixed(timed, order, limit);
            fixed.compute(z.head(spline->varLength), false);
            const MatX by_joint = D.transpose();  // columns: joints, as the rows are ordered
            BOOST_TEST((fixed.g - Eigen::Map<const VecX>(by_joint.data(), D.size()))
                           .cwiseAbs()
                           .maxCoeff() < 1e-9);
            double worst = 0.0;
            VecX q, q_d, q_dd;
            for (int i = 0; i <= 20000; i++) {
                timed->compute(z.head(spline->varLength), T * i / 20000.0, q, q_d, q_dd);
                const VecX& x = order == 1 ? q_d : q_dd;
                worst = std::max(worst, (x.cwiseAbs() - limit).maxCoeff());
            }
            BOOST_TEST(worst <= 1e-9);
        }
    }
}

BOOST_AUTO_TEST_CASE(sampled_rows_are_the_derivatives_at_their_instants) {
    // SampledDerivativeLimits: each row is the B-spline's derivative at its instant (on the
    // TimeScaled: q^(k)(s T) T^k against L T^k), with exact derivatives; at the limit the
    // instants themselves hold with equality somewhere, and bad instants are refused.
    const Eigen::Vector3d limit(1.5, 2.0, 0.7);
    const VecX instants = VecX::LinSpaced(17, 0.0, 1.0);
    for (unsigned seed : {8u, 9u}) {
        auto [scaled, z] = scaled_spline(3, 11, 0.9 + 0.2 * seed, seed);
        const double T = z(scaled->duration_index());
        auto fixed = std::make_shared<BSplineCurves>(1.3, 7, 3, Uniform, 5, 11);
        for (int order : {1, 2}) {
            SampledDerivativeLimits rows(scaled, order, limit, instants, {"a", "b", "c"});
            BOOST_TEST(rows.m == 2 * 3 * 17);
            test::check_constraint(rows, z, 1e-6, seed);
            rows.compute(z, false);
            VecX q, q_d, q_dd;
            for (int k = 0; k < rows.m; k++) {
                const auto& r = rows.rows[k];
                scaled->compute(z, instants(r.point) * T, q, q_d, q_dd);
                const double x = (order == 1 ? q_d(r.joint) : q_dd(r.joint)) * std::pow(T, order);
                BOOST_TEST(rows.g(k) == x - r.side * limit(r.joint) * std::pow(T, order),
                           boost::test_tools::tolerance(1e-9));
            }
            BOOST_TEST(rows.row_description(1) ==
                       std::string(order == 1 ? "velocity" : "acceleration") +
                           " of a at s = 0 (lower side)");
            SampledDerivativeLimits on_fixed(fixed, order, limit, 1.3 * instants);
            BOOST_TEST(on_fixed.m == 3 * 17);
            test::check_constraint(on_fixed, test::random_vector(fixed->varLength, seed), 1e-6,
                                   seed);
        }
        BOOST_CHECK_THROW(SampledDerivativeLimits(scaled, 3, limit, instants), RaptorError);
        BOOST_CHECK_THROW(SampledDerivativeLimits(scaled, 1, limit, 1.5 * instants), RaptorError);
    }
}

BOOST_AUTO_TEST_CASE(unbounded_joints_names_and_bad_input) {
    auto [scaled, z] = scaled_spline(3, 8, 1.0, 7);
    ControlPointLimits rows(scaled, 2, Eigen::Vector3d(2.0, inf, 1.0), {"a", "b", "c"});
    BOOST_TEST(rows.m == 2 * 2 * 6);  // joints a and c, 6 acceleration control points, 2 sides
    rows.compute_bounds();
    BOOST_TEST(std::isinf(rows.g_lb(0)));
    BOOST_TEST(rows.g_ub(0) == 0.0);
    BOOST_TEST(rows.g_lb(1) == 0.0);
    BOOST_TEST(rows.row_description(13) ==
               "acceleration control point 0 of c (lower side) (all t)");
    BOOST_TEST(rows.row_instance(0) == -1);
    auto poly = std::make_shared<Polynomial>(1.0, 5, 3, Uniform, 3);
    BOOST_CHECK_THROW(ControlPointLimits(poly, 1, Eigen::Vector3d::Ones()), RaptorError);
    BOOST_CHECK_THROW(ControlPointLimits(scaled, 0, Eigen::Vector3d::Ones()), RaptorError);
    BOOST_CHECK_THROW(ControlPointLimits(scaled, 6, Eigen::Vector3d::Ones()), RaptorError);
    BOOST_CHECK_THROW(ControlPointLimits(scaled, 1, Eigen::Vector2d::Ones()), RaptorError);
    BOOST_CHECK_THROW(ControlPointLimits(scaled, 1, Eigen::Vector3d(1.0, 0.0, 1.0)), RaptorError);
    VecX bad = z;
    bad(scaled->duration_index()) = 0.0;
    BOOST_CHECK_THROW(rows.compute(bad), RaptorError);
}

BOOST_AUTO_TEST_SUITE_END()
