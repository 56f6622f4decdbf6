// The benchmark's verdict on trajectories that MotionPlanner returns, checked without anything
// the planner uses for geometry or dynamics: the benchmark Panda's collision meshes (OBJ, read
// here) against the scene's boxes and cylinders and against each other, with FCL (libfcl-dev,
// a test-only dependency), placed by KDL's forward kinematics (liborocos-kdl-dev) from the URDF;
// torques from KDL's recursive Newton-Euler on our published-parameter Panda. Every one of the
// CSV's 1000 samples is checked, on the first problem of each of the seven families.
#include <fcl/fcl.h>
#include <urdf_parser/urdf_parser.h>
#include <boost/test/unit_test.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "CollisionGeometry.h"
#include "MeshFiles.h"
#include "MotionPlanRequest.h"
#include "MotionPlanner.h"
#include "Srdf.h"
#include "TriangleDistance.h"

BOOST_AUTO_TEST_SUITE(test_MotionBenchmarkCheck)

using namespace RAPTOR;

namespace {

const std::string kPanda = std::string(RAPTOR_MBM_DIR) + "/panda/";
const std::string kProblems = RAPTOR_MBM_PROBLEMS;
using Mesh = fcl::BVHModel<fcl::OBBRSSd>;

/// Vertices and triangles of an OBJ file ("v x y z", "f a b c ..." with a/b/c index forms;
/// polygons fanned into triangles).
std::shared_ptr<Mesh> fcl_mesh_from_obj(const std::string& path, const Eigen::Vector3d& scale) {
    std::ifstream in(path);
    BOOST_REQUIRE_MESSAGE(in, "cannot read " << path);
    std::vector<fcl::Vector3d> vertices;
    std::vector<fcl::Triangle> triangles;
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::string kind;
        words >> kind;
        if (kind == "v") {
            double x, y, z;
            words >> x >> y >> z;
            vertices.emplace_back(scale(0) * x, scale(1) * y, scale(2) * z);
        } else if (kind == "f") {
            std::vector<int> corners;
            std::string corner;
            while (words >> corner) {
                corners.push_back(std::stoi(corner.substr(0, corner.find('/'))) - 1);
            }
            for (size_t k = 2; k < corners.size(); k++) {
                triangles.emplace_back(corners[0], corners[k - 1], corners[k]);
            }
        }
    }
    BOOST_REQUIRE(!vertices.empty() && !triangles.empty());
    auto mesh = std::make_shared<Mesh>();
    mesh->beginModel();
    mesh->addSubModel(vertices, triangles);
    mesh->endModel();
    return mesh;
}

fcl::Transform3d to_fcl(const KDL::Frame& f) {
    fcl::Transform3d T = fcl::Transform3d::Identity();
    for (int r = 0; r < 3; r++) {
        for (int c = 0; c < 3; c++) {
            T.linear()(r, c) = f.M(r, c);
        }
        T.translation()(r) = f.p(r);
    }
    return T;
}

fcl::Transform3d to_fcl(const urdf::Pose& pose) {
    double x, y, z, w;
    pose.rotation.getQuaternion(x, y, z, w);
    fcl::Transform3d T = fcl::Transform3d::Identity();
    T.linear() = Eigen::Quaterniond(w, x, y, z).toRotationMatrix();
    T.translation() << pose.position.x, pose.position.y, pose.position.z;
    return T;
}

/// The benchmark's robot as the benchmark checks it: one FCL mesh object per collision element.
struct MeshRobot {
    KDL::Tree tree;
    struct Part {
        std::string link;
        fcl::Transform3d origin;
        std::shared_ptr<fcl::CollisionObjectd> object;
    };
    std::vector<Part> parts;

