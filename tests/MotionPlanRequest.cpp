#include "MotionPlanRequest.h"

#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "PlanningScene.h"
#include "RaptorError.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_MotionPlanRequest)

using namespace RAPTOR;

namespace {

const std::string kProblems = RAPTOR_MBM_PROBLEMS;
const std::string kBenchmarkPanda = std::string(RAPTOR_MBM_DIR) + "/panda/panda.urdf";

Model benchmark_panda() {
    ModelOptions options;
    options.accept_inconsistent_inertia = true;  // panda_grasptarget: massless, with an inertia
    options.print_warnings = false;
    return Model::from_urdf(kBenchmarkPanda, options);
}

template <class F>
void check_message(F&& call, const std::vector<std::string>& pieces) {
    try {
        call();
        BOOST_ERROR("no exception; expected one naming " << pieces.front());
    } catch (const RaptorError& e) {
        const std::string message = e.what();
        for (const std::string& piece : pieces) {
            BOOST_TEST(message.find(piece) != std::string::npos,
                       "'" << piece << "' not in: " << message);
        }
    }
}

const std::string kRequest = R"(
start_state:
  joint_state:
    name: [j2, j1, fixed_finger]
    position: [0.2, 0.1, 0.065]
goal_constraints:
  - joint_constraints:
      - {joint_name: j1, position: %G1%, tolerance_above: 0.001, tolerance_below: 0.002}
      - {joint_name: j2, position: -0.4}
group_name: arm
allowed_planning_time: 5
)";

/// A two-joint arm with a fixed finger, written here.
const char* const kTwoLink = R"(<robot name="two">
  <link name="base"/><link name="l1"/><link name="l2"/><link name="finger"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.3 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  <joint name="fixed_finger" type="fixed"><parent link="l2"/><child link="finger"/></joint>
</robot>)";

Model two_link() {
    const std::string path = std::filesystem::temp_directory_path() /
                             ("raptor_two_link_" + std::to_string(getpid()) + ".urdf");
    std::ofstream(path) << kTwoLink;
    Model model = Model::from_urdf(path);
    std::filesystem::remove(path);
    return model;
}

std::string request_with_goal(const std::string& g1) {
    std::string text = kRequest;
    text.replace(text.find("%G1%"), 4, g1);
    return text;
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_motionbenchmaker_request) {
    const MotionPlanRequest request =
        read_motion_plan_request(kProblems + "/bookshelf_small_panda/request0001.yaml");
    BOOST_TEST(request.group_name == "panda_arm");
    BOOST_TEST(request.planner_id == "BKPIECEGood");
    BOOST_TEST(request.allowed_planning_time == 60.0);
    BOOST_TEST_REQUIRE(request.start.size() == 9u);
    BOOST_TEST(request.start[3].first == "panda_joint4");
    BOOST_TEST(request.start[3].second == -2.356);
    BOOST_TEST(request.start[8].second == 0.065);
    BOOST_TEST_REQUIRE(request.joint_goals.size() == 7u);
    BOOST_TEST(request.joint_goals[0].joint == "panda_joint1");
    BOOST_TEST(request.joint_goals[0].position == 1.48904932702624);
    BOOST_TEST(!request.pose_goal);

    // Against the benchmark's own Panda: the fingers are fixed there, ignored with a warning.
    const Model model = benchmark_panda();
    BOOST_TEST(model.nv() == 7);
    const PlanningQuery query = resolve_request(request, model, {}, false);
    BOOST_TEST(query.q_start(5) == 1.571);
    BOOST_TEST(query.q_goal(6) == 1.06196398075046);
    BOOST_TEST(query.joint_order.front() == "panda_joint1");
    BOOST_TEST_REQUIRE(query.warnings.size() == 2u);
    BOOST_TEST(query.warnings[0].find("'panda_finger_joint1' is fixed in the model") !=
               std::string::npos);
}

