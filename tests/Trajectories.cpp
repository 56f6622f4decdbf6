#include "Trajectories.h"

#include <boost/test/unit_test.hpp>
#include <cmath>
#include <limits>

#include "Polynomial.h"
#include "TrajectoryChecks.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_Trajectories)

using namespace RAPTOR;

namespace {

/// Counts the per-instant evaluations, to see the cache at work.
class CountingPolynomial : public Polynomial {
  public:
    using Polynomial::Polynomial;
    mutable int evaluations = 0;

  protected:
    void evaluate(const VecX& z, double t, VecX& q, VecX& q_d, VecX& q_dd, MatX* pq, MatX* pq_d,
                  MatX* pq_dd, MatX* hq, MatX* hq_d, MatX* hq_dd) const override {
        evaluations++;
        Polynomial::evaluate(z, t, q, q_d, q_dd, pq, pq_d, pq_dd, hq, hq_d, hq_dd);
    }
};

std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const RaptorError& e) {
        return e.what();
    }
    return "no exception";
}

bool contains(const std::string& text, const std::string& part) {
    const bool found = text.find(part) != std::string::npos;
    if (!found) {
        BOOST_TEST_MESSAGE("expected '" << part << "' in: " << text);
    }
    return found;
}

}  // namespace

BOOST_AUTO_TEST_CASE(uniform_grid) {
    const Eigen::VectorXd t = make_time_grid(2.0, 5, Uniform);
    BOOST_TEST((t - Eigen::VectorXd::LinSpaced(5, 0.0, 2.0)).cwiseAbs().maxCoeff() < 1e-15);
    BOOST_TEST(make_time_grid(1.0, 1, Uniform)(0) == 0.0);
}

BOOST_AUTO_TEST_CASE(chebyshev_grid) {
    const int N = 10;
    const double T = 1.5;
    const Eigen::VectorXd t = make_time_grid(T, N, Chebyshev);
    BOOST_TEST(t(0) == 0.0);
    BOOST_TEST(t(N - 1) == T);
    // The interior points are the N-2 Chebyshev nodes of [0, T]: T/2 (1 - cos((2k-1) pi / 2M)).
    const int M = N - 2;
    for (int k = 1; k <= M; k++) {
        const double node = T / 2 * (1 - std::cos((2 * k - 1) * M_PI / (2 * M)));
        BOOST_TEST(std::abs(t(k) - node) < 1e-14);
    }
    for (int i = 1; i < N; i++) {
        BOOST_TEST(t(i) > t(i - 1));
    }
    BOOST_TEST((make_time_grid(1.0, 3, Chebyshev) - Eigen::Vector3d(0, 0.5, 1)).norm() < 1e-15);
    BOOST_TEST((make_time_grid(1.0, 2, Chebyshev) - Eigen::Vector2d(0, 1)).norm() == 0.0);
}

BOOST_AUTO_TEST_CASE(bad_construction_raises) {
    BOOST_TEST(
        contains(error_of([] { Polynomial(1.0, 0, 7, Uniform, 3); }), "N = 0, expected N >= 1"));
    BOOST_TEST(contains(error_of([] { Polynomial(0.0, 10, 7, Uniform, 3); }),
                        "T = 0, expected a finite T > 0"));
    BOOST_TEST(contains(error_of([] { Polynomial(-1.0, 10, 7, Chebyshev, 3); }), "T = -1"));
    BOOST_TEST(
        contains(error_of([] { Polynomial(1.0, 1, 7, Chebyshev, 3); }), "Chebyshev needs N >= 2"));
    BOOST_TEST(
        contains(error_of([] { Polynomial(1.0, 10, 7, Uniform, -1); }), "Polynomial: degree = -1"));
    BOOST_TEST(contains(error_of([] { Polynomial(1.0, 10, 0, Uniform, 3); }), "Nact = 0"));
    Eigen::VectorXd tspan(4);
    tspan << 0.0, 0.5, 0.5, 1.0;
    BOOST_TEST(contains(error_of([&] { Polynomial(tspan, 2, 3); }),
                        "tspan is not increasing: tspan(1) = 0.5, tspan(2) = 0.5"));
    tspan << 0.0, 0.6, 0.5, 1.0;
    BOOST_TEST(contains(error_of([&] { Polynomial(tspan, 2, 3); }), "tspan is not increasing"));
    tspan << 0.0, 0.2, std::nan(""), 1.0;
    BOOST_TEST(contains(error_of([&] { Polynomial(tspan, 2, 3); }), "tspan(2) is nan"));
}

