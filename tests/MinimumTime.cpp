#include <boost/test/unit_test.hpp>
// Minimum-time problems with the duration as a decision variable (TimeScaled), checked against
// answers computed independently here: the uniform time scaling of a fixed path, and the
// time-optimal timing (TOPP, a numerical forward-backward integration written for this test)
// of a straight joint-space line.
#include <IpIpoptApplication.hpp>
#include <functional>

#include "AccelerationLimits.h"
#include "BezierCurves.h"
#include "DynamicsFixtures.h"
#include "MinimizeDuration.h"
#include "OptimizerChecks.h"
#include "Polynomial.h"
#include "TimeScaled.h"
#include "TorqueLimits.h"
#include "TrajectoryChecks.h"
#include "VelocityLimits.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_MinimumTime)

using namespace RAPTOR;

namespace {

/// A fixed straight joint-space line with a free timing law: q(s) = q0 + delta sigma(s), where
/// sigma is a one-joint Bezier curve of the given degree (its control points are z). Built for
/// this test: the geometric path is fixed, only the motion along it is chosen.
class LinePath : public Trajectories {
  public:
    LinePath(const VecX& tspan, const VecX& q0_in, const VecX& delta_in, int degree)
        : Trajectories(degree + 1, tspan, static_cast<int>(q0_in.size())),
          sigma(tspan, 1, degree),
          q0(q0_in),
          delta(delta_in) {}

    std::string name() const override { return "LinePath"; }
    bool hessian_is_zero() const override { return true; }

    BezierCurves sigma;
    VecX q0, delta;

  protected:
    void compute_grid(const VecX& z, bool compute_derivatives, bool) override {
        sigma.compute(z, compute_derivatives, false);
        for (int i = 0; i < N; i++) {
            q(i) = q0 + delta * sigma.q(i)(0);
            q_d(i) = delta * sigma.q_d(i)(0);
            q_dd(i) = delta * sigma.q_dd(i)(0);
            if (compute_derivatives) {
                pq_pz(i) = delta * sigma.pq_pz(i);
                pq_d_pz(i) = delta * sigma.pq_d_pz(i);
                pq_dd_pz(i) = delta * sigma.pq_dd_pz(i);
            }
        }
    }
    void evaluate(const VecX& z, double t, VecX& q_out, VecX& q_d_out, VecX& q_dd_out, MatX*, MatX*,
                  MatX*, MatX*, MatX*, MatX*) const override {
        VecX s, s_d, s_dd;
        sigma.compute(z, t, s, s_d, s_dd);
        q_out = q0 + delta * s(0);
        q_d_out = delta * s_d(0);
        q_dd_out = delta * s_dd(0);
    }
};

/// min T subject to |q_d| <= V, |q_dd| <= A on the grid, with a path built on the normalized
/// instants by make_path and the path's variables boxed by path_lower / path_upper.
class MinimumTimeProblem : public Optimizer {
  public:
    std::function<std::shared_ptr<Trajectories>(const VecX& s)> make_path;
    VecX V, A, path_lower, path_upper, path_guess;
    double T_guess = 3.0, T_lower = 0.05, T_upper = 100.0;