BOOST_AUTO_TEST_CASE(the_benchmark_panda_loads_leniently_and_is_refused_strictly) {
    // Its panda_grasptarget link: zero mass, a placeholder inertia (item 8 of issue 23).
    const Model model = benchmark_panda();
    bool warned = false;
    for (const std::string& w : model.warnings()) {
        warned = warned || (w.find("panda_grasptarget") != std::string::npos &&
                            w.find("massless") != std::string::npos);
    }
    BOOST_TEST(warned);
    check_message([] { Model::from_urdf(kBenchmarkPanda); },
                  {"panda_grasptarget", "zero mass but non-zero inertia",
                   "ModelOptions::accept_inconsistent_inertia"});
}

BOOST_AUTO_TEST_CASE(every_benchmark_request_resolves) {
    const Model model = benchmark_panda();
    int requests = 0;
    for (const auto& family : std::filesystem::directory_iterator(kProblems)) {
        for (const auto& file : std::filesystem::directory_iterator(family.path())) {
            if (file.path().filename().string().rfind("request", 0) != 0) {
                continue;
            }
            const PlanningQuery query =
                resolve_request(read_motion_plan_request(file.path().string()), model, {}, false);
            BOOST_TEST(query.q_goal.size() == 7, file.path());
            BOOST_TEST(query.dofs.size() == 7u);
            requests++;
        }
    }
    BOOST_TEST(requests == 420);
}

BOOST_AUTO_TEST_CASE(joint_order_tolerances_and_fixed_joints) {
    const Model model = two_link();
    const MotionPlanRequest request = parse_motion_plan_request(request_with_goal("0.5"));
    BOOST_TEST(request.joint_goals[0].tolerance_above == 0.001);
    BOOST_TEST(request.joint_goals[0].tolerance_below == 0.002);
    const PlanningQuery query = resolve_request(request, model, {}, false);
    BOOST_TEST((query.q_start - Eigen::Vector2d(0.1, 0.2)).norm() == 0.0);
    BOOST_TEST((query.q_goal - Eigen::Vector2d(0.5, -0.4)).norm() == 0.0);
    BOOST_TEST((query.joint_order == std::vector<std::string>{"j1", "j2"}));
    BOOST_TEST_REQUIRE(query.warnings.size() == 1u);
    BOOST_TEST(query.warnings[0].find("'fixed_finger' is fixed") != std::string::npos);
    // A locked joint is compared with its lock.
    ModelOptions locked;
    locked.locked_joints = {{"j2", 0.2}};
    locked.print_warnings = false;
    const std::string path = std::filesystem::temp_directory_path() /
                             ("raptor_two_link_locked_" + std::to_string(getpid()) + ".urdf");
    std::ofstream(path) << kTwoLink;
    const Model one = Model::from_urdf(path, locked);
    std::filesystem::remove(path);
    const PlanningQuery q1 = resolve_request(request, one, {}, false);
    BOOST_TEST(q1.q_start.size() == 1);
    // start 0.2 matches the lock; the goal's -0.4 does not: one warning for j2, one for the finger.
    BOOST_TEST_REQUIRE(q1.warnings.size() == 2u);
    BOOST_TEST(q1.warnings[1].find("'j2' is locked at 0.2") != std::string::npos, q1.warnings[1]);
}

