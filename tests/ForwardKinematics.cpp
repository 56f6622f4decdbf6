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

namespace {

/// A Kinova trajectory with N instances and a random point of it.
std::pair<std::shared_ptr<Polynomial>, VecX> kinova_trajectory(int N, unsigned seed) {
    auto traj = std::make_shared<Polynomial>(1.0, N, 7, Uniform, 3);
    std::mt19937 rng(seed);
    return {traj, test::random_state(traj->varLength, rng, 1.0)};
}

}  // namespace

BOOST_AUTO_TEST_CASE(set_instances_fills_those_instances_only) {
    const auto [traj, z] = kinova_trajectory(5, 4);
    ForwardKinematics all(test::kinova(), traj, "end_effector_link");
    ForwardKinematics some(test::kinova(), traj, "end_effector_link");
    some.set_instances({1, 3});
    all.compute(z, true, true);
    some.compute(z, true, true);
    for (int i = 0; i < traj->N; i++) {
        const bool listed = i == 1 || i == 3;
        // Listed instances: the full computation's values; the others untouched (zero).
        BOOST_TEST(
            (some.position(i) - (listed ? all.position(i) : Eigen::Vector3d::Zero())).norm() ==
            0.0);
        BOOST_TEST(
            (some.pp_pz(i) - (listed ? all.pp_pz(i) : MatX::Zero(3, traj->varLength))).norm() ==
            0.0);
        BOOST_TEST((some.pp_pz_pz(2, i) -
                    (listed ? all.pp_pz_pz(2, i) : MatX::Zero(traj->varLength, traj->varLength)))
                       .norm() == 0.0);
    }
    // A new list forgets the cached evaluation: the same z fills the new instances.
    some.set_instances({0});
    some.compute(z, true, false);
    BOOST_TEST((some.position(0) - all.position(0)).norm() == 0.0);
    some.set_instances({});
    some.compute(z, true, false);
    BOOST_TEST((some.pp_pz(4) - all.pp_pz(4)).norm() == 0.0);
    for (const std::vector<int>& bad : {std::vector<int>{-1}, std::vector<int>{5},
                                        std::vector<int>{2, 2}, std::vector<int>{3, 1}}) {
        BOOST_CHECK_EXCEPTION(some.set_instances(bad), RaptorError, [](const RaptorError& e) {
            return std::string(e.what()).find("end_effector_link") != std::string::npos;
        });
    }
}

BOOST_AUTO_TEST_CASE(without_z_jacobians_only_joint_space_ones_are_filled) {
    const auto [traj, z] = kinova_trajectory(4, 6);
    ForwardKinematics all(test::kinova(), traj, "end_effector_link");
    ForwardKinematics joint_space(test::kinova(), traj, "end_effector_link");
    joint_space.z_jacobians = false;
    all.compute(z, true, false);
    joint_space.compute(z, true, false);
    for (int i = 0; i < traj->N; i++) {
        BOOST_TEST((joint_space.pp_pq(i) - all.pp_pq(i)).norm() == 0.0);
        BOOST_TEST(joint_space.pp_pz(i).norm() == 0.0);  // not chained
    }
    // Asked for again with z-Jacobians at the same z: the cached evaluation does not serve.
    joint_space.z_jacobians = true;
    joint_space.compute(z, true, false);
    BOOST_TEST((joint_space.pp_pz(2) - all.pp_pz(2)).norm() == 0.0);
    // With Hessians they are chained either way.
    ForwardKinematics hessians(test::kinova(), traj, "end_effector_link");
    hessians.z_jacobians = false;
    all.compute(z, true, true);
    hessians.compute(z, true, true);
    BOOST_TEST((hessians.pp_pz(1) - all.pp_pz(1)).norm() == 0.0);
    BOOST_TEST((hessians.pp_pz_pz(0, 1) - all.pp_pz_pz(0, 1)).norm() == 0.0);
}

BOOST_AUTO_TEST_CASE(built_without_z_jacobians_allocates_them_only_when_asked) {
    const auto [traj, z] = kinova_trajectory(4, 6);
    ForwardKinematics all(test::kinova(), traj, "end_effector_link");
    all.compute(z, true, true);
    // The constructor's z_jacobians = false: no 15 x L arrays per instance until a call needs
    // them (a collision block builds one object per sphere for every solve).
    ForwardKinematics lean(test::kinova(), traj, "end_effector_link", Transform(), false, false);
    BOOST_TEST(!lean.z_jacobians);
    BOOST_TEST(lean.pp_pz.size() == 0);
    lean.compute(z, true, false);
    BOOST_TEST(lean.pp_pz.size() == 0);
    BOOST_TEST((lean.pp_pq(3) - all.pp_pq(3)).norm() == 0.0);
    // Turned on later: the next call allocates and fills them, as if built with them.
    lean.z_jacobians = true;
    lean.compute(z, true, false);
    BOOST_TEST(lean.pp_pz.size() == traj->N);
    for (int i = 0; i < traj->N; i++) {
        BOOST_TEST((lean.pp_pz(i) - all.pp_pz(i)).norm() == 0.0);
        BOOST_TEST((lean.pw_pz(i) - all.pw_pz(i)).norm() == 0.0);
        BOOST_TEST((lean.pR_pz(i) - all.pR_pz(i)).norm() == 0.0);
    }
    // Hessians chain them whatever the flag.
    ForwardKinematics hessians(test::kinova(), traj, "end_effector_link", Transform(), false,
                               false);
    hessians.compute(z, true, true);
    BOOST_TEST(hessians.pp_pz.size() == traj->N);
    BOOST_TEST((hessians.pR_pz(2) - all.pR_pz(2)).norm() == 0.0);
    BOOST_TEST((hessians.pR_pz_pz(4, 2) - all.pR_pz_pz(4, 2)).norm() == 0.0);
}

BOOST_AUTO_TEST_SUITE_END()
