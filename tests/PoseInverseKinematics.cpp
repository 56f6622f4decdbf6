// Pose goals by inverse kinematics (solve_pose_goal): random reachable poses of the benchmark
// Panda are reached within their tolerances from other configurations, an unreachable one and
// refused solutions say why, and MotionPlanner plans a benchmark problem whose goal is given as
// the hand's pose.
#include "PoseInverseKinematics.h"

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <random>

#include "CollisionGeometry.h"
#include "FrameKinematics.h"
#include "MotionPlanner.h"
#include "RaptorError.h"
#include "Srdf.h"

BOOST_AUTO_TEST_SUITE(test_PoseInverseKinematics)

using namespace RAPTOR;

namespace {

const std::string kPanda = std::string(RAPTOR_MBM_DIR) + "/panda/";
const std::string kProblems = RAPTOR_MBM_PROBLEMS;

std::shared_ptr<const Model> spherized_panda() {
    ModelOptions options;
    options.accept_inconsistent_inertia = true;
    options.print_warnings = false;
    return std::make_shared<const Model>(
        Model::from_urdf(kPanda + "panda_spherized.urdf", options));
}

VecX random_configuration(const Model& model, std::mt19937& rng) {
    VecX q(model.nv());
    for (int j = 0; j < model.nv(); j++) {
        q(j) = std::uniform_real_distribution<double>(model.position_lower()(j),
                                                      model.position_upper()(j))(rng);
    }
    return q;
}

/// The pose of `link` (offset in its frame) at q, as a goal with the given tolerances.
PoseGoal pose_at(std::shared_ptr<const Model> model, const std::string& link,
                 const Eigen::Vector3d& offset, const VecX& q, double position_tolerance,
                 double rotation_tolerance, bool oriented = true) {
    FrameKinematics fk(model, link, Transform(Eigen::Matrix3d::Identity(), offset));
    fk.compute(q, false);
    PoseGoal goal;
    goal.link = link;
    goal.offset = offset;
    goal.position = fk.position;
    goal.position_tolerance = position_tolerance;
    if (oriented) {
        goal.rotation = fk.rotation;
        goal.rotation_tolerance = rotation_tolerance;
    }
    return goal;
}

}  // namespace

BOOST_AUTO_TEST_CASE(random_poses_are_reached_within_their_tolerances) {
    auto model = spherized_panda();
    std::mt19937 rng(4);
    const Eigen::Vector3d offset(0.0, 0.0, 0.1);
    for (int trial = 0; trial < 20; trial++) {
        const VecX target = random_configuration(*model, rng);
        const VecX start = random_configuration(*model, rng);
        const bool oriented = trial % 4 != 3;  // every fourth: the position only
        const PoseGoal goal = pose_at(model, "panda_hand", offset, target, 1e-3, 1e-2, oriented);
        const PoseIkResult ik = solve_pose_goal(model, goal, start, nullptr);
        BOOST_TEST_REQUIRE(ik.success, "trial " << trial << ": " << ik.failure);
        // Independently: the frame's pose at the answer, and the limits.
        FrameKinematics fk(model, "panda_hand", Transform(Eigen::Matrix3d::Identity(), offset));
        fk.compute(ik.q, false);
        BOOST_TEST((fk.position - goal.position).norm() <= 1e-3);
        BOOST_TEST(std::abs((fk.position - goal.position).norm() - ik.position_error) < 1e-12);
        if (oriented) {
            const double angle =
                Eigen::AngleAxisd(*goal.rotation * fk.rotation.transpose()).angle();
            BOOST_TEST(angle <= 1e-2);
        } else {
            BOOST_TEST(ik.rotation_error == 0.0);
        }
        BOOST_TEST((ik.q - model->position_lower()).minCoeff() >= 0.0);
        BOOST_TEST((model->position_upper() - ik.q).minCoeff() >= 0.0);
    }
    // Started at the answer itself: no search, the start is returned.
    const VecX target = random_configuration(*model, rng);
    const PoseIkResult same = solve_pose_goal(
        model, pose_at(model, "panda_hand", offset, target, 1e-3, 1e-2), target, nullptr);
    BOOST_TEST(same.success);
    BOOST_TEST(same.attempts == 1);
    BOOST_TEST((same.q - target).norm() < 1e-12);
}

