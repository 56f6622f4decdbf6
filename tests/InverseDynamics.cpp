#include "InverseDynamics.h"
#include <boost/test/unit_test.hpp>

#include "DynamicsFixtures.h"
#include "FourierCurves.h"
#include "Polynomial.h"
#include "TrajectoryLevelChecks.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_InverseDynamics)

using namespace RAPTOR;

namespace {

void check_inverse_dynamics(std::shared_ptr<const Model> model, std::shared_ptr<Trajectories> traj,
                            const VecX& z) {
    InverseDynamics id(model, traj);
    const int N = traj->N, n = model->nv();
    const auto value = [&](const VecX& x) {
        id.compute(x, false, false);
        VecX out(N * n);
        for (int i = 0; i < N; i++) {
            out.segment(i * n, n) = id.tau(i);
        }
        return out;
    };
    const auto jacobian = [&](const VecX& x) {
        id.compute(x, true, false);
        MatX out(N * n, traj->varLength);
        for (int i = 0; i < N; i++) {
            out.middleRows(i * n, n) = id.ptau_pz(i);
        }
        return out;
    };
    const auto hessian = [&](const VecX& x, int r) {
        id.compute(x, true, true);
        return MatX(id.ptau_pz_pz(r % n, r / n));
    };
    test::check_stacked_derivatives(model->name() + " / " + traj->name(), z, value, jacobian,
                                    hessian);
    // The torques are those of RNEA at the trajectory's samples (to rounding: with derivatives
    // they come from the world-frame recursion, without from the body-frame one).
    for (bool derivatives : {false, true}) {
        id.compute(z + VecX::Constant(z.size(), derivatives ? 1e-3 : 2e-3), derivatives, false);
        Rnea rnea(model);
        rnea.compute(traj->q(N - 1), traj->q_d(N - 1), traj->q_dd(N - 1));
        BOOST_TEST(relative_max_error(id.tau(N - 1), rnea.tau) < 1e-13);
    }
}

}  // namespace

BOOST_AUTO_TEST_CASE(polynomial_trajectory) {
    for (unsigned seed : {1u, 2u}) {
        const auto model = test::kinova();
        auto traj = std::make_shared<Polynomial>(1.0, 4, 7, Chebyshev, 3);
        std::mt19937 rng(seed);
        check_inverse_dynamics(model, traj, test::random_state(traj->varLength, rng, 1.0));
    }
    const auto tree = test::tree_robot();
    auto traj = std::make_shared<Polynomial>(1.0, 3, 3, Uniform, 4);
    std::mt19937 rng(3);
    check_inverse_dynamics(tree, traj, test::random_state(traj->varLength, rng, 0.5));
}

BOOST_AUTO_TEST_CASE(fourier_trajectory_uses_its_own_hessians) {
    for (unsigned seed : {1u, 2u}) {
        const auto model = test::kinova();
        auto traj = std::make_shared<FourierCurves>(1.0, 3, 7, Uniform, 2);
        std::mt19937 rng(seed);
        VecX z = test::random_state(traj->varLength, rng, 0.5);
        z(traj->varLength - 1) = 2.0;
        check_inverse_dynamics(model, traj, z);
    }
}

BOOST_AUTO_TEST_CASE(joint_counts_must_agree) {
    auto traj = std::make_shared<Polynomial>(1.0, 4, 6, Chebyshev, 3);
    BOOST_CHECK_THROW(InverseDynamics(test::kinova(), traj), RaptorError);
}

BOOST_AUTO_TEST_CASE(threads_give_identical_results) {
    const auto model = test::kinova();
    std::mt19937 rng(11);
    for (bool fourier : {false, true}) {
        const auto make = [&]() -> std::shared_ptr<Trajectories> {
            if (fourier) {
                return std::make_shared<FourierCurves>(1.0, 9, 7, Chebyshev, 2);
            }
            return std::make_shared<Polynomial>(1.0, 9, 7, Chebyshev, 4);
        };
        auto serial_traj = make(), parallel_traj = make();
        InverseDynamics serial(model, serial_traj), parallel(model, parallel_traj);
        parallel.set_num_threads(2);
        VecX z = test::random_state(serial_traj->varLength, rng, 0.5);
        if (fourier) {
            z(z.size() - 1) = 2.0;
        }
        serial.compute(z, true, true);
        parallel.compute(z, true, true);
        Eigen::Array<VecX, 1, Eigen::Dynamic> lambda(serial_traj->N);
        for (int i = 0; i < serial_traj->N; i++) {
            lambda(i) = test::random_state(7, rng, 1.0);
        }
        lambda(3).setZero();  // an inactive instance
        MatX H_serial = MatX::Zero(z.size(), z.size()), H_parallel = H_serial;
        serial.weighted_hessian(z, lambda, H_serial);
        parallel.weighted_hessian(z, lambda, H_parallel);
        BOOST_TEST((H_serial - H_parallel).cwiseAbs().maxCoeff() == 0.0);
        BOOST_TEST(H_serial.cwiseAbs().maxCoeff() > 0.0);
        for (int i = 0; i < serial_traj->N; i++) {
            BOOST_TEST((serial.tau(i) - parallel.tau(i)).cwiseAbs().maxCoeff() == 0.0);
            BOOST_TEST((serial.ptau_pz(i) - parallel.ptau_pz(i)).cwiseAbs().maxCoeff() == 0.0);
            for (int j = 0; j < 7; j++) {
                BOOST_TEST(
                    (serial.ptau_pz_pz(j, i) - parallel.ptau_pz_pz(j, i)).cwiseAbs().maxCoeff() ==
                    0.0);
            }
        }
    }
}

BOOST_AUTO_TEST_SUITE_END()
