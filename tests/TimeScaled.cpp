#include "TimeScaled.h"
#include <boost/test/unit_test.hpp>

#include <random>

#include "AccelerationLimits.h"
#include "ArmourBezierCurves.h"
#include "BezierCurves.h"
#include "CollisionAvoidance.h"
#include "ConstraintChecks.h"
#include "CostChecks.h"
#include "DynamicsFixtures.h"
#include "ForwardKinematics.h"
#include "FourierCurves.h"
#include "InverseDynamics.h"
#include "MinimizeDuration.h"
#include "MinimizeJerk.h"
#include "MinimizeTorque.h"
#include "Polynomial.h"
#include "TorqueLimits.h"
#include "TrajectoryChecks.h"
#include "TrajectoryGroup.h"
#include "TrajectoryLevelChecks.h"
#include "VelocityLimits.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_TimeScaled)

using namespace RAPTOR;

namespace {

/// z = (random path coefficients, T) with T in [0.6, 1.8].
VecX random_z(const TimeScaled& traj, unsigned seed, double scale = 1.0) {
    VecX z = test::random_vector(traj.varLength, seed, -scale, scale);
    z(traj.duration_index()) = 1.2 + 0.6 * test::random_vector(1, seed + 100)(0);
    return z;
}

}  // namespace

BOOST_AUTO_TEST_CASE(derivatives_match_finite_differences_for_every_class) {
    const int Nact = 3;
    const VecX q0 = test::random_vector(Nact, 1), q_d0 = test::random_vector(Nact, 2),
               q_dd0 = test::random_vector(Nact, 3);
    std::vector<std::shared_ptr<Trajectories>> paths = {
        std::make_shared<Polynomial>(1.0, 6, Nact, Chebyshev, 4),
        std::make_shared<BezierCurves>(1.0, 7, Nact, Uniform, 5),
        std::make_shared<ArmourBezierCurves>(1.0, 5, Nact, Chebyshev, q0, q_d0, q_dd0),
        std::make_shared<FourierCurves>(1.0, 6, Nact, Chebyshev, 2),  // a nonzero path Hessian
        std::make_shared<FixedFrequencyFourierCurves>(1.0, 5, Nact, Uniform, 2, 3.0),
        std::make_shared<TrajectoryGroup>(std::vector<std::shared_ptr<Trajectories>>{
            std::make_shared<BezierCurves>(0.4, 4, Nact, Uniform, 3),
            std::make_shared<BezierCurves>(0.6, 4, Nact, Uniform, 3)})};
    unsigned seed = 10;
    for (const auto& path : paths) {
        TimeScaled traj(path, 1.0);
        BOOST_TEST(traj.varLength == path->varLength + 1);
        BOOST_TEST(traj.duration_index() == path->varLength);
        BOOST_TEST(!traj.hessian_is_zero());
        VecX z = random_z(traj, seed++);
        if (dynamic_cast<FourierCurves*>(path.get()) != nullptr) {
            z(path->varLength - 1) = 2.5;  // the frequency w, away from 0
        }
        BOOST_TEST_MESSAGE(traj.name());
        test::check_trajectory(traj, z);
        // q = p(s) ignores T: its Hessians are the path's, zero for a linear path, which
        // position_hessian_is_zero() says (kinematics and collision blocks then skip them).
        BOOST_TEST(traj.position_hessian_is_zero() == path->hessian_is_zero());
        if (traj.position_hessian_is_zero()) {
            traj.compute(z, true, true);
            for (int i = 0; i < traj.N; i++) {
                for (int j = 0; j < traj.Nact; j++) {
                    BOOST_TEST(traj.pq_pz_pz(j, i).cwiseAbs().maxCoeff() == 0.0);
                }
            }
        }
    }
}

