#include "MotionPlanner.h"

#include <boost/test/unit_test.hpp>

#include <array>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>

#include "CollisionGeometry.h"
#include "DynamicsFixtures.h"
#include "JointTransforms.h"
#include "MeshCover.h"
#include "MeshFiles.h"
#include "MinimizePathLength.h"
#include "Plain.h"
#include "RaptorError.h"
#include "SphereCollisionChecker.h"
#include "Srdf.h"
#include "TrajectoryChecks.h"
#include "TriangleDistance.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_MotionPlanner)

using namespace RAPTOR;

namespace {

const std::string kPanda = std::string(RAPTOR_MBM_DIR) + "/panda/";
const std::string kProblems = RAPTOR_MBM_PROBLEMS;

/// A MotionBenchMaker Panda file (its massless frame links need the lenient inertia check).
Model benchmark_panda(const std::string& file) {
    ModelOptions options;
    options.accept_inconsistent_inertia = true;
    options.print_warnings = false;
    return Model::from_urdf(kPanda + file, options);
}

std::shared_ptr<const Model> spherized_panda() {
    return std::make_shared<const Model>(benchmark_panda("panda_spherized.urdf"));
}

std::vector<CollisionSphere> panda_spheres(const Model& model) {
    SphereCoverSettings settings;
    settings.print_warnings = false;
    return collision_spheres_from_urdf(model, settings).spheres;
}

/// The benchmark's Panda with our published-parameter dynamics and Franka's acceleration
/// limits, as raptor_motion_benchmark sets it up.
MotionPlanner benchmark_planner(MotionPlannerSettings settings = MotionPlannerSettings()) {
    auto model = spherized_panda();
    ModelOptions options;
    options.print_warnings = false;
    options.locked_joints = {{"panda_finger_joint1", 0.0}, {"panda_finger_joint2", 0.0}};
    auto dynamics = std::make_shared<const Model>(
        Model::from_urdf(std::string(RAPTOR_ROBOTS_DIR) + "/franka-panda/panda.urdf", options));
    MotionLimits limits = model_limits(*model);
    limits.acceleration.resize(7);
    limits.acceleration << 15, 7.5, 10, 12.5, 15, 20, 20;
    limits.torque = dynamics->effort_limits();
    return MotionPlanner(model, panda_spheres(*model),
                         read_srdf(kPanda + "panda.srdf").disabled_collisions, limits, dynamics,
                         settings);
}

/// Settings without time pressure (the sanitizer build runs 3-5x slower): 120 s per plan, no
/// limit per seed, on `threads` threads.
MotionPlannerSettings unhurried(int threads) {
    MotionPlannerSettings settings;
    settings.threads = threads;
    settings.time_limit = 120.0;
    settings.seed_time_limit = std::numeric_limits<double>::infinity();
    return settings;
}

/// A plan within the limits (velocity and acceleration for every t by the exact extremes, the
/// torques at the samples within torque_fraction) and clear at the check samples.
void expect_within_limits(const MotionPlan& plan, double torque_fraction) {
    BOOST_TEST(plan.velocity_ratio <= 1.0 + 1e-9);
    BOOST_TEST(plan.acceleration_ratio <= 1.0 + 1e-9);
    BOOST_TEST(plan.torque_ratio <= torque_fraction + 1e-9);
    BOOST_TEST(plan.min_clearance >= 0.0);
}

template <class F>
void check_message(F&& call, const std::vector<std::string>& pieces) {
    try {
        call();
        BOOST_ERROR("no exception; expected one naming " << pieces.front());
    } catch (const RaptorError& e) {
        for (const std::string& piece : pieces) {
            BOOST_TEST(std::string(e.what()).find(piece) != std::string::npos,
                       "'" << piece << "' not in: " << e.what());
        }
    }
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_checker_measures_what_collision_avoidance_rows_measure) {
    auto model = spherized_panda();
    const std::vector<CollisionSphere> spheres = panda_spheres(*model);
    BoxObstacle box;
    box.center = Eigen::Vector3d(0.45, 0.1, 0.4);
    box.rotation = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    box.half_sizes = Eigen::Vector3d(0.05, 0.2, 0.1);
    box.name = "box";
    CylinderObstacle cylinder;
    cylinder.center = Eigen::Vector3d(-0.3, 0.4, 0.5);
    cylinder.radius = 0.05;
    cylinder.half_length = 0.3;
    cylinder.name = "can";
    const Obstacles obstacles({box}, {}, {cylinder});
    CollisionSettings settings;
    settings.self_collision = true;
    settings.skip_adjacent_bodies = false;
    settings.allowed = read_srdf(kPanda + "panda.srdf").disabled_collisions;
    SphereCollisionChecker checker(model, spheres, obstacles, settings);
    BOOST_TEST(!checker.obstacle_pairs.empty());
    BOOST_TEST(!checker.self_pairs.empty());

    auto traj = std::make_shared<Plain>(model->nv());
    CollisionAvoidance rows(model, traj, spheres, obstacles, settings);
    BOOST_TEST(rows.m ==
               static_cast<int>(checker.obstacle_pairs.size() + checker.self_pairs.size()));
    std::mt19937 rng(7);
    int clear = 0, blocked = 0;
    for (int trial = 0; trial < 200; trial++) {
        VecX q(model->nv());
        for (int j = 0; j < model->nv(); j++) {
            std::uniform_real_distribution<double> u(model->position_lower()(j),
                                                     model->position_upper()(j));
            q(j) = u(rng);
        }
        rows.compute(q, false);
        const SphereContact contact = checker.closest(q);
        BOOST_TEST(contact.distance == rows.g.minCoeff(), boost::test_tools::tolerance(1e-12));
        // Margins around the clearance, so that is_clear's broad phase (a body's spheres
        // against an obstacle, skipped together) decides on both sides of its bound.
        for (double margin : {-0.02, 0.0, 0.02, 0.05, 0.1, 0.2}) {
            BOOST_TEST(checker.is_clear(q, margin) == (rows.g.minCoeff() >= margin));
            const double at = rows.g.minCoeff() + (trial % 2 ? 1e-9 : -1e-9);
            BOOST_TEST(checker.is_clear(q, at) == (rows.g.minCoeff() >= at));
        }
        (contact.distance >= 0.0 ? clear : blocked)++;
        const std::string text = checker.describe(contact);
        BOOST_TEST(text.find(contact.distance < 0 ? "mm deep" : "mm clear") != std::string::npos);
        BOOST_TEST(text.find(spheres[contact.sphere].frame) == 0);
    }
    BOOST_TEST(clear > 0);
    BOOST_TEST(blocked > 0);
}

BOOST_AUTO_TEST_CASE(mesh_checks_bound_the_meshes_clearance) {
    // The spherized Panda's spheres with the collision meshes' samples (mesh_samples): the
    // checker's clearance is a lower bound of the meshes' (measured by 20 random points on every
    // face, placed by our kinematics) and, where it measured a mesh, within 3 mm of it.
    auto model = spherized_panda();
    const std::vector<CollisionSphere> spheres = panda_spheres(*model);
    const Model mesh_model = benchmark_panda("panda.urdf");
    auto samples = std::make_shared<const MeshSamples>(mesh_samples(spheres, mesh_model));
    BOOST_TEST(samples->covering_radius <= 0.002 / std::sqrt(3.0) * 1.001);
    BOOST_TEST(!samples->report.empty());  // the published spheres leave parts out
    BoxObstacle box;
    box.center = Eigen::Vector3d(0.45, 0.1, 0.4);
    box.rotation = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    box.half_sizes = Eigen::Vector3d(0.05, 0.2, 0.1);
    box.name = "box";
    const Obstacles obstacles({box}, {}, {});
    SphereCollisionChecker checker(model, spheres, obstacles, CollisionSettings());
    checker.use_meshes(samples);
    // Random points on each moving link's mesh, in its body's frame.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<std::pair<int, std::vector<Eigen::Vector3d>>> link_points;
    for (const CollisionShape& shape : mesh_model.collision_shapes()) {
        const Frame& frame = mesh_model.frames()[shape.frame];
        if (frame.body < 0) {
            continue;
        }
        const TriangleMesh mesh(
            read_mesh(resolve_mesh_uri(shape.mesh_uri, mesh_model.source(), {}), shape.size));
        const Frame& ours = model->frames()[model->frame_id(frame.name)];
        std::vector<Eigen::Vector3d> points;
        for (int t = 0; t < mesh.size(); t++) {
            const auto& c = mesh.triangle(t);
            for (int i = 0; i < 20; i++) {
                double a = u(rng), b = u(rng);
                if (a + b > 1.0) {
                    a = 1.0 - a;
                    b = 1.0 - b;
                }
                points.push_back(ours.placement.act(
                    shape.origin.act(c[0] + a * (c[1] - c[0]) + b * (c[2] - c[0]))));
            }
        }
        link_points.emplace_back(ours.body, std::move(points));
    }
    std::vector<Transform> poses;
    int on_mesh = 0;
    for (int trial = 0; trial < 30; trial++) {
        VecX q(model->nv());
        for (int j = 0; j < model->nv(); j++) {
            q(j) = model->position_lower()(j) +
                   u(rng) * (model->position_upper()(j) - model->position_lower()(j));
        }
        compute_body_poses(*model, q, poses);
        double measured = std::numeric_limits<double>::infinity();
        for (const auto& [body, points] : link_points) {
            for (const Eigen::Vector3d& p : points) {
                measured = std::min(measured, obstacles.signed_distance(0, poses[body].act(p)));
            }
        }
        const SphereContact contact = checker.closest(q);
        BOOST_TEST(contact.distance <= measured + 1e-9);
        if (contact.on_mesh) {
            on_mesh++;
            BOOST_TEST(contact.distance >= measured - 0.003);
            BOOST_TEST(checker.describe(contact).find("its mesh") != std::string::npos);
        }
    }
    BOOST_TEST(on_mesh > 0);
}

BOOST_AUTO_TEST_CASE(mesh_self_checks_bound_the_meshes_distance) {
    // Self pairs on the meshes: the checker's clearance of panda_link5 and panda_link7 (not
    // disabled in the SRDF) is a lower bound of their meshes' distance and, where it measured
    // the meshes, that distance (every triangle pair's; also below a sampling of link7's mesh
    // measured against link5's), negative where they touch.
    auto model = spherized_panda();
    const std::vector<CollisionSphere> spheres = panda_spheres(*model);
    const Model mesh_model = benchmark_panda("panda.urdf");
    CollisionSettings settings;
    settings.self_collision = true;
    settings.skip_adjacent_bodies = false;
    std::set<std::string> links;
    for (const CollisionSphere& sphere : spheres) {
        links.insert(sphere.frame);
    }
    for (const std::string& a : links) {
        for (const std::string& b : links) {
            if (a < b && !(a == "panda_link5" && b == "panda_link7")) {
                settings.allowed.allow(a, b);  // only link5 against link7 is checked
            }
        }
    }
    SphereCollisionChecker checker(model, spheres, Obstacles(), settings);
    BOOST_REQUIRE(!checker.self_pairs.empty());
    const auto samples = std::make_shared<const MeshSamples>(mesh_samples(spheres, mesh_model));
    checker.use_meshes(samples, true);
    // With one of their sphere pairs allowed, the two links are measured pair by pair (on the
    // shares' triangles), which the whole meshes' distance can only undercut.
    CollisionSettings one_pair_allowed = settings;
    for (const auto& [a, b] : checker.self_pairs) {
        one_pair_allowed.allowed_spheres.allow(spheres[a].name, spheres[b].name);
        break;
    }
    SphereCollisionChecker pairwise(model, spheres, Obstacles(), one_pair_allowed);
    pairwise.use_meshes(samples, true);
    BOOST_REQUIRE(pairwise.self_pairs.size() + 1 == checker.self_pairs.size());
    std::mt19937 rng(13);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<std::array<Eigen::Vector3d, 3>> link5;  // in its body's frame
    std::vector<std::array<Eigen::Vector3d, 3>> link7_triangles;
    int body5 = -1, body7 = -1;
    for (const CollisionShape& shape : mesh_model.collision_shapes()) {
        const Frame& frame = mesh_model.frames()[shape.frame];
        if (frame.name != "panda_link5" && frame.name != "panda_link7") {
            continue;
        }
        const TriangleMesh mesh(
            read_mesh(resolve_mesh_uri(shape.mesh_uri, mesh_model.source(), {}), shape.size));
        const Frame& ours = model->frames()[model->frame_id(frame.name)];
        (frame.name == "panda_link5" ? body5 : body7) = ours.body;
        for (int t = 0; t < mesh.size(); t++) {
            const auto& c = mesh.triangle(t);
            auto place = [&](const Eigen::Vector3d& p) {
                return Eigen::Vector3d(ours.placement.act(shape.origin.act(p)));
            };
            if (frame.name == "panda_link5") {
                link5.push_back({place(c[0]), place(c[1]), place(c[2])});
                continue;
            }
            link7_triangles.push_back({place(c[0]), place(c[1]), place(c[2])});
        }
    }
    BOOST_REQUIRE(body5 >= 0 && body7 >= 0);
    const TriangleMesh mesh5(link5);
    double h7 = 0.0;
    const std::vector<Eigen::Vector3d> link7 =
        TriangleMesh(link7_triangles).surface_samples(0.002, &h7, nullptr);
    std::vector<Transform> poses;
    int on_mesh = 0;
    for (int trial = 0; trial < 4; trial++) {
        VecX q = VecX::Zero(model->nv());
        q(3) = -1.5;
        q(5) = 0.2 + 3.2 * u(rng);  // joint 6 folds link7 back towards link5
        q(4) = -1.0 + 2.0 * u(rng);
        if (trial == 0) {
            // Where a plan checked on the spheres alone had link5's mesh touch link7's (FCL;
            // box_panda 0051 at t = 3.04 s).
            q << -1.433830066, 1.52250863, 0.4887773459, -0.6609699992, -2.610201441, 0.5997929894,
                1.986776598;
        }
        compute_body_poses(*model, q, poses);
        // link7's points in link5's body frame, and their exact distance to its mesh.
        const Transform to5 = poses[body5].inverse() * poses[body7];
        double measured = std::numeric_limits<double>::infinity();
        for (const Eigen::Vector3d& p : link7) {
            measured = std::min(measured, mesh5.distance(to5.act(p)));
        }
        // The meshes' exact distance: every triangle pair.
        double exact = std::numeric_limits<double>::infinity();
        for (const auto& t7 : link7_triangles) {
            const Triangle placed = {to5.act(t7[0]), to5.act(t7[1]), to5.act(t7[2])};
            for (const auto& t5 : link5) {
                exact = std::min(exact, triangle_distance(t5, placed));
            }
        }
        BOOST_TEST(exact <= measured + 1e-12);
        const SphereContact contact = checker.closest(q);
        BOOST_TEST(contact.distance <= exact + 1e-9);
        // Named by a sphere of each link.
        BOOST_TEST_REQUIRE(contact.sphere >= 0);
        BOOST_TEST_REQUIRE(contact.other >= 0);
        const std::set<std::string> named = {spheres[contact.sphere].frame,
                                             spheres[contact.other].frame};
        BOOST_TEST((named == std::set<std::string>{"panda_link5", "panda_link7"}));
        const SphereContact by_pairs = pairwise.closest(q);
        if (contact.on_mesh && by_pairs.on_mesh) {
            BOOST_TEST(contact.distance <= by_pairs.distance + 1e-12);
        }
        if (contact.on_mesh) {
            // The triangles' distance, or a contact of kMeshCrossing where they touch or cross.
            on_mesh++;
            BOOST_TEST(contact.distance == (exact > 0.0 ? exact : -kMeshCrossing),
                       boost::test_tools::tolerance(1e-9));
        }
        if (trial == 0) {
            BOOST_TEST(contact.on_mesh);
            BOOST_TEST(exact == 0.0);
            BOOST_TEST(contact.distance < 0.0, checker.describe(contact));  // a contact
        }
    }
    BOOST_TEST(on_mesh > 0);
}

BOOST_AUTO_TEST_CASE(the_planner_checks_the_base_against_the_arm) {
    // make_motion_planner keeps the fixed base's spheres (SphereCoverSettings::include_base) and
    // samples its mesh: where a plan without them had panda_leftfinger's mesh cross panda_link0's
    // (FCL; bookshelf_thin 0028 at t = 5.317 s), the check on the meshes finds the contact.
    MotionPlannerFiles files;
    files.robot = kPanda + "panda_spherized.urdf";
    files.srdf = kPanda + "panda.srdf";
    files.meshes = kPanda + "panda.urdf";
    const MotionPlannerSetup setup = make_motion_planner(files, MotionPlannerSettings());
    const MotionPlanner& planner = *setup.planner;
    int base = -1;
    for (size_t k = 0; k < planner.spheres.size(); k++) {
        if (planner.spheres[k].frame == "panda_link0") {
            base = static_cast<int>(k);
        }
    }
    BOOST_REQUIRE(base >= 0);
    BOOST_TEST(!planner.meshes->triangles[base].empty());
    CollisionSettings settings;
    settings.self_collision = true;
    settings.allowed = planner.robot_allowed;
    SphereCollisionChecker checker(planner.model, planner.spheres, Obstacles(), settings);
    checker.use_meshes(planner.meshes, true);
    VecX q(7);
    q << 2.216375693, -1.496573502, 2.127529958, -2.741842091, 1.591722024, 1.725722242,
        1.152391757;
    const SphereContact contact = checker.closest(q);
    BOOST_TEST(contact.distance < 0.0, checker.describe(contact));
    BOOST_TEST(contact.on_mesh);
    const std::set<std::string> links = {planner.spheres[contact.sphere].frame,
                                         planner.spheres[contact.other].frame};
    BOOST_TEST((links == std::set<std::string>{"panda_link0", "panda_leftfinger"}),
               checker.describe(contact));

    // A floor 0.05 mm into the base's mesh, with no self contact: closest() names the floor. (A
    // self pair must not report a crossing of kMeshCrossing just because the cutoff it gets, the
    // least so far, is negative.)
    const VecX ready = (VecX(7) << 0, -0.785, 0, -2.356, 0, 1.571, 0.785).finished();
    BOOST_REQUIRE(checker.closest(ready).distance > 0.0);
    double lowest = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& p : planner.meshes->points[base]) {
        const Frame& frame = planner.model->frames()[planner.model->frame_id("panda_link0")];
        lowest = std::min(lowest, frame.placement.act(p)(2));
    }
    BoxObstacle floor;
    const double top = lowest - planner.meshes->covering_radius + 5e-5;
    floor.center = Eigen::Vector3d(0.0, 0.0, top - 0.5);
    floor.half_sizes = Eigen::Vector3d(2.0, 2.0, 0.5);
    SphereCollisionChecker on_floor(planner.model, planner.spheres, Obstacles({floor}, {}, {}),
                                    settings);
    on_floor.use_meshes(planner.meshes, true);
    const SphereContact touch = on_floor.closest(ready);
    BOOST_TEST(touch.obstacle == 0, on_floor.describe(touch));
    BOOST_TEST(touch.distance == -5e-5, boost::test_tools::tolerance(1e-6));
}

