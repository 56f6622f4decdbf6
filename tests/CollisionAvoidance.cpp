#include "CollisionAvoidance.h"
#include <algorithm>
#include <boost/test/unit_test.hpp>

#include "ConstraintChecks.h"
#include "DynamicsFixtures.h"
#include "FourierCurves.h"
#include "KinovaCollisionSpheres.h"
#include "Polynomial.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_CollisionAvoidance)

using namespace RAPTOR;

namespace {

/// Reference distance from sampling the box surface finely: +min distance outside,
/// -min distance inside. Accurate to about the sampling step.
double brute_force_distance(const Eigen::Vector3d& point, const BoxObstacle& box,
                            int samples = 120) {
    const Eigen::Vector3d x = box.rotation.transpose() * (point - box.center);
    const Eigen::Vector3d& h = box.half_sizes;
    double best = std::numeric_limits<double>::infinity();
    for (int axis = 0; axis < 3; axis++) {
        for (double side : {-1.0, 1.0}) {
            for (int a = 0; a <= samples; a++) {
                for (int b = 0; b <= samples; b++) {
                    Eigen::Vector3d p;
                    p(axis) = side * h(axis);
                    p((axis + 1) % 3) = h((axis + 1) % 3) * (2.0 * a / samples - 1.0);
                    p((axis + 2) % 3) = h((axis + 2) % 3) * (2.0 * b / samples - 1.0);
                    best = std::min(best, (p - x).norm());
                }
            }
        }
    }
    const bool inside = (x.cwiseAbs() - h).maxCoeff() < 0.0;
    return inside ? -best : best;
}

}  // namespace

BOOST_AUTO_TEST_CASE(box_distance_by_hand) {
    BoxObstacle box;
    box.center = Eigen::Vector3d(1, 2, 3);
    box.rotation = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    box.half_sizes = Eigen::Vector3d(0.1, 0.2, 0.3);  // world: 0.2 along x, 0.1 along y
    Eigen::Vector3d n;
    Eigen::Matrix3d H;
    // Face-on, along world +x (the box's +y face): 0.5 - 0.2.
    BOOST_TEST(std::abs(signed_distance(Eigen::Vector3d(1.5, 2, 3), box, &n, &H) - 0.3) < 1e-15);
    BOOST_TEST((n - Eigen::Vector3d(1, 0, 0)).norm() < 1e-15);
    BOOST_TEST(H.norm() < 1e-15);
    // At an edge: 0.3 past the +x face and 0.4 past the +z face: sqrt(0.09 + 0.16) = 0.5.
    BOOST_TEST(std::abs(signed_distance(Eigen::Vector3d(1.5, 2, 3.7), box, &n, &H) - 0.5) < 1e-15);
    BOOST_TEST((n - Eigen::Vector3d(0.6, 0, 0.8)).norm() < 1e-15);
    BOOST_TEST(std::abs(H(1, 1)) < 1e-15);  // no curvature along the edge
    BOOST_TEST(std::abs(H(0, 0) - 0.64 / 0.5) < 1e-14);
    // At a corner: (0.2, 0.2, 0.1) past the three faces: distance 0.3.
    BOOST_TEST(std::abs(signed_distance(Eigen::Vector3d(1.4, 2.3, 3.4), box) - 0.3) < 1e-15);
    // Inside: nearest face is the world -y face (0.1 - 0.05 = 0.05 away).
    BOOST_TEST(std::abs(signed_distance(Eigen::Vector3d(1.05, 1.95, 3.1), box, &n, &H) + 0.05) <
               1e-15);
    BOOST_TEST((n - Eigen::Vector3d(0, -1, 0)).norm() < 1e-15);
    // Sphere obstacle.
    SphereObstacle ball{Eigen::Vector3d(0, 0, 1), 0.25, "ball"};
    BOOST_TEST(std::abs(signed_distance(Eigen::Vector3d(0.3, 0.4, 1), ball) - 0.25) < 1e-15);
}

