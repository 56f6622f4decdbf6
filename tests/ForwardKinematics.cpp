#include "ForwardKinematics.h"
#include <boost/test/unit_test.hpp>

#include "DynamicsFixtures.h"
#include "FourierCurves.h"
#include "Polynomial.h"
#include "TrajectoryLevelChecks.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_ForwardKinematics)

using namespace RAPTOR;

namespace {

void check_forward_kinematics(std::shared_ptr<const Model> model,
                              std::shared_ptr<Trajectories> traj, const std::string& frame,
                              const VecX& z) {
    const Transform offset(rpy_to_rotation(0.2, 0.1, -0.3), Eigen::Vector3d(0.0, 0.03, 0.12));
    ForwardKinematics fk(model, traj, frame, offset);
    const int N = traj->N;
    // 12 scalars per instance: position, then the entries of R.
    const auto value = [&](const VecX& x) {
        fk.compute(x, false, false);
        VecX out(12 * N);
        for (int i = 0; i < N; i++) {
            out.segment(12 * i, 3) = fk.position(i);
            out.segment(12 * i + 3, 9) = Eigen::Map<const VecX>(fk.rotation(i).data(), 9);
        }
        return out;
    };
    const auto jacobian = [&](const VecX& x) {
        fk.compute(x, true, false);
        MatX out(12 * N, traj->varLength);
        for (int i = 0; i < N; i++) {
            out.middleRows(12 * i, 3) = fk.pp_pz(i);
            out.middleRows(12 * i + 3, 9) = fk.pR_pz(i);
        }
        return out;
    };
    const auto hessian = [&](const VecX& x, int r) {
        fk.compute(x, true, true);
        const int i = r / 12, e = r % 12;
        return MatX(e < 3 ? fk.pp_pz_pz(e, i) : fk.pR_pz_pz(e - 3, i));
    };
    test::check_stacked_derivatives(model->name() + " / " + frame + " / " + traj->name(), z, value,
                                    jacobian, hessian);
    // The angular-velocity form agrees with the entry Jacobian: dR = skew(w dz) R.
    fk.compute(z, true, false);
    for (int k = 0; k < traj->varLength; k++) {
        const Eigen::Matrix3d dR =
            Eigen::Map<const Eigen::Matrix3d>(VecX(fk.pR_pz(0).col(k)).data());
        BOOST_TEST((dR - skew(Eigen::Vector3d(fk.pw_pz(0).col(k))) * fk.rotation(0))
                       .cwiseAbs()
                       .maxCoeff() < 1e-12);
    }
}

}  // namespace

BOOST_AUTO_TEST_CASE(polynomial_trajectory) {
    for (unsigned seed : {1u, 2u}) {
        auto traj = std::make_shared<Polynomial>(1.0, 3, 7, Chebyshev, 3);
        std::mt19937 rng(seed);
        check_forward_kinematics(test::kinova(), traj, "end_effector_link",
                                 test::random_state(traj->varLength, rng, 1.0));
    }
    auto traj = std::make_shared<Polynomial>(1.0, 3, 3, Uniform, 2);
    std::mt19937 rng(3);
    check_forward_kinematics(test::tree_robot(), traj, "tip",
                             test::random_state(traj->varLength, rng, 0.5));
}

BOOST_AUTO_TEST_CASE(fourier_trajectory) {
    for (unsigned seed : {1u, 2u}) {
        auto traj = std::make_shared<FourierCurves>(1.0, 3, 7, Uniform, 2);
        std::mt19937 rng(seed);
        VecX z = test::random_state(traj->varLength, rng, 0.5);
        z(traj->varLength - 1) = 1.5;
        check_forward_kinematics(test::kinova(), traj, "camera_color_frame", z);
    }
}

BOOST_AUTO_TEST_CASE(bad_input_raises) {
    auto traj = std::make_shared<Polynomial>(1.0, 3, 7, Chebyshev, 3);
    BOOST_CHECK_THROW(ForwardKinematics(test::kinova(), traj, "no_such_link"), RaptorError);
    auto short_traj = std::make_shared<Polynomial>(1.0, 3, 5, Chebyshev, 3);
    BOOST_CHECK_THROW(ForwardKinematics(test::kinova(), short_traj, "end_effector_link"),
                      RaptorError);
    ForwardKinematics fk(test::kinova(), traj, "end_effector_link");
    BOOST_CHECK_THROW(fk.compute(VecX::Zero(3)), RaptorError);
}

BOOST_AUTO_TEST_SUITE_END()
