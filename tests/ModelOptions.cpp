// Model::from_urdf(path, options): locked joints, mimic tags, lenient inertia checks, and the
// <collision> elements the model keeps.
#include <boost/test/unit_test.hpp>
#include <fstream>
#include <random>
#include <sstream>

#include "DynamicsFixtures.h"
#include "FrameKinematics.h"
#include "Model.h"
#include "Rnea.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_ModelOptions)

using namespace RAPTOR;

namespace {

const std::string kPanda = std::string(RAPTOR_ROBOTS_DIR) + "/franka-panda/panda.urdf";
const std::string kGen3 = std::string(RAPTOR_ROBOTS_DIR) + "/kinova-gen3/gen3.urdf";

std::string read(const std::string& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    BOOST_REQUIRE(at != std::string::npos);
    return text.replace(at, from.size(), to);
}

std::string load_error(const std::string& path, const ModelOptions& options) {
    try {
        Model::from_urdf(path, options);
    } catch (const RaptorError& e) {
        return e.what();
    }
    return "no exception";
}

/// The Panda with panda_finger_joint2 mimicking panda_finger_joint1 (q2 = k q1 + c).
std::string panda_with_mimic(double multiplier, double offset) {
    std::ostringstream mimic;
    mimic << "<mimic joint=\"panda_finger_joint1\" multiplier=\"" << multiplier << "\" offset=\""
          << offset << "\"/>\n  </joint>\n  <link name=\"panda_rightfinger\">";
    return test::write_urdf(
        "panda_mimic_" + std::to_string(static_cast<int>(multiplier * 10)),
        replaced(read(kPanda), "</joint>\n  <link name=\"panda_rightfinger\">", mimic.str()));
}

/// The Panda with a (meaningless) <mimic> tag on its fixed hand joint.
std::string panda_with_fixed_mimic(const std::string& name) {
    return test::write_urdf(
        name,
        replaced(read(kPanda),
                 "<parent link=\"panda_link8\"/>\n    <child link=\"panda_hand\"/>\n  </joint>",
                 "<parent link=\"panda_link8\"/>\n    <child link=\"panda_hand\"/>\n    "
                 "<mimic joint=\"panda_joint7\"/>\n  </joint>"));
}

/// RNEA of the locked model equals RNEA of the full model with the locked joints held at their
/// values (at rest there), on the remaining joints; FK of every frame agrees.
void check_locked_against_full(const Model& full_model, const Model& locked_model, unsigned seed) {
    const auto full = std::make_shared<const Model>(full_model);
    const auto locked = std::make_shared<const Model>(locked_model);
    BOOST_REQUIRE(locked->nv() + static_cast<int>(locked->locked_joints().size()) == full->nv());
    BOOST_TEST(std::abs(locked->total_mass() - full->total_mass()) < 1e-12);
    std::mt19937 rng(seed);
    const VecX q = test::random_state(locked->nv(), rng, 1.0),
               v = test::random_state(locked->nv(), rng, 1.0),
               a = test::random_state(locked->nv(), rng, 1.0);
    VecX qf = VecX::Zero(full->nv()), vf = qf, af = qf;
    std::vector<int> index(locked->nv());
    for (int i = 0; i < locked->nv(); i++) {
        index[i] = full->joint_id(locked->joint_names()[i]);
        qf(index[i]) = q(i);
        vf(index[i]) = v(i);
        af(index[i]) = a(i);
    }
    for (const auto& [name, value] : locked->locked_joints()) {
        qf(full->joint_id(name)) = value;
    }
    const VecX tau_full = rnea(full, qf, vf, af);
    const VecX tau_locked = rnea(locked, q, v, a);
    for (int i = 0; i < locked->nv(); i++) {
        BOOST_TEST(std::abs(tau_locked(i) - tau_full(index[i])) <
                   1e-11 * (1 + std::abs(tau_full(index[i]))));
    }
    BOOST_REQUIRE(locked->frames().size() == full->frames().size());
    for (const Frame& frame : full->frames()) {
        FrameKinematics fk_full(full, frame.name), fk_locked(locked, frame.name);
        fk_full.compute(qf, false);
        fk_locked.compute(q, false);
        BOOST_TEST((fk_full.position - fk_locked.position).norm() < 1e-13, frame.name);
        BOOST_TEST((fk_full.rotation - fk_locked.rotation).norm() < 1e-13, frame.name);
    }
}

}  // namespace