BOOST_AUTO_TEST_CASE(clearance_change_bounds_hold_along_joint_space_segments) {
    // Every sphere centre (and every point of a mesh share) moves at most the bound along the
    // segment from qa to qb, and a self pair's offset changes at most by it: on the spherized
    // Panda with its meshes, on random chains (revolute, continuous, prismatic, fixed joints)
    // and on a mimic tree; small and large steps.
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    BoxObstacle box;
    box.center = Eigen::Vector3d(0.4, 0.0, 0.3);
    box.half_sizes = Eigen::Vector3d(2.0, 2.0, 2.0);  // every sphere reaches it
    struct Case {
        std::shared_ptr<const Model> model;
        std::vector<CollisionSphere> spheres;
        std::shared_ptr<const MeshSamples> meshes;
    };
    std::vector<Case> cases;
    {
        auto panda = spherized_panda();
        const std::vector<CollisionSphere> spheres = panda_spheres(*panda);
        cases.push_back({panda, spheres,
                         std::make_shared<const MeshSamples>(
                             mesh_samples(spheres, benchmark_panda("panda.urdf")))});
    }
    for (unsigned seed : {41u, 42u, 0u}) {
        auto chain = seed == 0 ? test::mimic_tree(3)
                               : test::load(test::write_urdf("bound_chain_" + std::to_string(seed),
                                                             test::random_chain_urdf(seed, 7)));
        std::vector<CollisionSphere> chain_spheres;
        for (const auto& frame : chain->frames()) {
            CollisionSphere sphere;
            sphere.frame = frame.name;
            sphere.name = frame.name + "_ball";
            sphere.center = test::random_vector(3, seed + chain_spheres.size(), -0.3, 0.3);
            sphere.radius = 0.02;
            chain_spheres.push_back(sphere);
        }
        cases.push_back({chain, chain_spheres, nullptr});
    }
    int steps = 0;
    double worst_ratio = 0.0;
    for (const Case& c : cases) {
        const Model& model = *c.model;
        CollisionSettings settings;
        settings.self_collision = true;
        settings.skip_adjacent_bodies = false;
        SphereCollisionChecker checker(c.model, c.spheres, Obstacles({box}), settings);
        if (c.meshes) {
            checker.use_meshes(c.meshes);
        }
        BOOST_REQUIRE(!checker.obstacle_pairs.empty());
        std::vector<int> body;
        std::vector<Eigen::Vector3d> local;
        for (const CollisionSphere& sphere : c.spheres) {
            const Frame& frame = model.frames()[model.frame_id(sphere.frame)];
            body.push_back(frame.body);
            local.push_back(frame.placement.act(sphere.center));
        }
        auto random_q = [&]() {
            VecX q(model.nv());
            for (int j = 0; j < model.nv(); j++) {
                const double lo = std::max(model.position_lower()(j), -3.0);
                const double hi = std::min(model.position_upper()(j), 3.0);
                q(j) = lo + u(rng) * (hi - lo);
            }
            return q;
        };
        std::vector<Transform> pa, pt;
        auto place = [&](const std::vector<Transform>& poses, int s, const Eigen::Vector3d& p) {
            return body[s] < 0 ? p : Eigen::Vector3d(poses[body[s]].act(p));
        };
        for (int trial = 0; trial < 40; trial++) {
            const VecX qa = random_q();
            const double step = trial % 4 == 0 ? 1.0 : trial % 4 == 1 ? 0.1 : 0.01;
            const VecX qb = qa + step * (random_q() - qa);  // inside the limits (convex)
            const double bound = checker.clearance_change_bound(qa, qb);
            BOOST_REQUIRE(std::isfinite(bound));
            compute_body_poses(model, qa, pa);
            double moved = 0.0;
            for (int i = 1; i <= 8; i++) {
                compute_body_poses(model, qa + (i / 8.0) * (qb - qa), pt);
                for (size_t s = 0; s < c.spheres.size(); s++) {
                    moved =
                        std::max(moved, (place(pt, s, local[s]) - place(pa, s, local[s])).norm());
                    if (c.meshes) {
                        const Frame& frame = model.frames()[model.frame_id(c.spheres[s].frame)];
                        for (const Eigen::Vector3d& p : c.meshes->points[s]) {
                            const Eigen::Vector3d x = frame.placement.act(p);
                            moved = std::max(moved, (place(pt, s, x) - place(pa, s, x)).norm());
                        }
                    }
                }
                for (const auto& [a, b] : checker.self_pairs) {
                    const double before = (place(pa, a, local[a]) - place(pa, b, local[b])).norm();
                    const double after = (place(pt, a, local[a]) - place(pt, b, local[b])).norm();
                    moved = std::max(moved, std::abs(after - before));
                }
            }
            BOOST_TEST(moved <= bound * (1.0 + 1e-12) + 1e-15);
            if (c.meshes) {  // on the Panda, a bound, not a blanket
                BOOST_TEST(bound <= 12.0 * moved);
                worst_ratio = std::max(worst_ratio, bound / moved);
            }
            steps++;
        }
        BOOST_CHECK_THROW(checker.clearance_change_bound(VecX::Zero(model.nv() + 1), random_q()),
                          RaptorError);
    }
    BOOST_TEST(steps == 160);
    BOOST_TEST_MESSAGE("clearance_change_bound / largest motion on the Panda: at most "
                       << worst_ratio);
}