    void build(const VecX& s) {
        auto scaled = std::make_shared<TimeScaled>(make_path(s), T_guess);
        traj = scaled;
        add_constraint(std::make_shared<VelocityLimits>(traj, -V, V));
        add_constraint(std::make_shared<AccelerationLimits>(traj, -A, A));
        add_cost(std::make_shared<MinimizeDuration>(traj));
        z_lower = scaled->join(path_lower, T_lower);
        z_upper = scaled->join(path_upper, T_upper);
        initial_guess = scaled->join(path_guess, T_guess);
    }
    bool build_on_grid(const VecX& tspan) override {
        build(TimeScaled::normalized(tspan));
        return true;
    }
};

double solve(Ipopt::SmartPtr<MinimumTimeProblem>& problem, bool repair) {
    SolverSettings settings;
    settings.quiet = true;
    RepairSettings repair_settings;
    repair_settings.enabled = repair;
    // A minimum-time motion rides its limits over whole stretches (bang-coast-bang), so the
    // curve overshoots between instances in many places: allow more rounds than the default.
    repair_settings.max_rounds = 10;
    const auto status = problem->solve(settings, repair_settings);
    BOOST_TEST(status == Ipopt::Solve_Succeeded);
    BOOST_TEST(problem->ifFeasible);
    return problem->solution(problem->traj->duration_index());
}

/// Time-optimal timing of a fixed path q(s), s in [0, 1], from rest to rest under
/// |q_d_j| <= V_j, |q_dd_j| <= A_j: with x = (ds/dt)^2, q_d = p' sqrt(x), q_dd = p' u + p'' x for
/// u = d2s/dt2 = (1/2) dx/ds. On a fine s-grid: the velocity limit caps x; a forward pass
/// integrates the largest u from x(0) = 0, a backward pass the smallest u from x(1) = 0, and x is
/// the lower envelope (Bobrow, Dubowsky and Gibson 1985; the numerical-integration method).
/// T = sum 2 ds / (sqrt(x_k) + sqrt(x_k+1)).
double topp_time(const std::function<void(double, VecX&, VecX&)>& path, const VecX& V,
                 const VecX& A, int samples) {
    const double ds = 1.0 / (samples - 1);
    std::vector<VecX> p_s(samples), p_ss(samples);
    std::vector<double> x_max(samples);
    for (int k = 0; k < samples; k++) {
        path(k * ds, p_s[k], p_ss[k]);
        x_max[k] = std::numeric_limits<double>::infinity();
        for (int j = 0; j < V.size(); j++) {
            if (std::abs(p_s[k](j)) > 0.0) {
                x_max[k] = std::min(x_max[k], std::pow(V(j) / std::abs(p_s[k](j)), 2));
            }
        }
    }
    // u range at (s_k, x): every joint needs -A <= p' u + p'' x <= A.
    const auto u_range = [&](int k, double x, double& lo, double& hi) {
        lo = -std::numeric_limits<double>::infinity();
        hi = std::numeric_limits<double>::infinity();
        for (int j = 0; j < A.size(); j++) {
            const double a = p_s[k](j), b = p_ss[k](j) * x;
            if (std::abs(a) < 1e-14) {
                continue;
            }
            const double u1 = (-A(j) - b) / a, u2 = (A(j) - b) / a;
            lo = std::max(lo, std::min(u1, u2));
            hi = std::min(hi, std::max(u1, u2));
        }
    };
    std::vector<double> forward(samples), backward(samples);
    forward[0] = 0.0;
    for (int k = 0; k + 1 < samples; k++) {
        double lo, hi;
        u_range(k, forward[k], lo, hi);
        forward[k + 1] = std::min(x_max[k + 1], std::max(0.0, forward[k] + 2 * ds * hi));
    }
    backward[samples - 1] = 0.0;
    for (int k = samples - 1; k > 0; k--) {
        double lo, hi;
        u_range(k, backward[k], lo, hi);
        backward[k - 1] = std::min(x_max[k - 1], std::max(0.0, backward[k] - 2 * ds * lo));
    }
    double T = 0.0;
    for (int k = 0; k + 1 < samples; k++) {
        const double a = std::sqrt(std::min(forward[k], backward[k]));
        const double b = std::sqrt(std::min(forward[k + 1], backward[k + 1]));
        T += 2 * ds / (a + b);
    }
    return T;
}

}  // namespace