BOOST_AUTO_TEST_CASE(box_distance_against_brute_force) {
    std::mt19937 rng(11);
    for (int trial = 0; trial < 40; trial++) {
        BoxObstacle box;
        box.center = test::random_state(3, rng, 1.0);
        const VecX rpy = test::random_state(3, rng, 3.0);
        box.rotation = rpy_to_rotation(rpy(0), rpy(1), rpy(2));
        box.half_sizes = (test::random_state(3, rng, 1.0).array().abs() * 0.4 + 0.05).matrix();
        const Eigen::Vector3d point = box.center + test::random_state(3, rng, 0.8);
        const double d = signed_distance(point, box);
        const double reference = brute_force_distance(point, box);
        BOOST_TEST(std::abs(d - reference) < 0.01,
                   "trial " << trial << ": " << d << " vs " << reference);
    }
}

BOOST_AUTO_TEST_CASE(derivatives_for_polynomial_and_fourier) {
    const auto model = test::kinova();
    const std::vector<CollisionSphere> spheres = {
        {"forearm_link", Eigen::Vector3d(0, -0.1, 0), 0.06, "forearm"},
        {"bracelet_link", Eigen::Vector3d(0, 0, -0.05), 0.05, "wrist"},
        {"shoulder_link", Eigen::Vector3d(0, 0, -0.06), 0.07, "shoulder"}};
    BoxObstacle box;
    box.center = Eigen::Vector3d(0.4, 0.1, 0.5);
    box.rotation = rpy_to_rotation(0.2, 0.4, -0.3);
    box.half_sizes = Eigen::Vector3d(0.05, 0.1, 0.2);
    const std::vector<SphereObstacle> balls = {{Eigen::Vector3d(-0.3, 0.2, 0.8), 0.1, "ball"}};
    for (unsigned seed : {1u, 2u}) {
        std::mt19937 rng(seed);
        auto poly = std::make_shared<Polynomial>(1.0, 3, 7, Chebyshev, 3);
        CollisionAvoidance on_poly(model, poly, spheres, {box}, balls, 0.01, true);
        test::check_constraint(on_poly, test::random_state(poly->varLength, rng, 1.0), 1e-6, seed);
        auto fourier = std::make_shared<FourierCurves>(1.0, 2, 7, Uniform, 1);
        VecX z = test::random_state(fourier->varLength, rng, 0.5);
        z(fourier->varLength - 1) = 2.0;
        CollisionAvoidance on_fourier(model, fourier, spheres, {box}, balls, 0.0, true);
        test::check_constraint(on_fourier, z, 1e-6, seed);
    }
}

BOOST_AUTO_TEST_CASE(obstacles_out_of_reach_get_no_rows) {
    const auto model = test::kinova();
    auto traj = std::make_shared<Polynomial>(1.0, 3, 7, Chebyshev, 3);
    BoxObstacle near_box, far_box;
    near_box.center = Eigen::Vector3d(0.5, 0.0, 0.3);
    far_box.center = Eigen::Vector3d(10.0, 0.0, 0.3);
    const SphereObstacle far_ball{Eigen::Vector3d(0, -3, 0), 0.5, "far_ball"};
    const auto spheres = Kinova::collision_spheres();
    CollisionAvoidance c(model, traj, spheres, {near_box, far_box}, {far_ball}, 0.02);
    // Only the near box keeps rows (and only for the spheres that can reach it).
    const auto kept =
        CollisionAvoidance::reachable_pairs(*model, spheres, {near_box, far_box}, {far_ball}, 0.02);
    BOOST_TEST(c.m == 3 * static_cast<int>(kept.size()));
    BOOST_TEST(kept.size() > spheres.size() / 2);
    // The bound is conservative: over random configurations, every left-out pair stays clear.
    std::mt19937 rng(5);
    double closest = 1e9;
    for (int trial = 0; trial < 200; trial++) {
        const VecX q = test::random_state(7, rng, 3.2);
        for (size_t s = 0; s < spheres.size(); s++) {
            FrameKinematics fk(model, spheres[s].frame,
                               Transform(Eigen::Matrix3d::Identity(), spheres[s].center));
            fk.compute(q, false);
            closest = std::min({closest, signed_distance(fk.position, far_box) - spheres[s].radius,
                                signed_distance(fk.position, far_ball) - spheres[s].radius});
        }
    }
    BOOST_TEST(closest > 0.02);
    for (const auto& [s, o] : kept) {
        BOOST_TEST(o == 0);
    }
}