BOOST_AUTO_TEST_CASE(sample_checks_find_what_measuring_every_sample_finds) {
    // Paths through and past a shelf and a post on the Panda: check_samples gives the failing
    // samples of calling closest() on every one, measuring fewer on clear paths. On the
    // spheres its closest pair is the least of every sample's where that is below the
    // resolution; with the meshes, closest() is a bound that may jump where a grown sphere
    // clears an obstacle, so only the failing samples must agree.
    auto model = spherized_panda();
    const std::vector<CollisionSphere> spheres = panda_spheres(*model);
    auto meshes =
        std::make_shared<const MeshSamples>(mesh_samples(spheres, benchmark_panda("panda.urdf")));
    BoxObstacle shelf;
    shelf.center = Eigen::Vector3d(0.55, 0.0, 0.45);
    shelf.half_sizes = Eigen::Vector3d(0.15, 0.4, 0.02);
    CylinderObstacle post;
    post.center = Eigen::Vector3d(0.0, 0.55, 0.4);
    post.radius = 0.05;
    post.half_length = 0.4;
    CollisionSettings settings;
    settings.self_collision = true;
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (const int mode : {0, 1, 2}) {  // spheres, meshes, meshes with self pairs on them
        const bool on_meshes = mode > 0;
        SphereCollisionChecker checker(model, spheres, Obstacles({shelf}, {}, {post}), settings);
        if (on_meshes) {
            checker.use_meshes(meshes, mode == 2);
        }
        int clear_paths = 0, failing_paths = 0, measured = 0;
        for (int trial = 0; trial < 24; trial++) {
            VecX qa(model->nv()), qb(model->nv());
            for (int j = 0; j < model->nv(); j++) {
                const double lo = model->position_lower()(j), hi = model->position_upper()(j);
                qa(j) = lo + u(rng) * (hi - lo);
                qb(j) = qa(j) + (trial % 2 ? 0.3 : 1.0) * (lo + u(rng) * (hi - lo) - qa(j));
            }
            std::vector<VecX> qs;
            for (int i = 0; i < 1000; i++) {
                qs.push_back(qa + (i / 999.0) * (qb - qa));
            }
            std::vector<int> failing;
            double least = std::numeric_limits<double>::infinity();
            for (int i = 0; i < 1000; i++) {
                const SphereContact c = checker.closest(qs[i]);
                least = std::min(least, c.distance);
                if (c.distance < 0.0) {
                    failing.push_back(i);
                }
            }
            const SampleCheck check = checker.check_samples(qs);
            BOOST_TEST(check.failing == failing, boost::test_tools::per_element());
            BOOST_TEST(check.failing_contacts.size() == failing.size());
            BOOST_TEST(!check.stopped);
            if (trial < 2) {
                // A stop request read false changes nothing; set, nothing is measured.
                std::atomic<bool> stop{false};
                const SampleCheck same = checker.check_samples(qs, &stop);
                BOOST_TEST(same.failing == check.failing, boost::test_tools::per_element());
                BOOST_TEST(same.measured == check.measured);
                BOOST_TEST(same.closest.distance == check.closest.distance);
                BOOST_TEST(!same.stopped);
                stop = true;
                const SampleCheck stopped = checker.check_samples(qs, &stop);
                BOOST_TEST(stopped.stopped);
                BOOST_TEST(stopped.measured == 0);
                BOOST_TEST(stopped.failing.empty());
            }
            if (!on_meshes) {
                // Exact below the resolution; above it, a measure, and every sample clears by
                // the resolution.
                if (least < checker.check_resolution) {
                    BOOST_TEST(check.closest.distance == least);
                } else {
                    BOOST_TEST(check.closest.distance >= least);
                }
            }
            if (!failing.empty()) {
                failing_paths++;
            } else {
                clear_paths++;
                measured += check.measured;
            }
        }
        BOOST_TEST_MESSAGE((mode == 2   ? "meshes with self pairs"
                            : on_meshes ? "meshes"
                                        : "spheres")
                           << ", clear paths: " << measured << " of " << 1000 * clear_paths
                           << " samples measured");
        BOOST_TEST(clear_paths > 2);
        BOOST_TEST(failing_paths > 2);
        BOOST_TEST(measured < 1000 * clear_paths);  // clear paths skip samples
    }
}

