#include "BSplineCurves.h"
#include <boost/test/unit_test.hpp>

#include "BezierCurves.h"
#include "TrajectoryChecks.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_BSplineCurves)

using namespace RAPTOR;

namespace {

/// Cox-de Boor's recursion, the definition, written out for reference (no derivatives).
double reference_basis(const VecX& U, int k, int p, double s) {
    if (p == 0) {
        const int last = static_cast<int>(U.size()) - 1;
        // The right end belongs to the last non-empty span.
        if (s == U(last)) {
            return (U(k) < U(k + 1) && U(k + 1) == U(last)) ? 1.0 : 0.0;
        }
        return (U(k) <= s && s < U(k + 1)) ? 1.0 : 0.0;
    }
    double value = 0.0;
    if (U(k + p) > U(k)) {
        value += (s - U(k)) / (U(k + p) - U(k)) * reference_basis(U, k, p - 1, s);
    }
    if (U(k + p + 1) > U(k + 1)) {
        value +=
            (U(k + p + 1) - s) / (U(k + p + 1) - U(k + 1)) * reference_basis(U, k + 1, p - 1, s);
    }
    return value;
}

}  // namespace

BOOST_AUTO_TEST_CASE(basis_against_the_recursion_and_its_derivatives) {
    for (int p : {1, 2, 3, 5}) {
        for (int n : {p + 1, p + 2, p + 7}) {
            const VecX U = clamped_uniform_knots(p, n);
            BOOST_TEST(U.size() == n + p + 1);
            for (double s : {0.0, 0.03, 0.31, 0.5, 0.77, 0.999, 1.0}) {
                BasisVector b, b_s, b_ss;
                const int first = bspline_basis(p, U, s, b, b_s, b_ss);
                BOOST_TEST(std::abs(b.sum() - 1.0) < 1e-14);  // partition of unity
                BOOST_TEST(std::abs(b_s.sum()) < 1e-10);
                BOOST_TEST(std::abs(b_ss.sum()) < 1e-8);
                for (int k = 0; k < n; k++) {
                    const double mine = (k >= first && k <= first + p) ? b(k - first) : 0.0;
                    BOOST_TEST(std::abs(mine - reference_basis(U, k, p, s)) < 1e-14,
                               "p " << p << " n " << n << " s " << s << " k " << k);
                }
                // Derivatives in s by central differences of the recursion, inside a span (at a
                // knot a lower-degree derivative jumps).
                if (s > 0.01 && s < 0.99 && (U.array() - s).abs().minCoeff() > 1e-3) {
                    const double h = 1e-6;
                    for (int k = first; k <= first + p; k++) {
                        const double d1 =
                            (reference_basis(U, k, p, s + h) - reference_basis(U, k, p, s - h)) /
                            (2 * h);
                        BOOST_TEST(std::abs(b_s(k - first) - d1) <
                                   1e-6 * std::max(1.0, std::abs(d1)));
                    }
                }
            }
        }
    }
}

BOOST_AUTO_TEST_CASE(as_many_control_points_as_a_bezier_is_the_bezier) {
    BSplineCurves spline(1.3, 9, 2, Chebyshev, 5, 6);
    BezierCurves bezier(1.3, 9, 2, Chebyshev, 5);
    const VecX z = test::random_vector(spline.varLength, 3);
    spline.compute(z);
    bezier.compute(z);
    for (int i = 0; i < 9; i++) {
        BOOST_TEST((spline.q(i) - bezier.q(i)).norm() < 1e-13);
        BOOST_TEST((spline.q_d(i) - bezier.q_d(i)).norm() < 1e-12);
        BOOST_TEST((spline.q_dd(i) - bezier.q_dd(i)).norm() < 1e-10);
    }
}

BOOST_AUTO_TEST_CASE(derivatives_match_finite_differences) {
    for (unsigned seed : {1u, 2u}) {
        BSplineCurves traj(1.7, 12, 3, Chebyshev, 3, 9);
        test::check_trajectory(traj, test::random_vector(traj.varLength, seed));
    }
    BSplineCurves linear(1.0, 6, 2, Uniform, 1, 4);
    test::check_trajectory(linear, test::random_vector(linear.varLength, 5));
    BSplineCurves quintic(2.0, 10, 2, Uniform, 5, 12);
    test::check_trajectory(quintic, test::random_vector(quintic.varLength, 6));
}