    MeshRobot() {
        BOOST_REQUIRE(kdl_parser::treeFromFile(kPanda + "panda.urdf", tree));
        const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDFFile(kPanda + "panda.urdf");
        BOOST_REQUIRE(urdf);
        for (const auto& [name, link] : urdf->links_) {
            for (const urdf::CollisionSharedPtr& collision : link->collision_array) {
                BOOST_REQUIRE(collision->geometry->type == urdf::Geometry::MESH);
                const auto* mesh = static_cast<const urdf::Mesh*>(collision->geometry.get());
                std::string file = mesh->filename;
                file = file.substr(file.find("meshes/"));
                const auto shape = fcl_mesh_from_obj(
                    kPanda + file, Eigen::Vector3d(mesh->scale.x, mesh->scale.y, mesh->scale.z));
                parts.push_back({name, to_fcl(collision->origin),
                                 std::make_shared<fcl::CollisionObjectd>(shape)});
            }
        }
        BOOST_REQUIRE(parts.size() >= 10u);
    }

    /// Places every part at the arm configuration (joint name -> value).
    void place(const std::map<std::string, double>& joints) {
        KDL::JntArray q(tree.getNrOfJoints());
        for (const auto& [name, segment] : tree.getSegments()) {
            const KDL::Joint& joint = segment.segment.getJoint();
            if (joint.getType() != KDL::Joint::None) {
                q(segment.q_nr) = joints.at(joint.getName());
            }
        }
        KDL::TreeFkSolverPos_recursive fk(tree);
        for (Part& part : parts) {
            KDL::Frame frame;
            BOOST_REQUIRE(fk.JntToCart(q, frame, part.link) >= 0);
            part.object->setTransform(to_fcl(frame) * part.origin);
            part.object->computeAABB();
        }
    }
};

struct Contact {
    bool found = false;
    std::string what;
    double depth = 0.0;  // m, the deepest penetration FCL reports along the trajectory
};

/// What the benchmark's own tools say about one CSV of a plan in a scene.
struct Verdict {
    int rows = 0;
    Contact first;              // the first mesh contact (scene or non-disabled self pair)
    double worst_torque = 0.0;  // max |tau| / limit, KDL's torques
};