BOOST_AUTO_TEST_CASE(equals_the_path_built_on_the_real_span) {
    // A polynomial on [0, 1] with coefficients c_k, run over [0, T], is the polynomial on [0, T]
    // with coefficients c_k / T^k: an independent evaluation of q, q_d, q_dd at t_i = T s_i.
    const int Nact = 2, degree = 5, N = 9;
    auto path = std::make_shared<Polynomial>(1.0, N, Nact, Chebyshev, degree);
    TimeScaled traj(path, 1.0);
    const double T = 2.7;
    const VecX c = test::random_vector(path->varLength, 4);
    traj.compute(traj.join(c, T), false, false);
    VecX c_real = c;
    for (int j = 0; j < Nact; j++) {
        for (int k = 0; k <= degree; k++) {
            c_real(j * (degree + 1) + k) /= std::pow(T, k);
        }
    }
    Polynomial real(T, N, Nact, Chebyshev, degree);
    real.compute(c_real, false, false);
    BOOST_TEST(traj.T == T);
    BOOST_TEST(std::abs(traj.tspan(N - 1) - T) < 1e-15);
    for (int i = 0; i < N; i++) {
        BOOST_TEST(std::abs(traj.tspan(i) - real.tspan(i)) < 1e-14);
        BOOST_TEST((traj.q(i) - real.q(i)).cwiseAbs().maxCoeff() < 1e-13);
        BOOST_TEST((traj.q_d(i) - real.q_d(i)).cwiseAbs().maxCoeff() < 1e-13);
        BOOST_TEST((traj.q_dd(i) - real.q_dd(i)).cwiseAbs().maxCoeff() < 1e-12);
    }
    // Single-time evaluation at a real time between instances.
    VecX q, q_d, q_dd, rq, rq_d, rq_dd;
    traj.compute(traj.join(c, T), 1.234, q, q_d, q_dd);
    real.compute(c_real, 1.234, rq, rq_d, rq_dd);
    BOOST_TEST((q - rq).cwiseAbs().maxCoeff() < 1e-13);
    BOOST_TEST((q_d - rq_d).cwiseAbs().maxCoeff() < 1e-13);
    BOOST_TEST((q_dd - rq_dd).cwiseAbs().maxCoeff() < 1e-12);
    // Another T moves the grid with it.
    traj.compute(traj.join(c, 0.5), false, false);
    BOOST_TEST(traj.T == 0.5);
    BOOST_TEST(std::abs(traj.tspan(N - 1) - 0.5) < 1e-15);
    BOOST_TEST((TimeScaled::normalized(traj.tspan) - path->tspan).cwiseAbs().maxCoeff() < 1e-15);
}

BOOST_AUTO_TEST_CASE(kinematics_dynamics_constraints_and_costs_work_on_it_unchanged) {
    const auto model = test::kinova();
    auto traj =
        std::make_shared<TimeScaled>(std::make_shared<Polynomial>(1.0, 4, 7, Chebyshev, 3), 1.0);
    const VecX z = random_z(*traj, 21, 0.5);

    InverseDynamics id(model, traj);
    const int n = model->nv(), N = traj->N;
    test::check_stacked_derivatives(
        "InverseDynamics on TimeScaled", z,
        [&](const VecX& x) {
            id.compute(x, false, false);
            VecX out(n * N);
            for (int i = 0; i < N; i++) {
                out.segment(i * n, n) = id.tau(i);
            }
            return out;
        },
        [&](const VecX& x) {
            id.compute(x, true, false);
            MatX out(n * N, traj->varLength);
            for (int i = 0; i < N; i++) {
                out.middleRows(i * n, n) = id.ptau_pz(i);
            }
            return out;
        },
        [&](const VecX& x, int r) {
            id.compute(x, true, true);
            return MatX(id.ptau_pz_pz(r % n, r / n));
        });

    ForwardKinematics fk(model, traj, "end_effector_link");
    test::check_stacked_derivatives(
        "ForwardKinematics on TimeScaled", z,
        [&](const VecX& x) {
            fk.compute(x, false, false);
            VecX out(3 * N);
            for (int i = 0; i < N; i++) {
                out.segment(3 * i, 3) = fk.position(i);
            }
            return out;
        },
        [&](const VecX& x) {
            fk.compute(x, true, false);
            MatX out(3 * N, traj->varLength);
            for (int i = 0; i < N; i++) {
                out.middleRows(3 * i, 3) = fk.pp_pz(i);
            }
            return out;
        },
        [&](const VecX& x, int r) {
            fk.compute(x, true, true);
            return MatX(fk.pp_pz_pz(r % 3, r / 3));
        });

    auto dynamics = std::make_shared<InverseDynamics>(model, traj);
    TorqueLimits torque(dynamics, VecX::Constant(7, 50.0));
    test::check_constraint(torque, z);
    VelocityLimits velocity(traj, -VecX::Ones(7), VecX::Ones(7), model->joint_names());
    test::check_constraint(velocity, z);
    AccelerationLimits acceleration(traj, -VecX::Ones(7), VecX::Ones(7), model->joint_names());
    test::check_constraint(acceleration, z);
    BoxObstacle box;
    box.name = "box";
    box.center = Eigen::Vector3d(0.4, 0.1, 0.3);
    box.half_sizes = Eigen::Vector3d(0.1, 0.2, 0.1);
    CollisionAvoidance collision(model, traj,
                                 {CollisionSphere{"end_effector_link", {}, 0.05, "ee"}}, {box});
    test::check_constraint(collision, z);

    MinimizeTorque effort(dynamics);
    test::check_cost(effort, z);
    MinimizeDuration fastest(traj);
    test::check_cost(fastest, z);
    fastest.compute(z, true, true);
    BOOST_TEST(fastest.f == z(traj->duration_index()));
    for (double weight : {0.0, 1e-3, 0.1}) {
        MinimizeDurationAndEffort gentle(dynamics, weight);
        test::check_cost(gentle, z);
        gentle.compute(z, false, false);
        BOOST_TEST(gentle.duration == z(traj->duration_index()));
        BOOST_TEST(
            std::abs(gentle.f - gentle.duration * (1 + weight * gentle.mean_squared_torque)) <
            1e-12 * gentle.f);
    }
}