BOOST_AUTO_TEST_CASE(bad_decision_vector_raises) {
    Polynomial traj(1.0, 5, 7, Uniform, 3);
    BOOST_TEST(contains(error_of([&] { traj.compute(Eigen::VectorXd::Zero(27)); }),
                        "Polynomial::compute: z has size 27, expected 28"));
    Eigen::VectorXd z = Eigen::VectorXd::Zero(28);
    z(11) = std::numeric_limits<double>::quiet_NaN();
    BOOST_TEST(contains(error_of([&] { traj.compute(z); }), "Polynomial::compute: z(11) is nan"));
    z(11) = std::numeric_limits<double>::infinity();
    Eigen::VectorXd q, q_d, q_dd;
    BOOST_TEST(contains(error_of([&] { traj.compute(z, 0.5, q, q_d, q_dd); }), "z(11) is inf"));
    z(11) = 0.0;
    BOOST_TEST(contains(error_of([&] { traj.compute(z, std::nan(""), q, q_d, q_dd); }), "t = nan"));
}

BOOST_AUTO_TEST_CASE(cache_skips_repeated_work_and_honours_the_order) {
    const int N = 6;
    CountingPolynomial traj(1.0, N, 2, Uniform, 3);
    const Eigen::VectorXd z = test::random_vector(traj.varLength, 1);
    traj.compute(z, false, false);
    BOOST_TEST(traj.evaluations == N);
    traj.compute(z, false, false);
    BOOST_TEST(traj.evaluations == N);
    // Derivatives were not computed at this z yet: this call must compute them.
    traj.compute(z, true, false);
    BOOST_TEST(traj.evaluations == 2 * N);
    traj.compute(z, false, false);
    traj.compute(z, true, false);
    BOOST_TEST(traj.evaluations == 2 * N);
    traj.compute(z, true, true);
    BOOST_TEST(traj.evaluations == 3 * N);
    BOOST_TEST(traj.pq_pz_pz.size() == 2 * N);
    traj.compute(z, true, true);
    traj.compute(z, true, false);
    BOOST_TEST(traj.evaluations == 3 * N);
    Eigen::VectorXd z2 = z;
    z2(3) += 1e-3;
    traj.compute(z2, false, false);
    BOOST_TEST(traj.evaluations == 4 * N);
    BOOST_TEST(std::abs(traj.q(N - 1)(0) - (z2(0) + z2(1) + z2(2) + z2(3))) < 1e-14);
}

BOOST_AUTO_TEST_CASE(recovering_a_solution_on_a_finer_grid) {
    // The manual's recipe: the solution found on a 10-point Chebyshev grid, evaluated on a
    // 1000-point uniform grid, agrees with single-time evaluation.
    const double T = 1.0;
    const int Nact = 7, degree = 3;
    auto traj = std::make_shared<Polynomial>(T, 10, Nact, Chebyshev, degree);
    const Eigen::VectorXd solution = test::random_vector(traj->varLength, 5);
    traj->compute(solution);
    auto finer = std::make_shared<Polynomial>(T, 1000, Nact, Uniform, degree);
    finer->compute(solution);
    BOOST_TEST(finer->N == 1000);
    Eigen::VectorXd q, q_d, q_dd;
    double worst = 0.0;
    for (int i = 0; i < finer->N; i++) {
        finer->compute(solution, finer->tspan(i), q, q_d, q_dd);
        worst = std::max({worst, (q - finer->q(i)).cwiseAbs().maxCoeff(),
                          (q_d - finer->q_d(i)).cwiseAbs().maxCoeff(),
                          (q_dd - finer->q_dd(i)).cwiseAbs().maxCoeff()});
    }
    BOOST_TEST(worst < 1e-12);
    // Both grids sample one curve: the ends coincide.
    BOOST_TEST((finer->q(999) - traj->q(9)).cwiseAbs().maxCoeff() < 1e-12);
}

BOOST_AUTO_TEST_SUITE_END()
