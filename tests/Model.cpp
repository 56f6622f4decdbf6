#include "Model.h"

#include <boost/test/unit_test.hpp>
#include <cmath>
#include <limits>

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_Model)

using namespace RAPTOR;

namespace {

const std::string kGen3 = std::string(RAPTOR_ROBOTS_DIR) + "/kinova-gen3/gen3.urdf";
const std::string kData = std::string(RAPTOR_TEST_DATA_DIR) + "/";

/// Spatial inertia matrix about the frame origin, [I_o, m S(c); m S(c)^T, m 1]: it adds
/// linearly over welded bodies, an identity independent of the parallel-axis code.
Eigen::Matrix<double, 6, 6> spatial_matrix(const RigidBodyInertia& I) {
    Eigen::Matrix<double, 6, 6> M;
    M.topLeftCorner<3, 3>() = I.inertia_origin();
    M.topRightCorner<3, 3>() = I.mass * skew(I.com);
    M.bottomLeftCorner<3, 3>() = I.mass * skew(I.com).transpose();
    M.bottomRightCorner<3, 3>() = I.mass * Eigen::Matrix3d::Identity();
    return M;
}

std::string load_error(const std::string& path) {
    try {
        Model::from_urdf(path);
    } catch (const RaptorError& e) {
        return e.what();
    }
    return "no exception";
}

void check_rejected(const std::string& file, const std::string& reason) {
    const std::string message = load_error(kData + file);
    BOOST_TEST_MESSAGE(file << " -> " << message);
    BOOST_TEST(message.find(file) != std::string::npos,
               file << ": message names no file: " << message);
    BOOST_TEST(message.find(reason) != std::string::npos,
               file << ": expected '" << reason << "' in: " << message);
}

}  // namespace

BOOST_AUTO_TEST_CASE(kinova_gen3_matches_published_figures) {
    const Model model = Model::from_urdf(kGen3);
    BOOST_TEST(model.name() == "kinova_gen3");
    BOOST_TEST(model.nq() == 7);
    BOOST_TEST(model.nv() == 7);
    for (int i = 0; i < 7; i++) {
        BOOST_TEST(model.joint_names()[i] == "joint_" + std::to_string(i + 1));
        BOOST_TEST(model.parents()[i] == i - 1);
        BOOST_TEST((model.joint_axes()[i] - Eigen::Vector3d::UnitZ()).norm() < 1e-15);
        const bool continuous = i % 2 == 0;
        BOOST_TEST(
            (model.joint_types()[i] == (continuous ? JointType::Continuous : JointType::Revolute)));
        if (continuous) {
            BOOST_TEST(std::isinf(model.position_lower()(i)));
            BOOST_TEST(std::isinf(model.position_upper()(i)));
        }
        BOOST_TEST(model.effort_limits()(i) == (i < 4 ? 39.0 : 9.0));
        BOOST_TEST(model.velocity_limits()(i) == (i < 4 ? 1.3963 : 1.2218));
        BOOST_TEST(model.armature()(i) == 0.0);
        BOOST_TEST(model.damping()(i) == 0.0);
    }
    BOOST_TEST(model.position_upper()(1) == 2.24);
    BOOST_TEST(model.position_lower()(3) == -2.57);
    BOOST_TEST(model.position_upper()(5) == 2.09);
    BOOST_TEST(std::abs(model.total_mass() - 8.1885) < 1e-12);
    BOOST_TEST(std::abs(model.inertias()[6].mass - 0.5006) < 1e-15);
    BOOST_TEST((model.gravity() - Eigen::Vector3d(0, 0, -9.81)).norm() == 0.0);

    // joint_2's placement is the published origin of joint_2 in shoulder_link.
    const Transform& X2 = model.joint_placements()[1];
    BOOST_TEST((X2.p - Eigen::Vector3d(0, 0.005375, -0.12838)).norm() < 1e-15);
    BOOST_TEST((X2.R - rpy_to_rotation(1.5708, 2.1343E-17, -1.1102E-16)).norm() < 1e-12);

    for (const char* name : {"base_link", "shoulder_link", "bracelet_link", "end_effector_link",
                             "camera_link", "camera_depth_frame", "camera_color_frame"}) {
        BOOST_CHECK_NO_THROW(model.frame_id(name));
    }
    // Merged frames live on the last body, with the composed fixed transforms.
    const Frame& ee = model.frame("end_effector_link");
    BOOST_TEST(ee.body == 6);
    BOOST_TEST((ee.placement.p - Eigen::Vector3d(0, 0, -0.0615250000000001)).norm() < 1e-15);
    BOOST_TEST((ee.placement.R - rpy_to_rotation(M_PI, 0, 0)).norm() < 1e-12);
    const Frame& depth = model.frame("camera_depth_frame");
    BOOST_TEST(depth.body == 6);
    const Eigen::Vector3d depth_expected =
        ee.placement.act(Eigen::Vector3d(0.0275, 0.066, -0.00305));
    BOOST_TEST((depth.placement.p - depth_expected).norm() < 1e-15);
    BOOST_TEST(model.frame("base_link").body == -1);
}