namespace {

/// A thin shelf in front of the Panda.
BoxObstacle shelf() {
    BoxObstacle box;
    box.center = Eigen::Vector3d(0.5, 0.0, 0.3);
    box.half_sizes = Eigen::Vector3d(0.1, 0.3, 0.02);
    box.name = "shelf";
    return box;
}

/// `count` configurations within +-spread of the middle of the joint ranges (fixed seed).
std::vector<VecX> around_the_middle(const Model& model, int count, double spread, unsigned seed) {
    std::vector<VecX> qs;
    std::mt19937 rng(seed);
    for (int k = 0; k < count; k++) {
        VecX q = 0.5 * (model.position_lower() + model.position_upper());
        q += spread * VecX::NullaryExpr(model.nv(), [&]() {
                 return std::uniform_real_distribution<double>(-1, 1)(rng);
             });
        qs.push_back(q);
    }
    return qs;
}

/// The spherized Panda before the shelf, checked with self pairs.
struct ShelfScene {
    std::shared_ptr<const Model> model = spherized_panda();
    std::vector<CollisionSphere> spheres = panda_spheres(*model);
    BoxObstacle box = shelf();
    CollisionSettings settings = [] {
        CollisionSettings with_self;
        with_self.self_collision = true;
        return with_self;
    }();
    SphereCollisionChecker checker{model, spheres, Obstacles({box}), settings};
};

}  // namespace