BOOST_AUTO_TEST_CASE(failures_and_bad_input_say_why) {
    auto model = spherized_panda();
    const VecX q = VecX::Zero(model->nv());
    PoseIkSettings quick;
    quick.attempts = 5;
    PoseGoal far = pose_at(model, "panda_hand", Eigen::Vector3d::Zero(), q, 1e-3, 1e-2);
    far.position += Eigen::Vector3d(3.0, 0.0, 0.0);  // beyond the Panda's reach
    const PoseIkResult unreachable = solve_pose_goal(model, far, q, nullptr, quick);
    BOOST_TEST(!unreachable.success);
    BOOST_TEST(unreachable.attempts == 5);
    BOOST_TEST(unreachable.position_error > 1.5);
    BOOST_TEST(unreachable.failure.find("link 'panda_hand' after 5 starts") != std::string::npos,
               unreachable.failure);
    BOOST_TEST(unreachable.failure.find("rad from the goal (tolerances 1 mm, 0.01 rad)") !=
                   std::string::npos,
               unreachable.failure);
    // Every solution refused (as a collision check would): counted and said.
    const PoseGoal reachable = pose_at(model, "panda_hand", Eigen::Vector3d::Zero(), q, 1e-3, 1e-2);
    const PoseIkResult refused = solve_pose_goal(
        model, reachable, q, [](const VecX&) { return false; }, quick);
    BOOST_TEST(!refused.success);
    BOOST_TEST(refused.rejected >= 1);
    BOOST_TEST(refused.failure.find("refused") != std::string::npos, refused.failure);
    // An unknown link, a start of the wrong size.
    PoseGoal unknown = reachable;
    unknown.link = "panda_link42";
    BOOST_CHECK_THROW(solve_pose_goal(model, unknown, q, nullptr), RaptorError);
    BOOST_CHECK_THROW(solve_pose_goal(model, reachable, VecX::Zero(3), nullptr), RaptorError);
}

BOOST_AUTO_TEST_CASE(the_planner_reaches_a_pose_goal) {
    // box_panda 0001 with its goal given as panda_hand's pose (1 mm, 0.01 rad) instead of joint
    // values: planned, and the plan ends at that pose, clear of the scene.
    auto model = spherized_panda();
    SphereCoverSettings cover;
    cover.print_warnings = false;
    MotionPlannerSettings settings;
    settings.threads = 2;
    settings.time_limit = 120.0;  // no time pressure (sanitizer builds are slower)
    MotionLimits limits = model_limits(*model);
    const MotionPlanner planner(model, collision_spheres_from_urdf(*model, cover).spheres,
                                read_srdf(kPanda + "panda.srdf").disabled_collisions, limits,
                                nullptr, settings);
    const PlanningScene scene = read_planning_scene(kProblems + "/box_panda/scene0001.yaml");
    MotionPlanRequest request = read_motion_plan_request(kProblems + "/box_panda/request0001.yaml");
    const PlanningQuery joint_goal = resolve_request(request, *model, scene.robot_state, false);
    request.joint_goals.clear();
    request.pose_goal =
        pose_at(model, "panda_hand", Eigen::Vector3d::Zero(), joint_goal.q_goal, 1e-3, 1e-2);
    const MotionPlan plan = planner.plan(scene, request);
    BOOST_TEST_REQUIRE(plan.success, plan.failure);
    const bool said = std::any_of(plan.warnings.begin(), plan.warnings.end(), [](const auto& w) {
        return w.find("by inverse kinematics") != std::string::npos;
    });
    BOOST_TEST(said);
    FrameKinematics fk(model, "panda_hand");
    fk.compute(plan.q_goal, false);
    BOOST_TEST((fk.position - request.pose_goal->position).norm() <= 1e-3);
    BOOST_TEST(Eigen::AngleAxisd(*request.pose_goal->rotation * fk.rotation.transpose()).angle() <=
               1e-2);
    BOOST_TEST(plan.joint_order.size() == 7u);
    BOOST_TEST(plan.min_clearance >= 0.0);
    // A pose out of reach fails with the reason, not an exception.
    request.pose_goal->position += Eigen::Vector3d(0.0, 0.0, 3.0);
    MotionPlannerSettings quick = settings;
    quick.inverse_kinematics.attempts = 3;
    const MotionPlanner hurried(model, planner.spheres, planner.robot_allowed, limits, nullptr,
                                quick);
    const MotionPlan out_of_reach = hurried.plan(scene, request);
    BOOST_TEST(!out_of_reach.success);
    BOOST_TEST(out_of_reach.failure.find("goal: no inverse kinematics solution for link "
                                         "'panda_hand'") == 0,
               out_of_reach.failure);
}

BOOST_AUTO_TEST_SUITE_END()