BOOST_AUTO_TEST_CASE(locked_fingers_leave_the_panda_arm) {
    ModelOptions options;
    options.locked_joints = {{"panda_finger_joint1", 0.03}, {"panda_finger_joint2", 0.01}};
    const Model locked = Model::from_urdf(kPanda, options);
    BOOST_TEST(locked.nv() == 7);
    BOOST_TEST(locked.frame("panda_leftfinger").body == 6);  // welded to the last arm body
    BOOST_TEST(locked.locked_joints().at("panda_finger_joint2") == 0.01);
    check_locked_against_full(Model::from_urdf(kPanda), locked, 1);
}

BOOST_AUTO_TEST_CASE(a_locked_arm_joint_is_welded_at_its_value) {
    ModelOptions options;
    options.locked_joints = {{"joint_4", 0.7}, {"joint_1", -2.5}};  // joint_1 is continuous
    const Model locked = Model::from_urdf(kGen3, options);
    BOOST_TEST(locked.nv() == 5);
    BOOST_CHECK_THROW(locked.joint_id("joint_4"), RaptorError);
    check_locked_against_full(Model::from_urdf(kGen3), locked, 2);
}

BOOST_AUTO_TEST_CASE(bad_locks_are_refused_with_the_joint_and_the_file) {
    const auto message = [](std::map<std::string, double> locks) {
        ModelOptions options;
        options.locked_joints = std::move(locks);
        return load_error(kPanda, options);
    };
    const std::string unknown = message({{"panda_joint9", 0.0}});
    BOOST_TEST(
        unknown.find(kPanda + ": locked_joints: unknown joint 'panda_joint9'") != std::string::npos,
        unknown);
    const std::string fixed = message({{"panda_hand_joint", 0.0}});
    BOOST_TEST(fixed.find("joint 'panda_hand_joint' is fixed already") != std::string::npos, fixed);
    const std::string outside = message({{"panda_finger_joint1", 0.05}});
    BOOST_TEST(outside.find("joint 'panda_finger_joint1' locked at 0.05, outside its limits [0, "
                            "0.04]") != std::string::npos,
               outside);
    const std::string nan = message({{"panda_joint2", std::nan("")}});
    BOOST_TEST(nan.find("non-finite") != std::string::npos, nan);
    ModelOptions bad_tolerance;
    bad_tolerance.inertia_tolerance = -1;
    BOOST_TEST(load_error(kPanda, bad_tolerance).find("inertia_tolerance") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(locking_a_master_locks_its_mimic_at_the_coupled_value) {
    const std::string path = panda_with_mimic(-1.0, 0.04);  // q2 = 0.04 - q1
    // Unlocked, the mimic follows its master as one DOF (tests/MimicJoints.cpp).
    BOOST_TEST(Model::from_urdf(path).nv() == 8);

    ModelOptions options;
    options.locked_joints = {{"panda_finger_joint1", 0.03}};
    const Model locked = Model::from_urdf(path, options);
    BOOST_TEST(locked.nv() == 7);
    BOOST_TEST(std::abs(locked.locked_joints().at("panda_finger_joint2") - 0.01) < 1e-15);
    // The same as the description without mimic, both fingers locked by hand.
    ModelOptions by_hand;
    by_hand.locked_joints = {{"panda_finger_joint1", 0.03}, {"panda_finger_joint2", 0.01}};
    check_locked_against_full(Model::from_urdf(kPanda), locked, 3);
    // The mimic finger sits where the hand-locked one does (0.04 - 0.03 = 0.01 m out).
    const Model reference = Model::from_urdf(kPanda, by_hand);
    BOOST_TEST((reference.frame("panda_rightfinger").placement.p -
                locked.frame("panda_rightfinger").placement.p)
                   .norm() < 1e-15);
    BOOST_TEST((reference.inertias().back().com - locked.inertias().back().com).norm() < 1e-15);

    // The mimic locked alone, while its master moves, would break the coupling.
    ModelOptions mimic_only;
    mimic_only.locked_joints = {{"panda_finger_joint2", 0.01}};
    const std::string alone = load_error(path, mimic_only);
    BOOST_TEST(alone.find("'panda_finger_joint2' mimics 'panda_finger_joint1', which is not "
                          "locked: lock 'panda_finger_joint1' instead") != std::string::npos,
               alone);
    // A master value that puts the mimic outside its limits: q2 = 0.04 - 0 = 0.04 is inside,
    // with multiplier 2 and offset 0.03 it is 0.03 + 2 * 0.01 = 0.05, outside.
    const std::string pushed = load_error(panda_with_mimic(2.0, 0.03), options);
    BOOST_TEST(
        pushed.find("'panda_finger_joint2' mimics 'panda_finger_joint1'") != std::string::npos,
        pushed);
    BOOST_TEST(pushed.find("outside its limits") != std::string::npos, pushed);
}

BOOST_AUTO_TEST_CASE(a_mimic_of_a_mimic_is_locked_through_the_chain) {
    const std::string xml = R"(<robot name="chain">
  <link name="base"/>
  <joint name="a" type="prismatic"><parent link="base"/><child link="la"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="la"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="b" type="prismatic"><parent link="la"/><child link="lb"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="a" multiplier="2" offset="0.1"/></joint>
  <link name="lb"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="c" type="revolute"><parent link="lb"/><child link="lc"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="b" multiplier="-1"/></joint>
  <link name="lc"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="d" type="revolute"><parent link="lc"/><child link="ld"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="ld"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
</robot>)";
    const std::string path = test::write_urdf("mimic_chain", xml);
    ModelOptions options;
    options.locked_joints = {{"a", 0.2}};
    const Model model = Model::from_urdf(path, options);
    BOOST_TEST(model.nv() == 1);
    BOOST_TEST(std::abs(model.locked_joints().at("b") - 0.5) < 1e-15);
    BOOST_TEST(std::abs(model.locked_joints().at("c") + 0.5) < 1e-15);
    // Frame lc sits at (0.2, 0.5, 0) turned by -0.5 rad about z.
    const Frame& lc = model.frame("lc");
    BOOST_TEST(lc.body == -1);
    BOOST_TEST((lc.placement.p - Eigen::Vector3d(0.2, 0.5, 0.0)).norm() < 1e-15);
    BOOST_TEST(std::abs(lc.placement.R(1, 0) - std::sin(-0.5)) < 1e-15);
}

BOOST_AUTO_TEST_CASE(a_mimic_tag_on_a_fixed_joint_is_ignored_with_a_warning) {
    const Model model = Model::from_urdf(panda_with_fixed_mimic("fixed_mimic"));
    BOOST_TEST(model.nv() == 9);
    BOOST_REQUIRE(model.warnings().size() == 1u);
    BOOST_TEST(model.warnings()[0].find("joint 'panda_hand_joint': <mimic> on a fixed joint") !=
               std::string::npos);
}

BOOST_AUTO_TEST_CASE(inconsistent_inertia_is_accepted_only_when_asked_and_within_tolerance) {
    // Principal moments (1, 1, 2.04): the triangle inequality broken by 0.04 (2% of the largest).
    const std::string path = test::write_urdf("triangle_2_percent", R"(<robot name="r">
  <link name="base"/>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="2.04"/></inertial></link>
</robot>)");
    const std::string strict = load_error(path, ModelOptions());
    BOOST_TEST(
        strict.find("link 'arm': inertia breaks the triangle inequality") != std::string::npos,
        strict);
    BOOST_TEST(strict.find("accept_inconsistent_inertia") != std::string::npos, strict);
    ModelOptions lenient;
    lenient.accept_inconsistent_inertia = true;
    const Model model = Model::from_urdf(path, lenient);
    BOOST_REQUIRE(model.warnings().size() == 1u);
    BOOST_TEST(model.warnings()[0].find("link 'arm': inertia breaks the triangle inequality") !=
               std::string::npos);
    BOOST_TEST(model.warnings()[0].find("by 0.04") != std::string::npos, model.warnings()[0]);
    lenient.inertia_tolerance = 0.01;  // 1% of 2.04 < 0.04
    const std::string beyond = load_error(path, lenient);
    BOOST_TEST(beyond.find("more than inertia_tolerance allows") != std::string::npos, beyond);
    // A negative principal moment within the tolerance is accepted too.
    const std::string not_psd = test::write_urdf("not_psd_small", R"(<robot name="r">
  <link name="base"/>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="-0.01"/></inertial></link>
</robot>)");
    BOOST_TEST(load_error(not_psd, ModelOptions()).find("not positive semi-definite") !=
               std::string::npos);
    lenient.inertia_tolerance = 0.1;
    const Model accepted = Model::from_urdf(not_psd, lenient);
    BOOST_TEST(accepted.warnings().size() >= 1u);
}

BOOST_AUTO_TEST_CASE(a_massless_link_with_a_placeholder_inertia_loads_leniently) {
    // Vendor files (the MotionBenchMaker Panda's panda_grasptarget) give a frame link zero mass
    // and a placeholder inertia: refused strictly, naming the option; loaded as massless with it.
    const std::string path = test::write_urdf("massless_placeholder", R"(<robot name="r">
  <link name="base"/>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="tip_joint" type="fixed"><parent link="arm"/><child link="tip"/><origin xyz="0.3 0 0"/></joint>
  <link name="tip"><inertial><mass value="0"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
</robot>)");
    const std::string strict = load_error(path, ModelOptions());
    BOOST_TEST(strict.find("link 'tip': zero mass but non-zero inertia") != std::string::npos,
               strict);
    BOOST_TEST(
        strict.find("ModelOptions::accept_inconsistent_inertia loads it") != std::string::npos,
        strict);
    ModelOptions lenient;
    lenient.accept_inconsistent_inertia = true;
    lenient.print_warnings = false;
    const Model model = Model::from_urdf(path, lenient);
    BOOST_REQUIRE(model.warnings().size() == 1u);
    BOOST_TEST(model.warnings()[0].find("link 'tip'") != std::string::npos);
    BOOST_TEST(model.warnings()[0].find("massless") != std::string::npos);
    // The tip adds nothing: the body's inertia is the arm's alone.
    BOOST_TEST(model.inertias()[0].mass == 1.0);
    BOOST_TEST((model.fixed_joint_names() == std::vector<std::string>{"tip_joint"}));
}

BOOST_AUTO_TEST_CASE(collision_elements_are_kept_on_their_frames) {
    const std::string path = test::write_urdf("collisions", R"(<robot name="r">
  <link name="base"><collision><geometry><box size="0.4 0.3 0.1"/></geometry></collision></link>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="arm">
    <inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <collision><origin xyz="0 0 0.2" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.05" length="0.4"/></geometry></collision>
    <collision><geometry><sphere radius="0.07"/></geometry></collision>
  </link>
  <joint name="weld" type="fixed"><parent link="arm"/><child link="tool"/><origin xyz="0 0 0.5"/></joint>
  <link name="tool"><collision><geometry><mesh filename="package://tools/meshes/tool.stl" scale="0.001 0.001 0.001"/></geometry></collision></link>
</robot>)");
    const Model model = Model::from_urdf(path);
    const auto& shapes = model.collision_shapes();
    BOOST_REQUIRE(shapes.size() == 4u);
    BOOST_TEST(static_cast<int>(shapes[0].type) == static_cast<int>(CollisionShape::Type::Box));
    BOOST_TEST(model.frames()[shapes[0].frame].name == "base");
    BOOST_TEST((shapes[0].size - Eigen::Vector3d(0.4, 0.3, 0.1)).norm() < 1e-15);
    BOOST_TEST(static_cast<int>(shapes[1].type) ==
               static_cast<int>(CollisionShape::Type::Cylinder));
    BOOST_TEST(model.frames()[shapes[1].frame].name == "arm");
    BOOST_TEST((shapes[1].origin.p - Eigen::Vector3d(0, 0, 0.2)).norm() < 1e-15);
    BOOST_TEST(std::abs(shapes[1].origin.R(0, 2) - 1.0) < 1e-12);  // z axis turned onto x
    BOOST_TEST(shapes[1].size(0) == 0.05);
    BOOST_TEST(shapes[1].size(1) == 0.4);
    BOOST_TEST(static_cast<int>(shapes[2].type) == static_cast<int>(CollisionShape::Type::Sphere));
    BOOST_TEST(shapes[2].size(0) == 0.07);
    BOOST_TEST(static_cast<int>(shapes[3].type) == static_cast<int>(CollisionShape::Type::Mesh));
    BOOST_TEST(model.frames()[shapes[3].frame].name == "tool");
    BOOST_TEST(shapes[3].mesh_uri == "package://tools/meshes/tool.stl");
    BOOST_TEST((shapes[3].size - Eigen::Vector3d::Constant(0.001)).norm() < 1e-15);
}

BOOST_AUTO_TEST_CASE(the_project_panda_with_a_mimic_gripper_is_panda_urdf_with_coupled_fingers) {
    const std::string path = std::string(RAPTOR_ROBOTS_DIR) + "/franka-panda/panda_mimic.urdf";
    BOOST_TEST(Model::from_urdf(path).nv() == 8);  // the mimic finger follows the other
    ModelOptions options;
    options.locked_joints = {{"panda_finger_joint1", 0.02}};
    const Model model = Model::from_urdf(path, options);
    BOOST_TEST(model.nv() == 7);
    BOOST_TEST(model.locked_joints().at("panda_finger_joint2") == 0.02);
    BOOST_TEST(model.collision_shapes().size() ==
               17u);  // 8 joint spheres, 6 segments, hand, fingers
    check_locked_against_full(Model::from_urdf(kPanda), model, 4);
}

BOOST_AUTO_TEST_CASE(warnings_are_kept_whether_or_not_they_are_printed) {
    ModelOptions quiet;
    quiet.print_warnings = false;
    BOOST_TEST(
        Model::from_urdf(panda_with_fixed_mimic("fixed_mimic_quiet"), quiet).warnings().size() ==
        1u);
}

BOOST_AUTO_TEST_SUITE_END()