BOOST_AUTO_TEST_CASE(far_pairs_leave_out_exactly_the_pairs_that_stay_far) {
    ShelfScene scene;
    auto& [model, spheres, box, settings, checker] = scene;
    const std::vector<VecX> qs = around_the_middle(*model, 5, 0.3, 3);
    const double distance = 0.05;
    const AllowedCollisions far = checker.far_pairs(qs, distance);
    // A checker without the far pairs sees the same closest pair wherever it is within the
    // distance, and nothing nearer than the distance among the pairs it left out.
    CollisionSettings near_only = settings;
    near_only.allowed_spheres = far;
    SphereCollisionChecker pruned(model, spheres, Obstacles({box}), near_only);
    BOOST_TEST(pruned.obstacle_pairs.size() + pruned.self_pairs.size() <
               checker.obstacle_pairs.size() + checker.self_pairs.size());
    for (const VecX& q : qs) {
        const SphereContact full = checker.closest(q);
        if (full.distance <= distance) {
            BOOST_TEST(pruned.closest(q).distance == full.distance);
        }
    }
    // Every left-out pair is farther than the distance at every configuration.
    CollisionSettings only_far = settings;
    SphereCollisionChecker all(model, spheres, Obstacles({box}), only_far);
    for (const auto& [s, o] : all.obstacle_pairs) {
        if (far.allowed(spheres[s].name, "shelf")) {
            for (const VecX& q : qs) {
                CollisionSettings one;
                SphereCollisionChecker single(model, {spheres[s]}, Obstacles({box}), one);
                BOOST_TEST(single.closest(q).distance > distance);
            }
        }
    }
}

BOOST_AUTO_TEST_CASE(near_configurations_list_where_each_pair_comes_near) {
    // Each pair's list holds exactly the configurations at which its own clearance is within
    // the distance; far_pairs are the pairs with an empty list.
    ShelfScene scene;
    auto& [model, spheres, box, settings, checker] = scene;
    const std::vector<VecX> qs = around_the_middle(*model, 6, 0.6, 5);
    const double distance = 0.05;
    const auto near = checker.near_configurations(qs, distance);
    BOOST_TEST_REQUIRE(near.size() == checker.obstacle_pairs.size() + checker.self_pairs.size());
    const AllowedCollisions far = checker.far_pairs(qs, distance);
    int listed = 0, unlisted = 0;
    for (size_t k = 0; k < near.size(); k++) {
        const bool self = k >= checker.obstacle_pairs.size();
        const auto [a, b] = self ? checker.self_pairs[k - checker.obstacle_pairs.size()]
                                 : checker.obstacle_pairs[k];
        CollisionSettings one;
        SphereCollisionChecker single(model, {spheres[a]}, Obstacles({box}), one);
        for (int c = 0; c < static_cast<int>(qs.size()); c++) {
            const double clearance =
                self ? checker.self_pair_clearance(qs[c], a, b) : single.closest(qs[c]).distance;
            const bool in = std::find(near[k].begin(), near[k].end(), c) != near[k].end();
            BOOST_TEST(in == (clearance <= distance), "pair " << k << " configuration " << c);
            listed += in;
            unlisted += !in;
        }
        BOOST_TEST(std::is_sorted(near[k].begin(), near[k].end()));
        const std::string other = self ? spheres[b].name : std::string("shelf");
        BOOST_TEST(far.allowed(spheres[a].name, other) == near[k].empty());
    }
    BOOST_TEST(listed > 0);
    BOOST_TEST(unlisted > 0);
}

BOOST_AUTO_TEST_CASE(sampled_paths_go_around_a_wall) {
    // A point in the unit cube; a wall x in [0.45, 0.55], y < 0.8 (any z) between start and
    // goal.
    auto valid = [](const VecX& q) { return !(q(0) > 0.45 && q(0) < 0.55 && q(1) < 0.8); };
    const VecX lower = VecX::Zero(3), upper = VecX::Ones(3);
    const VecX start = (VecX(3) << 0.1, 0.1, 0.5).finished();
    const VecX goal = (VecX(3) << 0.9, 0.1, 0.5).finished();
    SeedPathSettings settings;
    settings.check_step = 0.005;
    settings.range = 0.2;
    for (const std::string planner :
         {"RRTConnect", "RRT", "BiTRRT", "PRM", "EST", "SBL", "KPIECE1", "BKPIECE1", "LBKPIECE1"}) {
        settings.planner = planner;
        const SeedPath path = plan_joint_space_path(valid, lower, upper, start, goal, settings);
        BOOST_TEST_REQUIRE(path.found, planner << ": " << path.status);
        BOOST_TEST(path.waypoints.front().isApprox(start));
        BOOST_TEST(path.waypoints.back().isApprox(goal));
        BOOST_TEST(path.states_checked > 0);
        bool over_the_wall = false;
        for (size_t k = 1; k < path.waypoints.size(); k++) {
            const VecX& a = path.waypoints[k - 1];
            const VecX& b = path.waypoints[k];
            for (int i = 0; i <= 200; i++) {
                const VecX q = a + (b - a) * (i / 200.0);
                // OMPL checks motions every check_step: a segment may clip a corner by less.
                const double s = settings.check_step;
                const bool deep_in_wall = q(0) > 0.45 + s && q(0) < 0.55 - s && q(1) < 0.8 - s;
                BOOST_TEST_REQUIRE(!deep_in_wall,
                                   planner << ": " << q.transpose() << " is in the wall");
                over_the_wall = over_the_wall || q(1) >= 0.8;
            }
        }
        BOOST_TEST(over_the_wall);
        BOOST_TEST(joint_path_length(path.waypoints) > 1.4);  // up over the wall and down
    }
    // The same seed, the same path (RRTConnect stops at its first solution).
    settings.planner = "RRTConnect";
    settings.seed = 5;
    const SeedPath a = plan_joint_space_path(valid, lower, upper, start, goal, settings);
    const SeedPath b = plan_joint_space_path(valid, lower, upper, start, goal, settings);
    BOOST_TEST_REQUIRE(a.waypoints.size() == b.waypoints.size());
    for (size_t k = 0; k < a.waypoints.size(); k++) {
        BOOST_TEST(a.waypoints[k].isApprox(b.waypoints[k]));
    }
    // Points along a path by arc length.
    const std::vector<VecX> L = {VecX::Zero(2), (VecX(2) << 1, 0).finished(),
                                 (VecX(2) << 1, 1).finished()};
    BOOST_TEST(joint_path_length(L) == 2.0);
    BOOST_TEST(joint_path_point(L, 0.25).isApprox((VecX(2) << 0.5, 0).finished()));
    BOOST_TEST(joint_path_point(L, 0.75).isApprox((VecX(2) << 1, 0.5).finished()));
    BOOST_TEST(joint_path_point(L, 1.0).isApprox(L.back()));

    settings.planner = "Dijkstra";
    check_message([&] { plan_joint_space_path(valid, lower, upper, start, goal, settings); },
                  {"unknown planner 'Dijkstra'", "RRTConnect"});
    settings.planner = "RRTConnect";
    check_message(
        [&] { plan_joint_space_path(valid, lower, VecX::Ones(2), start, goal, settings); },
        {"dims 3, 2, 3, 3"});
    // In one or two dimensions OMPL 1.5.2 (Debian 12) aborts inside the projection that these
    // planners use: refused instead.
    settings.planner = "KPIECE1";
    const VecX flat = VecX::Zero(2), one = VecX::Ones(2);
    check_message([&] { plan_joint_space_path(valid, flat, one, flat, one, settings); },
                  {"KPIECE1", "3 or more"});
}