BOOST_AUTO_TEST_CASE(fixed_path_uniform_scaling_has_the_closed_form_minimum) {
    // A fixed Bezier path (rest to rest, random control points): with z_path fixed only T moves,
    // every velocity scales with 1/T and every acceleration with 1/T^2, so the minimum T is
    // max over instances and joints of |p'_j(s_i)| / V_j and sqrt(|p''_j(s_i)| / A_j).
    const int Nact = 3, degree = 6, N = 41;
    const VecX s = VecX::LinSpaced(N, 0.0, 1.0);
    VecX control = test::random_vector(Nact * (degree + 1), 3);
    for (int j = 0; j < Nact; j++) {
        control(j * (degree + 1) + 1) = control(j * (degree + 1));  // at rest at both ends
        control(j * (degree + 1) + degree - 1) = control(j * (degree + 1) + degree);
    }
    const VecX V = (VecX(Nact) << 1.0, 0.7, 1.5).finished();
    for (const VecX& A : {VecX((VecX(Nact) << 40.0, 30.0, 50.0).finished()),
                          VecX((VecX(Nact) << 0.5, 0.3, 0.8).finished())}) {
        BezierCurves reference(s, Nact, degree);
        reference.compute(control, false, false);
        double expected = 0.0;
        bool velocity_binds = false;
        for (int i = 0; i < N; i++) {
            for (int j = 0; j < Nact; j++) {
                const double by_velocity = std::abs(reference.q_d(i)(j)) / V(j);
                const double by_acceleration = std::sqrt(std::abs(reference.q_dd(i)(j)) / A(j));
                if (by_velocity > expected) {
                    expected = by_velocity;
                    velocity_binds = true;
                }
                if (by_acceleration > expected) {
                    expected = by_acceleration;
                    velocity_binds = false;
                }
            }
        }
        Ipopt::SmartPtr<MinimumTimeProblem> problem = new MinimumTimeProblem();
        problem->make_path = [&](const VecX& grid) {
            return std::make_shared<BezierCurves>(grid, Nact, degree);
        };
        problem->V = V;
        problem->A = A;
        problem->path_lower = problem->path_upper = problem->path_guess = control;
        problem->build(s);
        const double T = solve(problem, false);
        BOOST_TEST_MESSAGE("uniform scaling: T = "
                           << T << ", closed form " << expected
                           << (velocity_binds ? " (velocity binds)" : " (acceleration binds)"));
        BOOST_TEST(std::abs(T - expected) <= 1e-6 * expected);
    }
}