BOOST_AUTO_TEST_CASE(rows_self_pairs_and_messages) {
    const auto model = test::kinova();
    auto traj = std::make_shared<Polynomial>(1.0, 2, 7, Chebyshev, 3);
    const std::vector<CollisionSphere> spheres = {
        {"shoulder_link", Eigen::Vector3d::Zero(), 0.05, "s0"},
        {"half_arm_1_link", Eigen::Vector3d::Zero(), 0.05, "s1"},
        {"forearm_link", Eigen::Vector3d::Zero(), 0.05, "s3"}};
    CollisionAvoidance c(model, traj, spheres, {BoxObstacle()}, {}, 0.0, true);
    // Per instance: 3 sphere-box rows and two self pairs (shoulder-forearm, half_arm_1-forearm;
    // shoulder and half_arm_1 are parent and child).
    BOOST_TEST(c.m == 2 * 5);
    BOOST_TEST(c.row_description(3) ==
               "sphere s0 vs sphere s3 (self collision) at time instance 0 (t = 0)");
    BOOST_CHECK_THROW(
        CollisionAvoidance(model, traj, {{"no_link", Eigen::Vector3d::Zero(), 0.05, ""}}, {}),
        RaptorError);
    BoxObstacle flat;
    flat.half_sizes = Eigen::Vector3d(0.1, 0.0, 0.1);
    BOOST_CHECK_THROW(CollisionAvoidance(model, traj, spheres, {flat}), RaptorError);
}

BOOST_AUTO_TEST_CASE(parallel_evaluation_is_identical_to_serial) {
    const auto model = test::kinova();
    const std::vector<CollisionSphere> spheres = Kinova::collision_spheres();
    BoxObstacle box;
    box.center = Eigen::Vector3d(0.4, 0.1, 0.5);
    box.half_sizes = Eigen::Vector3d(0.05, 0.3, 0.3);
    const std::vector<SphereObstacle> balls = {{Eigen::Vector3d(-0.3, 0.2, 0.8), 0.1, "ball"}};
    for (bool fourier : {false, true}) {
        std::mt19937 rng(fourier ? 8 : 7);
        const auto make = [&]() -> std::shared_ptr<Trajectories> {
            if (fourier) {
                return std::make_shared<FourierCurves>(1.0, 6, 7, Uniform, 1);
            }
            return std::make_shared<Polynomial>(1.0, 6, 7, Chebyshev, 4);
        };
        auto serial_traj = make(), parallel_traj = make();
        CollisionAvoidance serial(model, serial_traj, spheres, {box}, balls, 0.01, true);
        CollisionAvoidance parallel(model, parallel_traj, spheres, {box}, balls, 0.01, true);
        parallel.set_num_threads(2);
        VecX z = test::random_state(serial_traj->varLength, rng, 0.5);
        if (fourier) {
            z(z.size() - 1) = 2.0;
        }
        serial.compute(z, true, false);
        parallel.compute(z, true, false);
        BOOST_TEST((serial.g - parallel.g).cwiseAbs().maxCoeff() == 0.0);
        BOOST_TEST((serial.pg_pz - parallel.pg_pz).cwiseAbs().maxCoeff() == 0.0);
        VecX lambda = test::random_state(serial.m, rng, 1.0);
        lambda.head(serial.m / 6).setZero();  // the first instance inactive
        MatX H_serial = MatX::Zero(z.size(), z.size()), H_parallel = H_serial;
        serial.weighted_hessian(z, lambda, H_serial);
        parallel.weighted_hessian(z, lambda, H_parallel);
        BOOST_TEST((H_serial - H_parallel).cwiseAbs().maxCoeff() == 0.0);
        BOOST_TEST(H_serial.cwiseAbs().maxCoeff() > 0.0);
    }
}