BOOST_AUTO_TEST_CASE(a_stop_request_stops_ipopt) {
    auto traj = std::make_shared<BSplineCurves>(1.0, 10, 2, Uniform, 3, 6);
    Ipopt::SmartPtr<Optimizer> problem = new Optimizer();
    problem->traj = traj;
    problem->add_cost(std::make_shared<MinimizePathLength>(traj));
    problem->initial_guess = VecX::Random(traj->varLength);
    std::atomic<bool> stop{true};
    problem->stop_request = &stop;
    SolverSettings quiet;
    quiet.quiet = true;
    BOOST_TEST(problem->solve(quiet) == Ipopt::User_Requested_Stop);
    BOOST_TEST(problem->repair_rounds == 0);
    stop = false;
    BOOST_TEST(problem->solve(quiet) == Ipopt::Solve_Succeeded);
}

BOOST_AUTO_TEST_CASE(benchmark_problems_are_planned_at_rest_within_every_limit) {
    MotionPlannerSettings settings;
    settings.threads = 2;
    settings.time_limit = 120.0;  // no time pressure (the sanitizer build runs 3-5x slower)
    const MotionPlanner planner = benchmark_planner(settings);
    for (const std::string problem : {"box_panda/scene0001", "table_pick_panda/scene0003"}) {
        const std::string request_path = kProblems + "/" + problem.substr(0, problem.find('/')) +
                                         "/request" + problem.substr(problem.size() - 4) + ".yaml";
        const PlanningScene scene = read_planning_scene(kProblems + "/" + problem + ".yaml");
        const MotionPlanRequest request = read_motion_plan_request(request_path);
        const MotionPlan plan = planner.plan(scene, request);
        BOOST_TEST_REQUIRE(plan.success, problem << ": " << plan.failure);
        BOOST_TEST(plan.seeds_tried >= 1);
        BOOST_TEST(!plan.seed.empty());
        BOOST_TEST(plan.duration > 0.3);
        expect_within_limits(plan, settings.torque_fraction);
        BOOST_TEST(plan.path_length >= (plan.q_goal - plan.q_start).norm() - 1e-9);
        BOOST_TEST(plan.max_jerk > 0.0);
        // Dense samples (not the planner's own grid): at rest at both ends, inside every limit.
        const std::shared_ptr<BSplineCurves> traj = plan.trajectory(3001);
        traj->compute(plan.z, false);
        BOOST_TEST((traj->q(0) - plan.q_start).norm() < 1e-12);
        BOOST_TEST((traj->q(traj->N - 1) - plan.q_goal).norm() < 1e-12);
        for (int i : {0, traj->N - 1}) {
            BOOST_TEST(traj->q_d(i).norm() < 1e-9);
            BOOST_TEST(traj->q_dd(i).norm() < 1e-9);
        }
        const std::vector<VecX> tau = planner.torques(*traj, plan.z);
        BOOST_TEST_REQUIRE(static_cast<int>(tau.size()) == traj->N);
        // At given times on a curve with a two-point grid: the same torques.
        const BSplineCurves ends(make_time_grid(plan.duration, 2, Uniform), traj->Nact, plan.degree,
                                 plan.control_points);
        const std::vector<VecX> at_times = planner.torques(ends, traj->tspan, plan.z);
        BOOST_TEST_REQUIRE(at_times.size() == tau.size());
        for (size_t i = 0; i < tau.size(); i++) {
            BOOST_TEST_REQUIRE((at_times[i] - tau[i]).norm() <= 1e-12 * (1.0 + tau[i].norm()));
        }
        // The plan's path length: the joint-space polyline through its 1000 check samples.
        const std::shared_ptr<BSplineCurves> checked = plan.trajectory(1000);
        checked->compute(plan.z, false);
        double length = 0.0;
        for (int i = 1; i < checked->N; i++) {
            length += (checked->q(i) - checked->q(i - 1)).norm();
        }
        BOOST_TEST(std::abs(plan.path_length - length) <= 1e-9 * length);
        CollisionSettings check;
        check.self_collision = true;
        check.skip_adjacent_bodies = false;
        check.allowed = planner.robot_allowed;
        check.allowed.merge(scene.allowed);
        SphereCollisionChecker checker(planner.model, planner.spheres, scene.obstacles, check);
        for (int i = 0; i < traj->N; i++) {
            BOOST_TEST_REQUIRE(((traj->q(i) - planner.limits.q_lower).minCoeff() >= -1e-12 &&
                                (planner.limits.q_upper - traj->q(i)).minCoeff() >= -1e-12));
            BOOST_TEST_REQUIRE((traj->q_d(i).cwiseAbs() - planner.limits.velocity).maxCoeff() <=
                               1e-9);
            BOOST_TEST_REQUIRE(
                (traj->q_dd(i).cwiseAbs() - planner.limits.acceleration).maxCoeff() <= 1e-9);
            BOOST_TEST_REQUIRE((tau[i].cwiseAbs() - planner.limits.torque).maxCoeff() <= 0.0);
            BOOST_TEST_REQUIRE(checker.closest(traj->q(i)).distance >= -1e-9,
                               problem << " at t = " << traj->tspan(i) << ": "
                                       << checker.describe(checker.closest(traj->q(i))));
        }
        // The CSV: the examples' layout, 1000 rows, the request's joint order.
        const std::string csv = std::string(RAPTOR_TEST_OUTPUT_DIR) + "/motion_plan.csv";
        planner.write_csv(plan, csv, 1000);
        std::ifstream in(csv);
        std::string header, line;
        std::getline(in, header);
        BOOST_TEST(header.rfind("t,q1,q2,q3,q4,q5,q6,q7,q_d1,", 0) == 0);
        BOOST_TEST(header.find(",tau7") == header.size() - 5);
        int rows = 0;
        std::string first;
        while (std::getline(in, line)) {
            first = rows == 0 ? line : first;
            rows++;
        }
        BOOST_TEST(rows == 1000);
        BOOST_TEST(first.rfind("0,", 0) == 0);
        BOOST_TEST(std::stod(first.substr(2)) == plan.q_start(plan.dofs[0]),
                   boost::test_tools::tolerance(1e-9));
        BOOST_TEST(plan.joint_order.size() == 7u);
        BOOST_TEST(plan.joint_order.front() == request.joint_goals.front().joint);
    }
}