/// Every row of a CSV in the examples' layout (joints in joint_order, the model DOFs dofs):
/// position, velocity and acceleration limits (a failed requirement names the row), FCL on the
/// meshes against the scene's objects and the non-disabled self pairs, KDL's torques against
/// the CSV's and the limits.
Verdict check_csv(MeshRobot& robot, const KDL::Tree& dynamics_tree, KDL::TreeIdSolver_RNE& kdl_rnea,
                  const Model& model, const MotionLimits& limits, const Srdf& srdf,
                  const PlanningScene& scene, const std::vector<std::string>& joint_order,
                  const std::vector<int>& dofs, const std::string& csv) {
    // The scene's objects.
    std::vector<std::pair<std::string, std::shared_ptr<fcl::CollisionObjectd>>> objects;
    for (const BoxObstacle& box : scene.obstacles.boxes) {
        fcl::Transform3d T = fcl::Transform3d::Identity();
        T.linear() = box.rotation;
        T.translation() = box.center;
        objects.emplace_back(box.name, std::make_shared<fcl::CollisionObjectd>(
                                           std::make_shared<fcl::Boxd>(2.0 * box.half_sizes), T));
    }
    for (const CylinderObstacle& cylinder : scene.obstacles.cylinders) {
        fcl::Transform3d T = fcl::Transform3d::Identity();
        T.linear() = cylinder.rotation;
        T.translation() = cylinder.center;
        objects.emplace_back(
            cylinder.name,
            std::make_shared<fcl::CollisionObjectd>(
                std::make_shared<fcl::Cylinderd>(cylinder.radius, 2.0 * cylinder.half_length), T));
    }
    BOOST_REQUIRE(scene.obstacles.spheres.empty());
    for (auto& object : objects) {
        object.second->computeAABB();
    }
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);
    const int n = static_cast<int>(joint_order.size());
    Verdict verdict;
    Contact& first = verdict.first;
    while (std::getline(in, line)) {
        std::vector<double> v;
        std::stringstream cells(line);
        std::string cell;
        while (std::getline(cells, cell, ',')) {
            v.push_back(std::stod(cell));
        }
        BOOST_REQUIRE(static_cast<int>(v.size()) == 1 + 4 * n);
        std::map<std::string, double> joints, rates, accelerations;
        for (int k = 0; k < n; k++) {
            joints[joint_order[k]] = v[1 + k];
            rates[joint_order[k]] = v[1 + n + k];
            accelerations[joint_order[k]] = v[1 + 2 * n + k];
            BOOST_REQUIRE(std::abs(v[1 + n + k]) <= limits.velocity(dofs[k]) + 1e-9);
            BOOST_REQUIRE(std::abs(v[1 + 2 * n + k]) <= limits.acceleration(dofs[k]) + 1e-9);
            BOOST_REQUIRE(v[1 + k] >= limits.q_lower(dofs[k]) - 1e-9);
            BOOST_REQUIRE(v[1 + k] <= limits.q_upper(dofs[k]) + 1e-9);
        }
        robot.place(joints);
        fcl::CollisionRequestd ask(1, true);  // one contact, with its depth
        for (const MeshRobot::Part& part : robot.parts) {
            for (const auto& [name, object] : objects) {
                if (scene.allowed.allowed(part.link, name)) {
                    continue;
                }
                fcl::CollisionResultd result;
                if (fcl::collide(part.object.get(), object.get(), ask, result) > 0) {
                    if (!first.found) {
                        first = {true, part.link + " against " + name +
                                           " at t = " + std::to_string(v[0])};
                    }
                    first.depth = std::max(first.depth, result.getContact(0).penetration_depth);
                }
            }
        }
        for (size_t a = 0; a < robot.parts.size(); a++) {
            for (size_t b = a + 1; b < robot.parts.size(); b++) {
                const std::string& la = robot.parts[a].link;
                const std::string& lb = robot.parts[b].link;
                if (la == lb || srdf.disabled_collisions.allowed(la, lb) ||
                    scene.allowed.allowed(la, lb)) {
                    continue;
                }
                fcl::CollisionResultd result;
                if (!first.found && fcl::collide(robot.parts[a].object.get(),
                                                 robot.parts[b].object.get(), ask, result) > 0) {
                    first = {true, la + " against " + lb + " at t = " + std::to_string(v[0])};
                }
            }
        }
        // KDL's torques on our published-parameter Panda, fingers held at 0.
        KDL::JntArray q(dynamics_tree.getNrOfJoints()), qd(q.rows()), qdd(q.rows()), tau(q.rows());
        KDL::WrenchMap no_wrenches;
        for (const auto& [name, segment] : dynamics_tree.getSegments()) {
            const KDL::Joint& joint = segment.segment.getJoint();
            if (joint.getType() != KDL::Joint::None && joints.count(joint.getName())) {
                q(segment.q_nr) = joints[joint.getName()];
                qd(segment.q_nr) = rates[joint.getName()];
                qdd(segment.q_nr) = accelerations[joint.getName()];
            }
            no_wrenches[name] = KDL::Wrench::Zero();
        }
        BOOST_REQUIRE(kdl_rnea.CartToJnt(q, qd, qdd, no_wrenches, tau) >= 0);
        for (const auto& [name, segment] : dynamics_tree.getSegments()) {
            const KDL::Joint& joint = segment.segment.getJoint();
            if (joint.getType() != KDL::Joint::None && joints.count(joint.getName())) {
                const int dof = model.joint_id(joint.getName());
                const int column = static_cast<int>(
                    std::find(joint_order.begin(), joint_order.end(), joint.getName()) -
                    joint_order.begin());
                // The CSV's torque is ours; KDL's agrees and is within the limit.
                BOOST_REQUIRE(std::abs(tau(segment.q_nr) - v[1 + 3 * n + column]) < 1e-6);
                verdict.worst_torque = std::max(verdict.worst_torque,
                                                std::abs(tau(segment.q_nr)) / limits.torque(dof));
            }
        }
        verdict.rows++;
    }
    return verdict;
}

}  // namespace