BOOST_AUTO_TEST_CASE(cylinder_rows_derivatives) {
    // Cylinders (standing, lying, tilted) close enough that rows are active on side, cap and rim.
    const auto model = test::kinova();
    const std::vector<CollisionSphere> spheres = {
        {"forearm_link", Eigen::Vector3d(0, -0.1, 0), 0.06, "forearm"},
        {"bracelet_link", Eigen::Vector3d(0, 0, -0.05), 0.05, "wrist"},
        {"spherical_wrist_2_link", Eigen::Vector3d(0, 0, 0), 0.05, "wrist2"}};
    Obstacles obstacles;
    CylinderObstacle standing, lying, tilted;
    standing.center = Eigen::Vector3d(0.3, 0.1, 0.6);
    standing.radius = 0.08;
    standing.half_length = 0.25;
    standing.name = "standing";
    lying.center = Eigen::Vector3d(-0.2, 0.3, 0.9);
    lying.rotation = rpy_to_rotation(M_PI / 2, 0, 0.3);
    lying.radius = 0.05;
    lying.half_length = 0.2;
    lying.name = "lying";
    tilted.center = Eigen::Vector3d(0.1, -0.3, 1.0);
    tilted.rotation = rpy_to_rotation(0.4, -0.7, 1.1);
    tilted.radius = 0.1;
    tilted.half_length = 0.1;
    tilted.name = "tilted";
    obstacles.cylinders = {standing, lying, tilted};
    obstacles.boxes.push_back(BoxObstacle());
    obstacles.boxes.back().center = Eigen::Vector3d(0.4, 0.1, 0.5);
    for (unsigned seed : {3u, 4u}) {
        std::mt19937 rng(seed);
        auto poly = std::make_shared<Polynomial>(1.0, 3, 7, Chebyshev, 3);
        CollisionSettings settings;
        settings.safety_margin = 0.01;
        settings.self_collision = true;
        CollisionAvoidance c(model, poly, spheres, obstacles, settings);
        // The spheres reach all but one (sphere, obstacle) pair; forearm-wrist2 and
        // forearm-bracelet are the self pairs.
        const int reachable = static_cast<int>(
            CollisionAvoidance::reachable_pairs(*model, spheres, obstacles, 0.01).size());
        BOOST_TEST(reachable == 11);
        BOOST_TEST(c.m == 3 * (reachable + 2));
        test::check_constraint(c, test::random_state(poly->varLength, rng, 1.0), 1e-6, seed);
        BOOST_TEST(c.row_description(1).find("cylinder standing") != std::string::npos,
                   c.row_description(1));
    }
}

BOOST_AUTO_TEST_CASE(allowed_pairs_and_srdf_style_self_pairs) {
    const auto model = test::kinova();
    auto traj = std::make_shared<Polynomial>(1.0, 2, 7, Chebyshev, 3);
    const std::vector<CollisionSphere> spheres = {
        {"shoulder_link", Eigen::Vector3d::Zero(), 0.05, "s0"},
        {"half_arm_1_link", Eigen::Vector3d::Zero(), 0.05, "s1"},
        {"forearm_link", Eigen::Vector3d::Zero(), 0.05, "s3"}};
    BoxObstacle box;
    box.name = "table";
    CollisionSettings settings;
    settings.self_collision = true;
    // The default rule: parent-child bodies skipped, two self pairs.
    BOOST_TEST(CollisionAvoidance::self_pairs(*model, spheres, settings).size() == 2);
    // SRDF style: every pair on different bodies unless disabled.
    settings.skip_adjacent_bodies = false;
    BOOST_TEST(CollisionAvoidance::self_pairs(*model, spheres, settings).size() == 3);
    settings.allowed.allow("forearm_link", "shoulder_link");  // either order
    const auto pairs = CollisionAvoidance::self_pairs(*model, spheres, settings);
    BOOST_TEST_REQUIRE(pairs.size() == 2);
    BOOST_TEST((pairs[0] == std::make_pair(0, 1)));
    BOOST_TEST((pairs[1] == std::make_pair(1, 2)));
    // A link allowed to touch an obstacle: its rows go; the others stay.
    settings.allowed.allow("table", "forearm_link");
    CollisionAvoidance c(model, traj, spheres, Obstacles{{box}, {}, {}}, settings);
    BOOST_TEST(c.m == 2 * (2 + 2));
    for (int k = 0; k < c.m; k++) {
        BOOST_TEST(!(c.rows[k].a == 2 && c.rows[k].obstacle == 0));
    }
    // allow_everything: MoveIt's default entries.
    settings.allowed.allow_everything("half_arm_1_link");
    BOOST_TEST(CollisionAvoidance::self_pairs(*model, spheres, settings).empty());
    // A copy checks the same pairs on a new grid.
    Regrid grid(Eigen::VectorXd::LinSpaced(5, 0.0, 1.0));
    const auto moved = c.on_grid(grid);
    BOOST_TEST_REQUIRE(moved != nullptr);
    BOOST_TEST(moved->m == 5 * (2 + 2));
}