BOOST_AUTO_TEST_CASE(unknown_names_raise) {
    const Model model = Model::from_urdf(kGen3);
    try {
        model.frame_id("gripper_link");
        BOOST_FAIL("no exception");
    } catch (const RaptorError& e) {
        const std::string message = e.what();
        BOOST_TEST(message.find("unknown frame 'gripper_link'") != std::string::npos);
        BOOST_TEST(message.find("gen3.urdf") != std::string::npos);
    }
    BOOST_CHECK_THROW(model.joint_id("joint_8"), RaptorError);
    BOOST_TEST(model.joint_id("joint_4") == 3);
}

BOOST_AUTO_TEST_CASE(tree_robot_merges_fixed_joints) {
    const Model model = Model::from_urdf(kData + "tree_robot.urdf");
    BOOST_TEST(model.nv() == 3);
    // Depth-first, siblings by name: branch (on base), tilted (on base), slider (on tilted).
    BOOST_TEST(model.joint_names()[0] == "branch");
    BOOST_TEST(model.joint_names()[1] == "tilted");
    BOOST_TEST(model.joint_names()[2] == "slider");
    BOOST_TEST(model.parents()[0] == -1);
    BOOST_TEST(model.parents()[1] == -1);
    BOOST_TEST(model.parents()[2] == 1);
    BOOST_TEST((model.joint_types()[0] == JointType::Continuous));
    BOOST_TEST((model.joint_types()[2] == JointType::Prismatic));
    BOOST_TEST((model.joint_axes()[1] - Eigen::Vector3d(1, 1, 1).normalized()).norm() < 1e-15);
    BOOST_TEST((model.joint_axes()[2] - Eigen::Vector3d(0, 0.6, 0.8)).norm() < 1e-15);
    BOOST_TEST(model.damping()(1) == 0.3);
    BOOST_TEST(model.friction()(1) == 0.1);
    BOOST_TEST(model.position_lower()(1) == -2.0);
    BOOST_TEST(model.position_upper()(2) == 0.4);
    BOOST_TEST(std::isinf(model.position_upper()(0)));

    // The slider's placement goes through the welded link.
    const Transform weld(rpy_to_rotation(0, 0, M_PI / 2), Eigen::Vector3d(0, 0.3, 0));
    const Transform slider(rpy_to_rotation(0, 1.0, 0), Eigen::Vector3d(0.2, 0, 0));
    const Transform expected = weld * slider;
    BOOST_TEST((model.joint_placements()[2].p - expected.p).norm() < 1e-15);
    BOOST_TEST((model.joint_placements()[2].R - expected.R).norm() < 1e-15);

    // Body 1 = upper + welded, compared through the linear 6x6 spatial inertia.
    RigidBodyInertia upper;
    upper.mass = 1.5;
    upper.inertia_com << 0.02, 0.001, 0, 0.001, 0.015, 0.002, 0, 0.002, 0.01;
    upper =
        upper.transformed(Transform(rpy_to_rotation(0.1, 0.2, 0.3), Eigen::Vector3d(0, 0.1, 0)));
    RigidBodyInertia welded;
    welded.mass = 0.5;
    welded.inertia_com = Eigen::Vector3d(0.001, 0.002, 0.002).asDiagonal();
    welded =
        welded.transformed(Transform(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.05, 0, 0)));
    const Eigen::Matrix<double, 6, 6> expected_inertia =
        spatial_matrix(upper) + spatial_matrix(welded.transformed(weld));
    BOOST_TEST(model.inertias()[1].mass == 2.0);
    BOOST_TEST((spatial_matrix(model.inertias()[1]) - expected_inertia).norm() < 1e-15);
    BOOST_TEST(std::abs(model.total_mass() - (2 + 1.5 + 0.5 + 0.8 + 0.7)) < 1e-14);

    const Frame& tip = model.frame("tip");
    BOOST_TEST(tip.body == 2);
    BOOST_TEST((tip.placement.p - Eigen::Vector3d(0, 0, 0.1)).norm() < 1e-15);
    BOOST_TEST(model.frame("welded").body == 1);
    BOOST_TEST((model.frame("welded").placement.p - weld.p).norm() < 1e-15);
}