BOOST_AUTO_TEST_CASE(triangle_tree_distance_agrees_with_fcl_on_the_panda_meshes) {
    // The self pairs' narrow phase (TriangleTree, Constraints/TriangleDistance.h) against FCL's
    // mesh distance on the benchmark Panda's link5, link7 and hand meshes at random relative
    // poses, from touching to 0.2 m apart: the same distance where FCL finds none in contact,
    // 0 where FCL finds contact.
    const std::string dir = kPanda + "meshes/collision/";
    auto ours = [&](const std::string& file) {
        const std::vector<float> f = read_mesh(dir + file);
        std::vector<Triangle> out;
        for (size_t k = 0; k + 8 < f.size(); k += 9) {
            out.push_back({Eigen::Vector3d(f[k], f[k + 1], f[k + 2]),
                           Eigen::Vector3d(f[k + 3], f[k + 4], f[k + 5]),
                           Eigen::Vector3d(f[k + 6], f[k + 7], f[k + 8])});
        }
        return TriangleTree(out);
    };
    const std::vector<std::string> files = {"link5.obj", "link7.obj", "hand.obj"};
    std::mt19937 rng(29);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int apart = 0, touching = 0;
    for (size_t i = 0; i < files.size(); i++) {
        for (size_t j = 0; j < files.size(); j++) {
            const TriangleTree a = ours(files[i]), b = ours(files[j]);
            const auto fa = fcl_mesh_from_obj(dir + files[i], Eigen::Vector3d::Ones());
            const auto fb = fcl_mesh_from_obj(dir + files[j], Eigen::Vector3d::Ones());
            for (int trial = 0; trial < 8; trial++) {
                const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
                const Eigen::Matrix3d R = Eigen::AngleAxisd(3.0 * u(rng), axis).toRotationMatrix();
                const Eigen::Vector3d p =
                    (0.05 + 0.03 * trial) * Eigen::Vector3d(u(rng), u(rng), u(rng));
                fcl::Transform3d T = fcl::Transform3d::Identity();
                T.linear() = R;
                T.translation() = p;
                fcl::CollisionObjectd oa(fa, fcl::Transform3d::Identity()), ob(fb, T);
                fcl::CollisionRequestd ask;
                fcl::CollisionResultd hit;
                const double mine = a.distance(b, Transform(R, p));
                if (fcl::collide(&oa, &ob, ask, hit) > 0) {
                    BOOST_TEST(mine == 0.0);
                    touching++;
                    continue;
                }
                fcl::DistanceRequestd request(true);
                fcl::DistanceResultd result;
                fcl::distance(&oa, &ob, request, result);
                BOOST_TEST(mine == result.min_distance, boost::test_tools::tolerance(1e-6));
                apart++;
            }
        }
    }
    BOOST_TEST_MESSAGE("TriangleTree vs FCL: " << apart << " apart, " << touching << " touching");
    BOOST_TEST(apart > 10);
    BOOST_TEST(touching > 10);
}