BOOST_AUTO_TEST_CASE(effort_integral_is_the_trapezoidal_rule_over_real_time) {
    // One joint, no gravity, tau = (I + armature) q_dd: for q = s^2 (p'' = 2), q_dd = 2 / T^2 and
    // the integral of tau^2 over [0, T] is T (2 c / T^2)^2 = 4 c^2 / T^3 (the rule is exact).
    const auto model = test::kinova();
    auto traj =
        std::make_shared<TimeScaled>(std::make_shared<Polynomial>(1.0, 6, 7, Uniform, 2), 1.0);
    VecX z = VecX::Zero(traj->varLength);
    z(2) = 1.0;  // joint 0: q = s^2
    const double T = 1.7;
    z(traj->duration_index()) = T;
    const auto no_gravity =
        std::make_shared<const Model>(model->with_gravity(Eigen::Vector3d::Zero()));
    auto dynamics = std::make_shared<InverseDynamics>(no_gravity, traj);
    MinimizeDurationAndEffort cost(dynamics, 0.5);
    cost.compute(z, false, false);
    // The rule, computed here from the torques at the instances (uniform grid, real time steps).
    double integral = 0.0;
    for (int i = 0; i < traj->N; i++) {
        const double weight = (i == 0 || i == traj->N - 1) ? 0.5 : 1.0;
        integral += weight * (T / (traj->N - 1)) * dynamics->tau(i).squaredNorm();
    }
    BOOST_TEST(std::abs(cost.f - (T + 0.5 * integral)) < 1e-12 * cost.f);
    BOOST_TEST(std::abs(cost.mean_squared_torque * T - integral) < 1e-12 * integral);
    // Only joint 0 moves, without gravity: the inertia about its axis is constant, so
    // tau_0 = I q_dd = 2 I / T^2 at every instance.
    const double tau0 = dynamics->tau(0)(0);
    BOOST_TEST(std::abs(tau0) > 1e-3);
    for (int i = 1; i < traj->N; i++) {
        BOOST_TEST(std::abs(dynamics->tau(i)(0) - tau0) < 1e-12 * std::abs(tau0));
    }
    z(traj->duration_index()) = 2 * T;
    dynamics->compute(z, false, false);
    BOOST_TEST(std::abs(dynamics->tau(0)(0) * 4 - tau0) < 1e-12 * std::abs(tau0));
}

BOOST_AUTO_TEST_CASE(bad_input_is_refused_clearly) {
    const auto path = std::make_shared<Polynomial>(2.0, 4, 2, Uniform, 3);
    const auto message_of = [](auto&& action) {
        try {
            action();
        } catch (const RaptorError& e) {
            return std::string(e.what());
        }
        return std::string("no exception");
    };
    const std::string span = message_of([&] { TimeScaled bad(path, 1.0); });
    BOOST_TEST(span.find("normalized span [0, 1] (its T is 2") != std::string::npos, span);
    BOOST_TEST(message_of([&] { TimeScaled bad(nullptr, 1.0); }).find("path is null") !=
               std::string::npos);
    const auto unit = std::make_shared<Polynomial>(1.0, 4, 2, Uniform, 3);
    BOOST_TEST(message_of([&] { TimeScaled bad(unit, 0.0); }).find("duration = 0") !=
               std::string::npos);
    auto scaled = std::make_shared<TimeScaled>(unit, 1.0);
    BOOST_TEST(message_of([&] { TimeScaled nested(scaled, 1.0); }).find("already has a free") !=
               std::string::npos);
    VecX z = VecX::Zero(scaled->varLength);
    const std::string zero_T = message_of([&] { scaled->compute(z); });
    BOOST_TEST(zero_T.find("the duration z(8) = 0 must be > 0") != std::string::npos, zero_T);
    z(3) = std::nan("");
    z(8) = 1.0;
    const std::string nan = message_of([&] { scaled->compute(z); });
    BOOST_TEST(nan.find("z(3)") != std::string::npos, nan);
    const std::string jerk = message_of([&] { MinimizeJerk cost(scaled); });
    BOOST_TEST(jerk.find("free duration") != std::string::npos, jerk);
    const std::string group = message_of([&] {
        TrajectoryGroup bad(std::vector<std::shared_ptr<Trajectories>>{scaled, scaled});
    });
    BOOST_TEST(
        group.find("member 0 (TimeScaled(Polynomial)) has a free duration") != std::string::npos,
        group);
    const std::string fixed = message_of([&] { MinimizeDuration cost(unit); });
    BOOST_TEST(fixed.find("fixed duration; wrap it in TimeScaled") != std::string::npos, fixed);
    BOOST_TEST(message_of([&] { TimeScaled::normalized(VecX::Zero(3)); }).find("must end") !=
               std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()