BOOST_AUTO_TEST_CASE(straight_line_agrees_with_time_optimal_path_parameterization) {
    // Rest to rest along q0 -> q1 under box limits. Joint 0 binds both the velocity and the
    // acceleration limit along the line: the path speed is at most V_s = min V_j / |d_j| and its
    // acceleration A_s = min A_j / |d_j|, and the time-optimal timing is bang-coast-bang,
    // T = 1 / V_s + V_s / A_s (V_s^2 <= A_s). The test's TOPP integrates the same numerically.
    const int Nact = 3;
    const VecX q0 = (VecX(Nact) << 0.2, -0.1, 0.4).finished();
    const VecX delta = (VecX(Nact) << 1.2, -0.6, 0.3).finished();
    const VecX V = (VecX(Nact) << 1.0, 1.0, 1.0).finished();
    const VecX A = (VecX(Nact) << 2.0, 2.0, 2.0).finished();
    const double Vs = 1.0 / 1.2, As = 2.0 / 1.2;
    const double closed_form = 1.0 / Vs + Vs / As;
    const double topp = topp_time(
        [&](double, VecX& p_s, VecX& p_ss) {
            p_s = delta;
            p_ss = VecX::Zero(Nact);
        },
        V, A, 20001);
    BOOST_TEST_MESSAGE("straight line: TOPP " << topp << " s, closed form " << closed_form);
    BOOST_TEST(std::abs(topp - closed_form) < 1e-3 * closed_form);

    // RAPTOR: the timing law sigma(s) (a Bezier curve of degree 20, rest to rest: its first two
    // control points 0, its last two 1) and T are the decision variables; 81 instances; the
    // fine-grid repair keeps the limits between them.
    const int degree = 20, N = 81;
    Ipopt::SmartPtr<MinimumTimeProblem> line = new MinimumTimeProblem();
    line->make_path = [&](const VecX& grid) {
        return std::make_shared<LinePath>(grid, q0, delta, degree);
    };
    line->V = V;
    line->A = A;
    line->path_lower = VecX::Constant(degree + 1, -1.0);
    line->path_upper = VecX::Constant(degree + 1, 2.0);
    line->path_lower.head(2).setZero();
    line->path_upper.head(2).setZero();
    line->path_lower.tail(2).setOnes();
    line->path_upper.tail(2).setOnes();
    line->path_guess = VecX::LinSpaced(degree + 1, 0.0, 1.0);
    line->path_guess.head(2).setZero();
    line->path_guess.tail(2).setOnes();
    line->build(VecX::LinSpaced(N, 0.0, 1.0));
    const double T_line = solve(line, true);
    BOOST_TEST_MESSAGE("straight line, free timing law: T = "
                       << T_line << " s (" << 100 * (T_line / topp - 1) << "% above TOPP), "
                       << line->repair_rounds << " repair rounds, fine grid "
                       << (line->fine_grid.ok ? "ok" : "FAILS"));
    BOOST_TEST(line->fine_grid.ok);
    BOOST_TEST(T_line >= topp * (1 - 1e-3));  // no timing beats the optimal one
    BOOST_TEST(T_line <= topp * 1.01);        // and this one is within 1% of it

    // The path free as well (each joint its own Bezier curve from q0 to q1, at rest at both
    // ends): the line is one of its choices, so its optimum is no larger.
    Ipopt::SmartPtr<MinimumTimeProblem> free_path = new MinimumTimeProblem();
    free_path->make_path = [&](const VecX& grid) {
        return std::make_shared<BezierCurves>(grid, Nact, degree);
    };
    free_path->V = V;
    free_path->A = A;
    const int nb = degree + 1;
    free_path->path_lower = VecX::Constant(Nact * nb, -5.0);
    free_path->path_upper = VecX::Constant(Nact * nb, 5.0);
    free_path->path_guess = VecX(Nact * nb);
    for (int j = 0; j < Nact; j++) {
        free_path->path_guess.segment(j * nb, nb) =
            q0(j) + delta(j) * line->solution.head(nb).array();
        for (int k : {0, 1}) {
            free_path->path_lower(j * nb + k) = free_path->path_upper(j * nb + k) = q0(j);
            free_path->path_lower(j * nb + degree - k) =
                free_path->path_upper(j * nb + degree - k) = q0(j) + delta(j);
        }
    }
    free_path->T_guess = T_line;
    free_path->build(VecX::LinSpaced(N, 0.0, 1.0));
    const double T_free = solve(free_path, true);
    BOOST_TEST_MESSAGE("free path: T = " << T_free << " s, " << free_path->repair_rounds
                                         << " repair rounds, fine grid worst "
                                         << free_path->fine_grid.worst << " ("
                                         << free_path->fine_grid.worst_where << ")");
    BOOST_TEST(free_path->fine_grid.ok);
    BOOST_TEST(T_free <= T_line * (1 + 1e-6));
    // Joint 0 alone needs the same bang-coast-bang time: nothing is faster.
    BOOST_TEST(T_free >= topp * (1 - 1e-3));
}

BOOST_AUTO_TEST_CASE(assembled_derivatives_with_torque_limits_and_free_duration) {
    // The Optimizer's Jacobian and Lagrangian Hessian through TimeScaled, the Kinova dynamics
    // and the duration-and-effort cost, against finite differences.
    class Problem : public Optimizer {
      public:
        explicit Problem(std::shared_ptr<const Model> model) {
            auto scaled = std::make_shared<TimeScaled>(
                std::make_shared<Polynomial>(1.0, 5, 7, Chebyshev, 4), 1.3);
            traj = scaled;
            auto dynamics = std::make_shared<InverseDynamics>(model, traj);
            add_constraint(std::make_shared<TorqueLimits>(dynamics, VecX::Constant(7, 30.0)));
            add_constraint(std::make_shared<VelocityLimits>(traj, -VecX::Ones(7), VecX::Ones(7)));
            add_cost(std::make_shared<MinimizeDurationAndEffort>(dynamics, 0.01));
        }
    };
    Ipopt::SmartPtr<Problem> problem = new Problem(test::kinova());
    std::mt19937 rng(7);
    VecX z = test::random_state(problem->traj->varLength, rng, 0.4);
    z(problem->traj->duration_index()) = 1.3;
    test::check_assembled_derivatives(*problem, z, 11);
}

BOOST_AUTO_TEST_SUITE_END()