BOOST_AUTO_TEST_CASE(planned_trajectories_are_clean_on_the_meshes_and_within_kdl_torques) {
    // The benchmark's spherized Panda plans, its collision meshes check (files.meshes): the
    // published spheres leave parts of the meshes out (faces by centimetres), and a plan that
    // only the spheres checked touched side_frontB of cage_panda with panda_link5's mesh, 5.2 mm
    // deep. One thread and no deadline keep the plans, and this verdict, the same every run.
    const std::string dynamics_urdf = std::string(RAPTOR_ROBOTS_DIR) + "/franka-panda/panda.urdf";
    MotionPlannerFiles files;
    files.robot = kPanda + "panda_spherized.urdf";
    files.srdf = kPanda + "panda.srdf";
    files.dynamics = dynamics_urdf;
    files.meshes = kPanda + "panda.urdf";
    files.acceleration_limits.resize(7);
    files.acceleration_limits << 15, 7.5, 10, 12.5, 15, 20, 20;
    MotionPlannerSettings settings;
    settings.threads = 1;
    settings.time_limit = 60.0;  // no deadline decides which seed wins
    const MotionPlannerSetup setup = make_motion_planner(files, settings);
    const MotionPlanner& planner = *setup.planner;
    const std::shared_ptr<const Model> model = planner.model;
    const MotionLimits& limits = planner.limits;
    const Srdf srdf = read_srdf(files.srdf);
    BOOST_TEST(limits.torque.size() == 7);

    MeshRobot robot;
    KDL::Tree dynamics_tree;
    BOOST_REQUIRE(kdl_parser::treeFromFile(dynamics_urdf, dynamics_tree));
    KDL::TreeIdSolver_RNE kdl_rnea(dynamics_tree, KDL::Vector(0, 0, -9.81));

    // The check can fail: a box at the hand's origin, with the arm at mid-range, collides (FCL's
    // meshes are surfaces: a box inside one would not; the scenes' objects are solid).
    {
        std::map<std::string, double> rest;
        for (int j = 0; j < model->nv(); j++) {
            rest[model->joint_names()[j]] = 0.5 * (limits.q_lower(j) + limits.q_upper(j));
        }
        robot.place(rest);
        const MeshRobot::Part* hand = nullptr;
        for (const MeshRobot::Part& part : robot.parts) {
            hand = part.link == "panda_hand" ? &part : hand;
        }
        BOOST_REQUIRE(hand);
        fcl::Transform3d at_hand = hand->object->getTransform();
        fcl::CollisionObjectd box(std::make_shared<fcl::Boxd>(0.1, 0.1, 0.1), at_hand);
        box.computeAABB();
        fcl::CollisionRequestd ask;
        fcl::CollisionResultd result;
        BOOST_TEST(fcl::collide(hand->object.get(), &box, ask, result) > 0);
        at_hand.translation() += Eigen::Vector3d(0.0, 0.0, 1.0);
        box.setTransform(at_hand);
        box.computeAABB();
        fcl::CollisionResultd away;
        BOOST_TEST(fcl::collide(hand->object.get(), &box, ask, away) == 0);
    }

    int solved = 0, checked_samples = 0;
    for (const std::string family :
         {"bookshelf_small_panda", "bookshelf_tall_panda", "bookshelf_thin_panda", "box_panda",
          "cage_panda", "table_pick_panda", "table_under_pick_panda"}) {
        const std::string folder = kProblems + "/" + family + "/";
        const PlanningScene scene = read_planning_scene(folder + "scene0001.yaml");
        const MotionPlanRequest request = read_motion_plan_request(folder + "request0001.yaml");
        const MotionPlan plan = planner.plan(scene, request);
        BOOST_TEST_MESSAGE(family << ": " << (plan.success ? "solved" : plan.failure));
        if (!plan.success) {
            continue;  // the success rate is the benchmark's figure; a failure is no false claim
        }
        solved++;
        // The rows of the CSV the benchmark program writes.
        const std::string csv = std::string(RAPTOR_TEST_OUTPUT_DIR) + "/check_" + family + ".csv";
        planner.write_csv(plan, csv, 1000);
        const Verdict verdict = check_csv(robot, dynamics_tree, kdl_rnea, *model, limits, srdf,
                                          scene, plan.joint_order, plan.dofs, csv);
        const int rows = verdict.rows;
        const Contact& first = verdict.first;
        const double worst_torque = verdict.worst_torque;
        checked_samples += rows;
        BOOST_TEST(rows == 1000);
        BOOST_TEST(!first.found, family << ": the meshes collide: " << first.what << ", up to "
                                        << 1000 * first.depth << " mm deep");
        BOOST_TEST(worst_torque <= 1.0,
                   family << ": torque at " << 100 * worst_torque << " % of a limit");
    }
    BOOST_TEST_MESSAGE(solved << " of 7 solved; " << checked_samples
                              << " samples checked on the meshes");
    BOOST_TEST(solved >= 5);  // the first problem of each family; the benchmark's rate is higher
}