BOOST_AUTO_TEST_CASE(velocity_and_acceleration_are_the_time_derivatives) {
    BSplineCurves traj(2.0, 5, 2, Uniform, 4, 10);
    const VecX z = test::random_vector(traj.varLength, 8);
    const double h = 1e-5;
    for (double t : {0.1, 0.37, 0.9, 1.41, 1.93}) {
        VecX q, q_d, q_dd, qp, qpd, qpdd, qm, qmd, qmdd;
        traj.compute(z, t, q, q_d, q_dd);
        traj.compute(z, t + h, qp, qpd, qpdd);
        traj.compute(z, t - h, qm, qmd, qmdd);
        BOOST_TEST(((qp - qm) / (2 * h) - q_d).norm() < 1e-7 * std::max(1.0, q_d.norm()));
        BOOST_TEST(((qpd - qmd) / (2 * h) - q_dd).norm() < 1e-6 * std::max(1.0, q_dd.norm()));
    }
}

BOOST_AUTO_TEST_CASE(ends_rest_and_the_convex_hull_bounds) {
    BSplineCurves traj(1.5, 4, 2, Uniform, 3, 8);
    VecX z = test::random_vector(traj.varLength, 9);
    // Rest at the start: the first three control points equal; at the end the last three.
    for (int j = 0; j < 2; j++) {
        z(j * 8 + 1) = z(j * 8 + 2) = z(j * 8);
        z(j * 8 + 5) = z(j * 8 + 6) = z(j * 8 + 7);
    }
    VecX q, q_d, q_dd;
    traj.compute(z, 0.0, q, q_d, q_dd);
    BOOST_TEST((q - Eigen::Vector2d(z(0), z(8))).norm() < 1e-15);
    BOOST_TEST(q_d.norm() < 1e-13);
    BOOST_TEST(q_dd.norm() < 1e-11);
    traj.compute(z, 1.5, q, q_d, q_dd);
    BOOST_TEST((q - Eigen::Vector2d(z(7), z(15))).norm() < 1e-14);
    BOOST_TEST(q_d.norm() < 1e-12);
    BOOST_TEST(q_dd.norm() < 1e-10);
    // q, q_d, q_dd on a dense grid stay within their control points' ranges, and come close to
    // the extremes (the hull is a bound, not a guess).
    z = test::random_vector(traj.varLength, 10);
    const MatX P = traj.derivative_control_points(z, 0);
    const MatX V = traj.derivative_control_points(z, 1);
    const MatX A = traj.derivative_control_points(z, 2);
    BOOST_TEST(V.cols() == 7);
    BOOST_TEST(A.cols() == 6);
    BOOST_TEST(traj.derivative_control_points(z, 4).norm() == 0.0);  // degree 3
    Eigen::Array2d v_max = Eigen::Array2d::Zero();
    for (int k = 0; k <= 3000; k++) {
        traj.compute(z, 1.5 * k / 3000, q, q_d, q_dd);
        for (int j = 0; j < 2; j++) {
            BOOST_TEST(q(j) >= P.row(j).minCoeff() - 1e-12);
            BOOST_TEST(q(j) <= P.row(j).maxCoeff() + 1e-12);
            BOOST_TEST(q_d(j) >= V.row(j).minCoeff() - 1e-12);
            BOOST_TEST(q_d(j) <= V.row(j).maxCoeff() + 1e-12);
            BOOST_TEST(q_dd(j) >= A.row(j).minCoeff() - 1e-10);
            BOOST_TEST(q_dd(j) <= A.row(j).maxCoeff() + 1e-10);
            v_max(j) = std::max(v_max(j), std::abs(q_d(j)));
        }
    }
    for (int j = 0; j < 2; j++) {
        BOOST_TEST(v_max(j) > 0.3 * V.row(j).cwiseAbs().maxCoeff());
    }
    // The first velocity control point is the start velocity: degree (n - degree) (P1 - P0) / T.
    traj.compute(z, 0.0, q, q_d, q_dd);
    BOOST_TEST(std::abs(q_d(0) - V(0, 0)) < 1e-12);
    BOOST_TEST(std::abs(V(0, 0) - 3.0 * 5.0 * (z(1) - z(0)) / 1.5) < 1e-12);
}

BOOST_AUTO_TEST_CASE(bad_sizes_are_refused) {
    BOOST_CHECK_THROW(BSplineCurves(1.0, 4, 2, Uniform, 3, 3), RaptorError);
    BOOST_CHECK_THROW(BSplineCurves(1.0, 4, 2, Uniform, 0, 3), RaptorError);
    BOOST_CHECK_THROW(BSplineCurves(1.0, 4, 2, Uniform, 40, 50), RaptorError);
    BSplineCurves traj(1.0, 4, 2, Uniform, 3, 6);
    BOOST_CHECK_THROW(traj.derivative_control_points(VecX::Zero(3), 1), RaptorError);
    auto moved = traj.on_grid(Eigen::Vector3d(0.0, 0.4, 1.0));
    BOOST_TEST(moved->N == 3);
    BOOST_TEST(moved->varLength == traj.varLength);
}

BOOST_AUTO_TEST_SUITE_END()
