// Collision certification for every t: interval sin/cos and forward kinematics enclose the
// point values; clearance bounds enclose SignedDistance.h's distances; a contact between two
// samples (that the samples call clean) is never certified (the main Kinova example's
// clearance: tests/Certify.cpp).
#include "CertifyCollisions.h"
#include <boost/test/unit_test.hpp>

#include <random>

#include "CertificationChecks.h"
#include "DynamicsFixtures.h"
#include "FrameKinematics.h"
#include "KinovaCollisionSpheres.h"
#include "Polynomial.h"

BOOST_AUTO_TEST_SUITE(test_CertifyCollisions)

using namespace RAPTOR;

BOOST_AUTO_TEST_CASE(interval_sin_cos_and_kinematics_enclose_the_points) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-10.0, 10.0), w(0.0, 2.0), f(0.0, 1.0);
    for (int k = 0; k < 20000; k++) {
        const double a = u(rng), b = a + (k % 3 == 0 ? w(rng) * 4 : w(rng) * 1e-3);
        const Interval x(a, b), s = interval_sin(x), c = interval_cos(x);
        for (double t : {a, b, a + f(rng) * (b - a)}) {
            BOOST_REQUIRE(s.contains(std::sin(t)));
            BOOST_REQUIRE(c.contains(std::cos(t)));
        }
    }
    BOOST_TEST(interval_cos(Interval(-0.1, 0.1)).hi == 1.0);  // the maximum inside
    BOOST_TEST(interval_sin(Interval(1.5, 1.6)).hi == 1.0);
    auto model = test::kinova();
    const auto spheres = Kinova::collision_spheres();
    IntervalKinematics kinematics(model, spheres);
    for (int trial = 0; trial < 20; trial++) {
        const VecX q0 = test::random_vector(model->nv(), trial, -3.0, 3.0);
        const double width = trial < 10 ? 1e-3 : 0.2;
        std::vector<Interval> q(model->nv());
        for (int j = 0; j < model->nv(); j++) {
            q[j] = Interval(q0(j), q0(j) + width);
        }
        kinematics.compute(q);
        for (int sample = 0; sample < 20; sample++) {
            VecX point = q0;
            for (int j = 0; j < model->nv(); j++) {
                point(j) += f(rng) * width;
            }
            const auto c = test::point_centers(model, spheres, point);
            for (size_t s = 0; s < spheres.size(); s++) {
                for (int i = 0; i < 3; i++) {
                    BOOST_REQUIRE(kinematics.centers[s][i].lo <= c[s](i) + 1e-12);
                    BOOST_REQUIRE(c[s](i) - 1e-12 <= kinematics.centers[s][i].hi);
                }
            }
        }
        if (trial < 10) {  // narrow boxes give narrow enclosures (lever arms about 1 m)
            for (size_t s = 0; s < spheres.size(); s++) {
                BOOST_TEST(kinematics.centers[s][0].width() < 0.02);
            }
        }
    }
    BOOST_CHECK_THROW(kinematics.compute(std::vector<Interval>(3)), RaptorError);
}

