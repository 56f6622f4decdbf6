#include "FrameKinematics.h"

#include <boost/test/unit_test.hpp>

#include "DynamicsFixtures.h"
#include "FiniteDifference.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_FrameKinematics)

using namespace RAPTOR;

namespace {

VecX pose_vector(FrameKinematics& fk, const VecX& q) {
    fk.compute(q, false);
    VecX out(12);
    out << fk.position, Eigen::Map<const VecX>(fk.rotation.data(), 9);
    return out;
}

void check_frame(std::shared_ptr<const Model> model, const std::string& frame,
                 const Transform& offset, unsigned seed) {
    FrameKinematics fk(model, frame, offset);
    std::mt19937 rng(seed);
    const int n = model->nv();
    const VecX q = test::random_state(n, rng, 2.0);
    fk.compute(q, true, true);
    const MatX Jp = fk.jacobian_position, Jw = fk.jacobian_rotation;
    const Eigen::Matrix3d R = fk.rotation;
    const auto Hp = fk.hessian_position;
    const auto HR = fk.hessian_rotation;
    FrameKinematics other(model, frame, offset);
    const MatX J_fd =
        central_difference_jacobian([&](const VecX& x) { return pose_vector(other, x); }, q);
    BOOST_TEST(relative_max_error(Jp, J_fd.topRows(3)) < 1e-8);
    // Angular velocity form: dR/dq_k = skew(w_k) R.
    for (int k = 0; k < n; k++) {
        const Eigen::Matrix3d dR = Eigen::Map<const Eigen::Matrix3d>(J_fd.col(k).tail(9).data());
        BOOST_TEST((dR - skew(Eigen::Vector3d(Jw.col(k))) * R).cwiseAbs().maxCoeff() < 1e-8);
    }
    // Hessians: finite differences of the analytic Jacobian entries.
    const MatX H_fd = central_difference_jacobian(
        [&](const VecX& x) {
            other.compute(x, true);
            VecX out(12 * n);
            for (int k = 0; k < n; k++) {
                const Eigen::Matrix3d dR =
                    skew(Eigen::Vector3d(other.jacobian_rotation.col(k))) * other.rotation;
                out.segment(12 * k, 3) = other.jacobian_position.col(k);
                out.segment(12 * k + 3, 9) = Eigen::Map<const VecX>(dR.data(), 9);
            }
            return out;
        },
        q);
    double err = 0.0;
    for (int k = 0; k < n; k++) {
        for (int m = 0; m < n; m++) {
            for (int r = 0; r < 3; r++) {
                err = std::max(err, std::abs(Hp[r](k, m) - H_fd(12 * k + r, m)));
            }
            for (int e = 0; e < 9; e++) {
                err = std::max(err, std::abs(HR[e](k, m) - H_fd(12 * k + 3 + e, m)));
            }
        }
    }
    BOOST_TEST_MESSAGE(model->name()
                       << "/" << frame << ": Jacobian " << relative_max_error(Jp, J_fd.topRows(3))
                       << ", Hessian " << err);
    BOOST_TEST(err < 1e-7);
}

}  // namespace

BOOST_AUTO_TEST_CASE(derivatives_match_finite_differences) {
    const Transform offset(rpy_to_rotation(0.1, -0.4, 0.7), Eigen::Vector3d(0.02, -0.05, 0.1));
    for (unsigned seed : {1u, 2u, 3u}) {
        check_frame(test::kinova(), "end_effector_link", Transform(), seed);
        check_frame(test::kinova(), "camera_depth_frame", offset, seed);
        check_frame(test::kinova(), "forearm_link", offset, seed);
        check_frame(test::tree_robot(), "tip", offset, seed);
        check_frame(test::tree_robot(), "side", Transform(), seed);
        for (const char* frame : {"tool", "finger_1", "l3"}) {
            check_frame(test::mimic_tree(seed), frame, offset, seed);
        }
        check_frame(test::load(test::write_urdf("fk_chain", test::random_chain_urdf(seed, 6))),
                    "tool", offset, seed);
    }
}

BOOST_AUTO_TEST_CASE(base_frame_does_not_move) {
    FrameKinematics fk(test::kinova(), "base_link");
    fk.compute(VecX::Constant(7, 0.3), true, true);
    BOOST_TEST(fk.position.norm() == 0.0);
    BOOST_TEST(fk.jacobian_position.cwiseAbs().maxCoeff() == 0.0);
    BOOST_TEST(fk.chain.empty());
}

BOOST_AUTO_TEST_CASE(roll_pitch_yaw_jacobian) {
    const auto model = test::kinova();
    FrameKinematics fk(model, "end_effector_link"), other(model, "end_effector_link");
    std::mt19937 rng(8);
    const VecX q = test::random_state(7, rng, 1.0);
    fk.compute(q);
    fk.compute_rpy();
    BOOST_TEST(
        (rpy_to_rotation(fk.rpy(0), fk.rpy(1), fk.rpy(2)) - fk.rotation).cwiseAbs().maxCoeff() <
        1e-12);
    const MatX J_fd = central_difference_jacobian(
        [&](const VecX& x) {
            other.compute(x, false);
            return VecX(rotation_to_rpy(other.rotation));
        },
        q);
    BOOST_TEST(relative_max_error(fk.jacobian_rpy, J_fd) < 1e-8);
}

BOOST_AUTO_TEST_CASE(bad_input_raises) {
    const auto model = test::kinova();
    try {
        FrameKinematics fk(model, "tool0");
        BOOST_FAIL("no exception");
    } catch (const RaptorError& e) {
        BOOST_TEST(std::string(e.what()).find("unknown frame 'tool0'") != std::string::npos);
    }
    FrameKinematics fk(model, "end_effector_link");
    BOOST_CHECK_THROW(fk.compute(VecX::Zero(6)), RaptorError);
}

BOOST_AUTO_TEST_CASE(weighted_position_hessian_without_forming_the_hessians) {
    for (unsigned seed : {1u, 2u, 3u}) {
        // Random chains have prismatic joints too; the tree robot has branches.
        for (const auto& model :
             {test::load(test::write_urdf("fk_weighted", test::random_chain_urdf(seed, 6))),
              test::tree_robot(), test::kinova(), test::mimic_tree(seed)}) {
            std::mt19937 rng(seed);
            const int n = model->nv();
            const std::string frame = model->frames().back().name;
            FrameKinematics fk(
                model, frame,
                Transform(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.1, -0.2, 0.05)));
            fk.compute(test::random_state(n, rng, 2.0), true, true);
            const Eigen::Vector3d gamma = test::random_state(3, rng, 1.0);
            MatX expected = MatX::Identity(n, n), H = MatX::Identity(n, n);
            for (int r = 0; r < 3; r++) {
                expected += gamma(r) * fk.hessian_position[r];
            }
            add_weighted_position_hessian(*model, fk.chain, fk.body_jacobian_position(),
                                          fk.body_jacobian_rotation(), gamma, H);
            BOOST_TEST((H - expected).cwiseAbs().maxCoeff() < 1e-13, model->name()
                                                                         << " frame " << frame);
        }
    }
}

BOOST_AUTO_TEST_SUITE_END()