BOOST_AUTO_TEST_CASE(keep_row_chooses_rows_by_place_along_the_motion) {
    // A planner-style predicate: the box pair only in the second half of the motion, the self
    // pair only at the first instance. Rows follow it exactly, with their derivatives, and a
    // regrid asks it again at the new instants' fractions.
    const auto model = test::kinova();
    auto traj = std::make_shared<Polynomial>(2.0, 5, 7, Chebyshev, 3);
    const std::vector<CollisionSphere> spheres = {
        {"shoulder_link", Eigen::Vector3d::Zero(), 0.05, "s0"},
        {"forearm_link", Eigen::Vector3d(0, -0.1, 0), 0.06, "s3"}};
    BoxObstacle box;
    box.name = "table";
    box.center = Eigen::Vector3d(0.4, 0.1, 0.5);
    CollisionSettings settings;
    settings.self_collision = true;
    settings.safety_margin = 0.01;
    std::vector<double> asked;
    settings.keep_row = [&asked](double s, int sphere, int obstacle, int other) {
        asked.push_back(s);
        if (obstacle >= 0) {
            return sphere == 1 && s >= 0.5;
        }
        return other >= 0 && s == 0.0;
    };
    CollisionAvoidance c(model, traj, spheres, Obstacles{{box}, {}, {}}, settings);
    BOOST_TEST(*std::min_element(asked.begin(), asked.end()) == 0.0);
    BOOST_TEST(*std::max_element(asked.begin(), asked.end()) == 1.0);
    int box_rows = 0, self_rows = 0;
    for (int k = 0; k < c.m; k++) {
        const auto& row = c.rows[k];
        const double s = (traj->tspan(row.instance) - traj->tspan(0)) /
                         (traj->tspan(traj->N - 1) - traj->tspan(0));
        if (row.obstacle >= 0) {
            BOOST_TEST(row.a == 1);
            BOOST_TEST(s >= 0.5);
            box_rows++;
        } else {
            BOOST_TEST(row.instance == 0);
            self_rows++;
        }
    }
    int second_half = 0;
    for (int i = 0; i < traj->N; i++) {
        second_half +=
            (traj->tspan(i) - traj->tspan(0)) / (traj->tspan(traj->N - 1) - traj->tspan(0)) >= 0.5;
    }
    BOOST_TEST(second_half > 0);
    BOOST_TEST(box_rows == second_half);
    BOOST_TEST(self_rows == 1);
    BOOST_TEST(c.m == box_rows + self_rows);
    std::mt19937 rng(11);
    test::check_constraint(c, test::random_state(traj->varLength, rng, 1.0), 1e-6, 11);
    // On a grid of 9 instants the second half holds instants 4..8.
    Regrid grid(Eigen::VectorXd::LinSpaced(9, 0.0, 2.0));
    const auto moved = c.on_grid(grid);
    BOOST_TEST_REQUIRE(moved != nullptr);
    BOOST_TEST(moved->m == 5 + 1);
}

BOOST_AUTO_TEST_SUITE_END()