BOOST_AUTO_TEST_CASE(armature_and_gravity_copies) {
    const Model model = Model::from_urdf(kGen3);
    const Model with = model.with_armature(VecX::Constant(7, 0.1));
    BOOST_TEST(with.armature()(3) == 0.1);
    BOOST_TEST(model.armature()(3) == 0.0);
    BOOST_CHECK_THROW(model.with_armature(VecX::Zero(6)), RaptorError);
    BOOST_CHECK_THROW(model.with_armature(VecX::Constant(7, -1.0)), RaptorError);
    BOOST_TEST(model.with_gravity(Eigen::Vector3d(0, 0, -1.62)).gravity()(2) == -1.62);
}

BOOST_AUTO_TEST_CASE(bad_urdfs_give_clear_messages) {
    const std::string missing = load_error(kData + "does_not_exist.urdf");
    BOOST_TEST(missing.find("does_not_exist.urdf: file does not exist") != std::string::npos);
    check_rejected("unreadable_xml.urdf", "invalid URDF");
    check_rejected("not_utf8.urdf", "not valid UTF-8 at byte 16");
    check_rejected("no_links.urdf", "No link elements found");
    check_rejected("two_roots.urdf", "Two root links found");
    check_rejected("kinematic_loop.urdf", "kinematic loop: link 'arm' is the child of two joints");
    check_rejected("joint_cycle.urdf", "kinematic loop: the joints from link");
    check_rejected("floating_joint.urdf", "unsupported joint type 'floating'");
    check_rejected("planar_joint.urdf", "unsupported joint type 'planar'");
    check_rejected("not_a_number_mass.urdf", "mass [abc] is not a float");
    check_rejected("negative_mass.urdf", "link 'arm': negative mass -2");
    check_rejected("zero_mass_with_inertia.urdf", "link 'arm': zero mass but non-zero inertia");
    check_rejected("inertia_not_psd.urdf", "link 'arm': inertia is not positive semi-definite");
    check_rejected("inertia_triangle.urdf", "link 'arm': inertia breaks the triangle inequality");
    check_rejected("lower_above_upper.urdf", "joint 'j1': lower limit 1 is above upper limit -1");
    check_rejected("zero_axis.urdf", "joint 'j1': axis must be a finite non-zero vector");
    check_rejected("negative_damping.urdf", "joint 'j1': damping must be finite and >= 0");
}

BOOST_AUTO_TEST_CASE(urdf_with_meshes_loads_and_ignores_them) {
    const Model model = Model::from_urdf(kData + "with_meshes.urdf");
    BOOST_TEST(model.nv() == 2);
    BOOST_TEST(std::abs(model.total_mass() - 1.5) < 1e-15);
}

BOOST_AUTO_TEST_CASE(franka_panda_matches_published_figures) {
    const Model model =
        Model::from_urdf(std::string(RAPTOR_ROBOTS_DIR) + "/franka-panda/panda.urdf");
    BOOST_TEST(model.nv() == 9);  // 7 arm joints and the two prismatic fingers
    BOOST_TEST(model.joint_names()[3] == "panda_joint4");
    BOOST_TEST(model.position_upper()(3) == -0.0698);
    BOOST_TEST(model.effort_limits()(4) == 12.0);
    BOOST_TEST(model.velocity_limits()(6) == 2.61);
    BOOST_TEST((model.joint_types()[7] == JointType::Prismatic));
    BOOST_TEST(model.parents()[8] == 6);  // both fingers hang on the hand (body of joint 7)
    const double mass = 0.629769 + 4.970684 + 0.646926 + 3.228604 + 3.587895 + 1.225946 + 1.666555 +
                        0.735522 + 0.73 + 0.015 + 0.015;
    BOOST_TEST(std::abs(model.total_mass() - mass) < 1e-12);
    BOOST_TEST(model.frame("panda_hand_tcp").body == 6);
    BOOST_TEST(
        (model.frame("panda_hand_tcp").placement.p - Eigen::Vector3d(0, 0, 0.107 + 0.1034)).norm() <
        1e-15);
}

BOOST_AUTO_TEST_CASE(segment_ends_are_child_joints_then_welded_frames) {
    const Model model = Model::from_urdf(kData + "tree_robot.urdf");
    for (int body = -1; body < model.nv(); body++) {
        const auto ends = model.segment_ends(body);
        size_t expected = 0;
        for (int child = 0; child < model.nv(); child++) {
            expected += model.parents()[child] == body;
        }
        for (const Frame& frame : model.frames()) {
            expected += frame.body == body;
        }
        BOOST_TEST(ends.size() == expected);
    }
    BOOST_CHECK_THROW(model.segment_ends(model.nv()), RaptorError);
    BOOST_CHECK_THROW(model.segment_ends(-2), RaptorError);
}

BOOST_AUTO_TEST_SUITE_END()