/// The same verdict on a whole results folder of raptor_motion_benchmark (benchmarks/README.md):
///   RAPTOR_MBM_RESULTS=DIR build/tests/raptor_tests
///       --run_test=test_MotionBenchmarkCheck/every_csv_of_a_results_folder (one line)
/// Skipped unless RAPTOR_MBM_RESULTS is set (420 plans take minutes). The limits are the
/// program's: the benchmark URDF's position and velocity limits, Franka's accelerations, the
/// published-parameter Panda's torques.
BOOST_AUTO_TEST_CASE(every_csv_of_a_results_folder,
                     *boost::unit_test::precondition([](boost::unit_test::test_unit_id) {
                         return std::getenv("RAPTOR_MBM_RESULTS") != nullptr;
                     })) {
    namespace fs = std::filesystem;
    const fs::path results = std::getenv("RAPTOR_MBM_RESULTS");
    const std::string dynamics_urdf = std::string(RAPTOR_ROBOTS_DIR) + "/franka-panda/panda.urdf";
    MotionPlannerFiles files;
    files.robot = kPanda + "panda_spherized.urdf";
    files.srdf = kPanda + "panda.srdf";
    files.dynamics = dynamics_urdf;
    files.acceleration_limits.resize(7);
    files.acceleration_limits << 15, 7.5, 10, 12.5, 15, 20, 20;
    const MotionPlannerSetup setup = make_motion_planner(files, MotionPlannerSettings());
    const Model& model = *setup.planner->model;
    const Srdf srdf = read_srdf(files.srdf);
    MeshRobot robot;
    KDL::Tree dynamics_tree;
    BOOST_REQUIRE(kdl_parser::treeFromFile(dynamics_urdf, dynamics_tree));
    KDL::TreeIdSolver_RNE kdl_rnea(dynamics_tree, KDL::Vector(0, 0, -9.81));
    std::vector<fs::path> csvs;
    for (const auto& entry : fs::recursive_directory_iterator(results)) {
        if (entry.path().extension() == ".csv") {
            csvs.push_back(entry.path());
        }
    }
    std::sort(csvs.begin(), csvs.end());
    BOOST_REQUIRE_MESSAGE(!csvs.empty(), "no CSV in " << results);
    int contacts = 0;
    double worst_torque = 0.0;
    for (const fs::path& csv : csvs) {
        const std::string family = csv.parent_path().filename().string();
        const std::string id = csv.stem().string();
        const std::string folder = kProblems + "/" + family + "/";
        const PlanningScene scene = read_planning_scene(folder + "scene" + id + ".yaml");
        const PlanningQuery query =
            resolve_request(read_motion_plan_request(folder + "request" + id + ".yaml"), model,
                            scene.robot_state, false);
        const Verdict verdict =
            check_csv(robot, dynamics_tree, kdl_rnea, model, setup.planner->limits, srdf, scene,
                      query.joint_order, query.dofs, csv.string());
        BOOST_TEST(verdict.rows >= 1000);
        if (verdict.first.found) {
            contacts++;
            BOOST_TEST_MESSAGE(family << "/" << id << ": the meshes collide: " << verdict.first.what
                                      << ", up to " << 1000 * verdict.first.depth << " mm deep");
        }
        worst_torque = std::max(worst_torque, verdict.worst_torque);
    }
    BOOST_TEST_MESSAGE(csvs.size() << " trajectories checked, " << contacts
                                   << " with a mesh contact; largest torque " << 100 * worst_torque
                                   << " % of a limit");
    BOOST_TEST(contacts == 0);
    BOOST_TEST(worst_torque <= 1.0);
}

BOOST_AUTO_TEST_SUITE_END()