BOOST_AUTO_TEST_CASE(bad_requests_are_refused_naming_file_joint_and_value) {
    const Model model = two_link();
    check_message(
        [&] {
            resolve_request(parse_motion_plan_request(request_with_goal("1.5"), "r.yaml"), model);
        },
        {"r.yaml", "goal_constraints[0]", "'j1'", "1.5", "outside its limits [-1, 1]"});
    std::string unknown = request_with_goal("0.5");
    unknown.replace(unknown.find("fixed_finger"), 12, "elbow_joint");
    check_message([&] { resolve_request(parse_motion_plan_request(unknown, "r.yaml"), model); },
                  {"r.yaml", "start_state", "'elbow_joint' is not a joint of"});
    std::string missing = request_with_goal("0.5");
    missing.replace(missing.find("[j2, j1, fixed_finger]"), 22, "[j1, fixed_finger, j9]");
    check_message([&] { resolve_request(parse_motion_plan_request(missing, "r.yaml"), model); },
                  {"'j9' is not a joint"});
    // A scene's robot_state fills a start the request leaves out.
    std::string partial = request_with_goal("0.5");
    partial.replace(partial.find("[j2, j1, fixed_finger]"), 22, "[j1]");
    partial.replace(partial.find("[0.2, 0.1, 0.065]"), 17, "[0.1]");
    check_message([&] { resolve_request(parse_motion_plan_request(partial, "r.yaml"), model); },
                  {"start_state: no position for joint 'j2'"});
    const PlanningQuery filled =
        resolve_request(parse_motion_plan_request(partial), model, {{"j2", -0.3}}, false);
    BOOST_TEST(filled.q_start(1) == -0.3);

    check_message([] { parse_motion_plan_request("start_state: {}\n", "r.yaml"); },
                  {"r.yaml", "goal_constraints", "missing"});
    check_message([] { parse_motion_plan_request("goal_constraints: []\n", "r.yaml"); },
                  {"goal_constraints", "no goal"});
    check_message([] { parse_motion_plan_request("goal_constraints: [{}]\n", "r.yaml"); },
                  {"neither joint_constraints nor position_constraints"});
    check_message(
        [] {
            parse_motion_plan_request(
                "start_state: {joint_state: {name: [a, b], position: [1]}}\ngoal_constraints: "
                "[{joint_constraints: [{joint_name: a, position: 0}]}]\n",
                "r.yaml");
        },
        {"start_state.joint_state.position", "1 values, expected 2"});
    check_message(
        [] {
            parse_motion_plan_request(
                "goal_constraints: [{joint_constraints: [{joint_name: a, "
                "position: 0, tolerance_above: -1}]}]\n",
                "r.yaml");
        },
        {"tolerance_above", "-1", "tolerance >= 0"});
    check_message(
        [] {
            parse_motion_plan_request(
                "goal_constraints: [{joint_constraints: [{joint_name: a, "
                "position: 0}, {joint_name: a, position: 1}]}]\n",
                "r.yaml");
        },
        {"'a' is named twice"});
    check_message([] { parse_motion_plan_request("{unclosed", "r.yaml"); }, {"not valid YAML"});
    check_message([] { read_motion_plan_request("/no/such/request.yaml"); },
                  {"/no/such/request.yaml: cannot open"});
}

BOOST_AUTO_TEST_CASE(pose_goals_are_read) {
    const std::string text = R"(
goal_constraints:
  - position_constraints:
      - link_name: l2
        target_point_offset: {x: 0.1, y: 0, z: 0}
        constraint_region:
          primitives: [{type: sphere, dimensions: [0.01]}]
          primitive_poses: [{position: {x: 0.4, y: 0.2, z: 0}, orientation: {x: 0, y: 0, z: 0, w: 1}}]
    orientation_constraints:
      - link_name: l2
        orientation: {x: 0, y: 0, z: 0.7071067811865476, w: 0.7071067811865476}
        absolute_x_axis_tolerance: 0.02
        absolute_y_axis_tolerance: 0.01
        absolute_z_axis_tolerance: 0.03
start_state: {joint_state: {name: [j1, j2], position: [0, 0]}}
)";
    const MotionPlanRequest request = parse_motion_plan_request(text);
    BOOST_TEST_REQUIRE(request.pose_goal.has_value());
    const PoseGoal& goal = *request.pose_goal;
    BOOST_TEST(goal.link == "l2");
    BOOST_TEST((goal.offset - Eigen::Vector3d(0.1, 0, 0)).norm() == 0.0);
    BOOST_TEST((goal.position - Eigen::Vector3d(0.4, 0.2, 0)).norm() == 0.0);
    BOOST_TEST(goal.position_tolerance == 0.01);
    BOOST_TEST_REQUIRE(goal.rotation.has_value());
    BOOST_TEST(((*goal.rotation) * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm() <
               1e-12);
    BOOST_TEST(goal.rotation_tolerance == 0.01);
    const Model model = two_link();
    const PlanningQuery query = resolve_request(request, model, {}, false);
    BOOST_TEST(query.q_goal.size() == 0);
    BOOST_TEST(query.pose_goal.has_value());
    std::string elsewhere = text;
    elsewhere.replace(elsewhere.find("link_name: l2"), 13, "link_name: l7");
    check_message([&] { resolve_request(parse_motion_plan_request(elsewhere), model, {}, false); },
                  {"l7"});
}

BOOST_AUTO_TEST_SUITE_END()