BOOST_AUTO_TEST_CASE(clearance_bounds_enclose_the_signed_distances) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-1.0, 1.0), f(0.0, 1.0);
    Obstacles obstacles;
    BoxObstacle box;
    box.center = Eigen::Vector3d(0.1, -0.2, 0.3);
    box.rotation = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    box.half_sizes = Eigen::Vector3d(0.2, 0.05, 0.3);
    obstacles.boxes.push_back(box);
    obstacles.spheres.push_back({Eigen::Vector3d(-0.3, 0.2, 0.1), 0.15, "ball"});
    CylinderObstacle cylinder;
    cylinder.center = Eigen::Vector3d(0.2, 0.3, -0.1);
    cylinder.rotation =
        Eigen::AngleAxisd(-0.4, Eigen::Vector3d(0, 1, 1).normalized()).toRotationMatrix();
    cylinder.radius = 0.1;
    cylinder.half_length = 0.25;
    obstacles.cylinders.push_back(cylinder);
    for (int k = 0; k < 5000; k++) {
        IntervalVector3 c, other;
        Eigen::Vector3d lo, width, other_lo;
        for (int i = 0; i < 3; i++) {
            lo(i) = 0.6 * u(rng);
            width(i) = k % 2 ? 1e-4 : 0.1 * f(rng);
            other_lo(i) = 0.6 * u(rng);
            c[i] = Interval(lo(i), lo(i) + width(i));
            other[i] = Interval(other_lo(i), other_lo(i) + width(i));
        }
        for (int o = -1; o < obstacles.size(); o++) {
            const Interval bounds = clearance_bounds(c, 0.05, obstacles, o, &other, 0.04);
            for (int sample = 0; sample < 5; sample++) {
                const Eigen::Vector3d p =
                    lo + Eigen::Vector3d(f(rng), f(rng), f(rng)).cwiseProduct(width);
                const Eigen::Vector3d q =
                    other_lo + Eigen::Vector3d(f(rng), f(rng), f(rng)).cwiseProduct(width);
                const double exact =
                    o < 0 ? (p - q).norm() - 0.04 - 0.05 : obstacles.signed_distance(o, p) - 0.05;
                BOOST_REQUIRE(bounds.lo <= exact + 1e-12);
                BOOST_REQUIRE(exact <= bounds.hi + 1e-12);
            }
        }
    }
}

BOOST_AUTO_TEST_CASE(a_contact_between_samples_is_never_certified) {
    // A sphere obstacle placed against a robot sphere's path between two of 1000 uniform
    // samples, 0.1 micrometre deep at the midpoint: every sample is clear, the trajectory is not.
    auto model = test::kinova();
    auto traj = std::make_shared<Polynomial>(1.0, 16, model->nv(), Chebyshev, 5);
    VecX z = VecX::Zero(traj->varLength);
    for (int j = 0; j < model->nv(); j++) {
        z(j * 6 + 0) = 0.3 * j;  // q_j(t) = 0.3 j + 0.8 t: about 0.8 rad/s on each joint
        z(j * 6 + 1) = j == 0 ? 1.2 : 0.5;
    }
    std::vector<CollisionSphere> spheres = {Kinova::collision_spheres().back()};
    const CollisionSphere& s = spheres[0];
    const double t_star = (500 + 0.5) / 999.0, r_obstacle = 0.01, depth = 1e-7;
    VecX q, q_d, q_dd;
    traj->compute(z, t_star, q, q_d, q_dd);
    const Eigen::Vector3d c = test::point_centers(model, spheres, q)[0];
    const double h = 1e-7;
    VecX q_h = q + h * q_d;
    const Eigen::Vector3d velocity = (test::point_centers(model, spheres, q_h)[0] - c) / h;
    Eigen::Vector3d normal = velocity.cross(Eigen::Vector3d::UnitZ()).normalized();
    Obstacles obstacles;
    obstacles.spheres.push_back({c + (s.radius + r_obstacle - depth) * normal, r_obstacle, "pin"});
    auto block =
        std::make_shared<CollisionAvoidance>(model, traj, spheres, obstacles, CollisionSettings());
    BOOST_REQUIRE(!block->rows.empty());
    // The samples call it clean.
    const double sampled = test::sampled_clearance(*block, z, 1.0);
    BOOST_TEST(sampled > 0.0);
    const FamilyCertificate f = certify_collisions(*block, z);
    BOOST_TEST_MESSAGE(f.describe() << "; sampled clearance " << sampled);
    BOOST_TEST(f.verdict != Verdict::Certified);
    if (f.verdict == Verdict::Violated) {
        BOOST_TEST(f.worst.value.hi < 0.0);
        BOOST_TEST(std::abs(f.worst.time - t_star) < 1.0 / 999);
    }
    // Moved 0.2 micrometres away it is clear, and certified.
    obstacles.spheres[0].center += 3e-7 * normal;
    auto clear =
        std::make_shared<CollisionAvoidance>(model, traj, spheres, obstacles, CollisionSettings());
    const FamilyCertificate g = certify_collisions(*clear, z);
    BOOST_TEST(g.verdict == Verdict::Certified, g.describe());
    BOOST_TEST(g.worst.margin <= 2e-7 + 1e-9);
}

BOOST_AUTO_TEST_SUITE_END()