BOOST_AUTO_TEST_CASE(the_minimum_time_stage_goes_on_to_its_minimum) {
    // table_pick 0003 on the spheres, one thread: with the cost T alone, Ipopt's tol stopped the
    // stage a few iterations from its start (its complementarity measure met by tiny
    // multipliers of many limit rows far from their bounds); weighted by duration_cost_weight
    // it goes on (measured: 2.15 s alone, 1.41 s weighted; in free space both reach 1.35 s;
    // with duration_proximity_weight's cost, the default since, 1.92 s and 1.35 s).
    // Both are timed by the exact rule, so both stay within the limits.
    const PlanningScene scene = read_planning_scene(kProblems + "/table_pick_panda/scene0003.yaml");
    const MotionPlanner probe = benchmark_planner();
    const PlanningQuery query =
        resolve_request(read_motion_plan_request(kProblems + "/table_pick_panda/request0003.yaml"),
                        *probe.model, scene.robot_state, false);
    std::map<double, MotionPlan> plans;
    for (double weight : {1.0, MotionPlannerSettings().duration_cost_weight}) {
        MotionPlannerSettings settings = unhurried(1);
        settings.duration_cost_weight = weight;
        // The path the measure above was made on (with 64 coarse samples, the default since,
        // the path differs and T alone happens to reach the minimum too).
        settings.coarse_check_samples = 125;
        const MotionPlanner planner = benchmark_planner(settings);
        plans[weight] = planner.plan(scene.obstacles, scene.allowed, query.q_start, query.q_goal);
        BOOST_TEST_REQUIRE(plans[weight].success, plans[weight].failure);
        BOOST_TEST(plans[weight].velocity_ratio <= 1.0 + 1e-9);
        BOOST_TEST(plans[weight].acceleration_ratio <= 1.0 + 1e-9);
    }
    const double weighted = plans.rbegin()->second.duration, alone = plans.begin()->second.duration;
    BOOST_TEST_MESSAGE("table_pick 0003: " << alone << " s with T alone, " << weighted
                                           << " s weighted");
    BOOST_TEST(weighted < 0.8 * alone);
    // A sampled seed timed first (time_sampled_paths_first), on two threads so that one runs:
    // within the limits and clear at the samples like any plan.
    MotionPlannerSettings settings = unhurried(2);
    settings.time_sampled_paths_first = true;
    const MotionPlan first = benchmark_planner(settings).plan(scene.obstacles, scene.allowed,
                                                              query.q_start, query.q_goal);
    BOOST_TEST_REQUIRE(first.success, first.failure);
    expect_within_limits(first, settings.torque_fraction);
}

BOOST_AUTO_TEST_CASE(the_minimum_time_stage_stays_near_the_checked_path) {
    // duration_proximity_weight: the stage costs the squared distance of its control points
    // from the path that passed the check. One thread, no seed limit: the path stage gives the
    // same path in every run (minimize_duration = false returns it, timed by the exact rule), so
    // the stage's result can be measured against it. A heavy weight keeps it nearer than none.
    const PlanningScene scene = read_planning_scene(kProblems + "/table_pick_panda/scene0003.yaml");
    const MotionPlanner probe = benchmark_planner();
    const PlanningQuery query =
        resolve_request(read_motion_plan_request(kProblems + "/table_pick_panda/request0003.yaml"),
                        *probe.model, scene.robot_state, false);
    auto plan_with = [&](bool minimize, double weight) {
        MotionPlannerSettings settings = unhurried(1);
        settings.minimize_duration = minimize;
        settings.duration_proximity_weight = weight;
        const MotionPlan plan = benchmark_planner(settings).plan(scene.obstacles, scene.allowed,
                                                                 query.q_start, query.q_goal);
        BOOST_TEST_REQUIRE(plan.success, plan.failure);
        expect_within_limits(plan, settings.torque_fraction);
        return plan;
    };
    const MotionPlan checked = plan_with(false, 0.0);
    const MotionPlan free_stage = plan_with(true, 0.0), held = plan_with(true, 1e4);
    const double free_distance = (free_stage.z - checked.z).norm();
    const double held_distance = (held.z - checked.z).norm();
    BOOST_TEST_MESSAGE("table_pick 0003: control points moved " << free_distance << " without, "
                                                                << held_distance << " with 1e4");
    BOOST_TEST(held_distance < 0.1 * free_distance);
    BOOST_TEST(held.duration < checked.duration);  // still faster than the exact rule's path
    for (double bad : {-1.0, std::numeric_limits<double>::quiet_NaN(),
                       std::numeric_limits<double>::infinity()}) {
        MotionPlannerSettings settings;
        settings.duration_proximity_weight = bad;
        check_message([&] { benchmark_planner(settings); }, {"duration_proximity_weight", ">= 0"});
    }
}

BOOST_AUTO_TEST_CASE(a_slow_timed_sampled_path_also_takes_the_path_stage) {
    // bookshelf_small 0017, sampled seeds only, one thread: the sampled path timed first stays
    // near its detours (measured: 3.07 s); slower than sampled_path_duration_ratio times the
    // floor, it also takes the path optimization, and that faster plan stands (1.29 s). With
    // the ratio at infinity the timed path stands as it is.
    const PlanningScene scene =
        read_planning_scene(kProblems + "/bookshelf_small_panda/scene0017.yaml");
    const MotionPlanner probe = benchmark_planner();
    const PlanningQuery query = resolve_request(
        read_motion_plan_request(kProblems + "/bookshelf_small_panda/request0017.yaml"),
        *probe.model, scene.robot_state, false);
    std::map<double, MotionPlan> plans;
    for (double ratio : {std::numeric_limits<double>::infinity(),
                         MotionPlannerSettings().sampled_path_duration_ratio}) {
        MotionPlannerSettings settings = unhurried(1);
        settings.straight_line_seed = false;
        settings.sampled_path_duration_ratio = ratio;
        MotionPlan& plan = plans[ratio] = benchmark_planner(settings).plan(
            scene.obstacles, scene.allowed, query.q_start, query.q_goal);
        BOOST_TEST_REQUIRE(plan.success, plan.failure);
        BOOST_TEST(plan.seed == "RRTConnect #1");
        expect_within_limits(plan, settings.torque_fraction);
    }
    const double timed = plans.rbegin()->second.duration, retried = plans.begin()->second.duration;
    BOOST_TEST_MESSAGE("bookshelf_small 0017: " << timed << " s timed first, " << retried
                                                << " s with the path stage too");
    BOOST_TEST(retried < 0.7 * timed);
    {
        // The path stage allowed one solve, which fails its check: the checked timed path
        // stands (keep_timed), not a failure.
        MotionPlannerSettings settings = unhurried(1);
        settings.straight_line_seed = false;
        settings.max_seeds = 2;
        settings.repair.max_rounds = 1;
        const MotionPlan plan = benchmark_planner(settings).plan(scene.obstacles, scene.allowed,
                                                                 query.q_start, query.q_goal);
        BOOST_TEST_REQUIRE(plan.success, plan.failure);
        BOOST_TEST(std::abs(plan.duration - timed) <= 1e-9 * timed);
        BOOST_TEST(plan.min_clearance >= 0.0);
    }
    for (double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
        MotionPlannerSettings settings;
        settings.sampled_path_duration_ratio = bad;
        check_message([&] { benchmark_planner(settings); }, {"sampled_path_duration_ratio", "> 0"});
    }
    MotionPlannerSettings one_seed;
    one_seed.straight_line_seed = false;
    one_seed.max_seeds = 1;
    check_message([&] { benchmark_planner(one_seed); }, {"max_seeds", "without the straight line"});
}

BOOST_AUTO_TEST_CASE(rows_at_every_instance_and_cold_repairs_still_plan) {
    // activation_window = infinity: a pair that came near gets rows at every instance (the rule
    // before windows); warm_start_repairs = false: every repair round starts cold. The plan is
    // held to the same limits and clearance as with the defaults.
    const PlanningScene scene = read_planning_scene(kProblems + "/box_panda/scene0002.yaml");
    const MotionPlanner probe = benchmark_planner();
    const PlanningQuery query =
        resolve_request(read_motion_plan_request(kProblems + "/box_panda/request0002.yaml"),
                        *probe.model, scene.robot_state, false);
    const double inf = std::numeric_limits<double>::infinity();
    for (const auto& [window, warm] :
         {std::make_pair(MotionPlannerSettings().activation_window, true),
          std::make_pair(inf, true),
          std::make_pair(MotionPlannerSettings().activation_window, false)}) {
        MotionPlannerSettings settings;
        settings.threads = 2;
        settings.time_limit = 120.0;
        settings.seed_time_limit = inf;
        settings.activation_window = window;
        settings.warm_start_repairs = warm;
        const MotionPlan plan = benchmark_planner(settings).plan(scene.obstacles, scene.allowed,
                                                                 query.q_start, query.q_goal);
        BOOST_TEST_REQUIRE(plan.success,
                           "window " << window << ", warm " << warm << ": " << plan.failure);
        expect_within_limits(plan, settings.torque_fraction);
    }
}

BOOST_AUTO_TEST_CASE(activation_windows_must_be_positive) {
    for (double bad : {0.0, -0.1, std::numeric_limits<double>::quiet_NaN()}) {
        MotionPlannerSettings settings;
        settings.activation_window = bad;
        check_message([&] { benchmark_planner(settings); }, {"activation_window", "> 0"});
        settings = MotionPlannerSettings();
        settings.duration_activation_window = bad;
        check_message([&] { benchmark_planner(settings); }, {"duration_activation_window", "> 0"});
    }
}

BOOST_AUTO_TEST_CASE(failures_say_why) {
    MotionPlannerSettings settings;
    settings.time_limit = 2.0;
    const MotionPlanner planner = benchmark_planner(settings);
    const PlanningScene scene = read_planning_scene(kProblems + "/box_panda/scene0001.yaml");
    const MotionPlanRequest request =
        read_motion_plan_request(kProblems + "/box_panda/request0001.yaml");
    const PlanningQuery query = resolve_request(request, *planner.model, {}, false);
    // A box around the hand at the start.
    std::vector<Transform> poses;
    compute_body_poses(*planner.model, query.q_start, poses);
    const Frame& hand = planner.model->frame("panda_hand");
    BoxObstacle box;
    box.center = (poses[hand.body] * hand.placement).p;
    box.half_sizes = Eigen::Vector3d::Constant(0.03);
    box.name = "intruder";
    Obstacles blocked = scene.obstacles;
    blocked.boxes.push_back(box);
    const MotionPlan in_collision =
        planner.plan(blocked, scene.allowed, query.q_start, query.q_goal);
    BOOST_TEST(!in_collision.success);
    BOOST_TEST(in_collision.failure.find("start in collision: panda_hand") == 0,
               in_collision.failure);
    BOOST_TEST(in_collision.failure.find("box intruder") != std::string::npos,
               in_collision.failure);
    BOOST_TEST(in_collision.failure.find("mm deep") != std::string::npos, in_collision.failure);
    // The same box at the goal.
    compute_body_poses(*planner.model, query.q_goal, poses);
    blocked.boxes.back().center = (poses[hand.body] * hand.placement).p;
    const MotionPlan goal_blocked =
        planner.plan(blocked, scene.allowed, query.q_start, query.q_goal);
    BOOST_TEST(goal_blocked.failure.find("goal in collision: panda_hand") == 0,
               goal_blocked.failure);
    // A goal outside the limits.
    VecX far_goal = query.q_goal;
    far_goal(0) = 3.1;
    const MotionPlan outside =
        planner.plan(scene.obstacles, scene.allowed, query.q_start, far_goal);
    BOOST_TEST(outside.failure.find("goal outside the position limits: joint 'panda_joint1' at "
                                    "3.1000 rad, limits [-2.9671, 2.9671]") == 0,
               outside.failure);
    // A goal walled in (a box around the hand that leaves the goal itself clear) cannot be
    // reached: the run ends at the time limit or when the seeds run out, with their reasons.
    settings.max_seeds = 3;
    const MotionPlanner few = benchmark_planner(settings);
    Obstacles walled = scene.obstacles;
    for (int axis = 0; axis < 3; axis++) {
        for (double side : {-1.0, 1.0}) {
            BoxObstacle wall;
            wall.center = blocked.boxes.back().center;
            wall.center(axis) += side * 0.25;
            wall.half_sizes = Eigen::Vector3d::Constant(0.26);
            wall.half_sizes(axis) = 0.005;
            wall.name = "wall" + std::to_string(2 * axis + (side > 0));
            walled.boxes.push_back(wall);
        }
    }
    const MotionPlan unreachable = few.plan(walled, scene.allowed, query.q_start, query.q_goal);
    BOOST_TEST(!unreachable.success);
    BOOST_TEST((unreachable.failure.find("time limit 2.0 s reached") == 0 ||
                unreachable.failure.find("no seed passed of 3 seeds") == 0 ||
                unreachable.failure.find("in collision") != std::string::npos),
               unreachable.failure);
    // A pose goal on a link the model does not have (pose goals themselves:
    // tests/PoseInverseKinematics.cpp).
    MotionPlanRequest pose = request;
    pose.joint_goals.clear();
    PoseGoal goal;
    goal.link = "panda_link42";
    goal.position = Eigen::Vector3d(0.4, 0, 0.4);
    pose.pose_goal = goal;
    check_message([&] { planner.plan(scene, pose); }, {"panda_link42"});
    // Limits of the wrong size.
    MotionLimits bad = planner.limits;
    bad.velocity.resize(6);
    check_message(
        [&] {
            MotionPlanner(planner.model, planner.spheres, {}, bad, nullptr,
                          MotionPlannerSettings());
        },
        {"limits.velocity has dim 6", "nv = 7"});
}

BOOST_AUTO_TEST_SUITE_END()
