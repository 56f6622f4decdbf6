// Collision certification for every t: interval sin/cos and forward kinematics enclose the
// point values; clearance bounds enclose SignedDistance.h's distances; a contact between two
// samples (that the samples call clean) is never certified (the main Kinova example's
// clearance: tests/Certify.cpp).
#include "CertifyCollisions.h"
#include <boost/test/unit_test.hpp>

#include <random>

#include "BSplineCurves.h"
#include "CertificationChecks.h"
#include "DynamicsFixtures.h"
#include "FourierCurves.h"
#include "FrameKinematics.h"
#include "KinovaCollisionSpheres.h"
#include "Polynomial.h"
#include "TrajectoryChecks.h"

BOOST_AUTO_TEST_SUITE(test_CertifyCollisions)

using namespace RAPTOR;

namespace {

/// IntervalKinematics on the box [q0, q0 + width] holds FrameKinematics' centres at 20 random
/// points of it.
void require_centre_enclosures(IntervalKinematics& kinematics, std::shared_ptr<const Model> model,
                               const std::vector<CollisionSphere>& spheres, const VecX& q0,
                               double width, std::mt19937& rng) {
    std::uniform_real_distribution<double> f(0.0, 1.0);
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
}

}  // namespace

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
        require_centre_enclosures(kinematics, model, spheres, q0, width, rng);
        if (trial < 10) {  // narrow boxes give narrow enclosures (lever arms about 1 m)
            for (size_t s = 0; s < spheres.size(); s++) {
                BOOST_TEST(kinematics.centers[s][0].width() < 0.02);
            }
        }
    }
    BOOST_CHECK_THROW(kinematics.compute(std::vector<Interval>(3)), RaptorError);
    // Random chains (revolute, continuous and prismatic joints in any direction, fixed joints
    // between): a sphere at a random point of every link's frame.
    for (unsigned seed : {41u, 42u}) {
        auto chain = test::load(test::write_urdf("interval_fk_chain_" + std::to_string(seed),
                                                 test::random_chain_urdf(seed, 7)));
        std::vector<CollisionSphere> chain_spheres;
        for (const auto& frame : chain->frames()) {
            CollisionSphere s;
            s.frame = frame.name;
            s.center = test::random_vector(3, seed + chain_spheres.size(), -0.3, 0.3);
            chain_spheres.push_back(s);
        }
        IntervalKinematics chain_kinematics(chain, chain_spheres);
        for (int trial = 0; trial < 10; trial++) {
            const VecX q0 = test::random_vector(chain->nv(), seed * 100 + trial, -2.0, 2.0);
            const double width = trial < 5 ? 1e-3 : 0.2;
            require_centre_enclosures(chain_kinematics, chain, chain_spheres, q0, width, rng);
        }
    }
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

BOOST_AUTO_TEST_CASE(a_certified_clearance_holds_at_random_times) {
    // The Gen3's last sphere sweeping past a box, a sphere and a cylinder placed 1-3 cm from its
    // path at three times (a B-spline and a Fourier series): certified, and the rigorous margin
    // lies below the clearance at 50,000 random times each (and within 1 mm of their least).
    auto model = test::kinova();
    const int nv = model->nv();
    const auto all = Kinova::collision_spheres();
    const std::vector<CollisionSphere> spheres = {all.back()};
    auto spline = std::make_shared<BSplineCurves>(1.0, 16, nv, Chebyshev, 5, 8);
    VecX z_spline = 0.4 * test::random_vector(spline->varLength, 5);
    auto fourier = std::make_shared<FixedFrequencyFourierCurves>(1.0, 16, nv, Chebyshev, 2, M_PI);
    VecX z_fourier = 0.2 * test::random_vector(fourier->varLength, 6);
    std::mt19937 rng(13);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    int checked = 0;
    for (auto [traj, z] : {std::make_pair(std::shared_ptr<Trajectories>(spline), z_spline),
                           std::make_pair(std::shared_ptr<Trajectories>(fourier), z_fourier)}) {
        // The obstacles beside the sphere's path at three times, offset sideways from its
        // motion, then moved along that side until the least clearance over 2001 samples is the
        // gap (distances are 1-Lipschitz in the offset: a few steps converge).
        VecX q, q_d, q_dd;
        std::vector<Eigen::Vector3d> path;
        for (int k = 0; k <= 2000; k++) {
            traj->compute(z, k / 2000.0, q, q_d, q_dd);
            path.push_back(test::point_centers(model, spheres, q)[0]);
        }
        const double radius = spheres[0].radius;
        Obstacles obstacles;
        const double times[3] = {0.25, 0.5, 0.8}, gaps[3] = {0.01, 0.02, 0.03};
        for (int k = 0; k < 3; k++) {
            const int at = static_cast<int>(times[k] * 2000);
            const Eigen::Vector3d c = path[at], ahead = path[at + 1] - path[at];
            const Eigen::Vector3d side = ahead.cross(Eigen::Vector3d(0.3, 0.4, 0.9)).normalized();
            Obstacles one;
            if (k == 0) {
                BoxObstacle box;
                box.half_sizes = Eigen::Vector3d(0.04, 0.04, 0.04);
                box.center = c + (radius + 0.1) * side;
                one.boxes.push_back(box);
            } else if (k == 1) {
                one.spheres.push_back({c + (radius + 0.1) * side, 0.05, "ball"});
            } else {
                CylinderObstacle cylinder;
                cylinder.radius = 0.03;
                cylinder.half_length = 0.1;
                cylinder.rotation = Eigen::Quaterniond::FromTwoVectors(
                                        Eigen::Vector3d::UnitZ(), side.cross(ahead).normalized())
                                        .toRotationMatrix();
                cylinder.center = c + (radius + 0.1) * side;
                one.cylinders.push_back(cylinder);
            }
            for (int step = 0; step < 8; step++) {
                double least = 1e9;
                for (const Eigen::Vector3d& p : path) {
                    least = std::min(least, one.signed_distance(0, p) - radius);
                }
                const Eigen::Vector3d shift = (gaps[k] - least) * side;
                for (auto& o : one.boxes)
                    o.center += shift;
                for (auto& o : one.spheres)
                    o.center += shift;
                for (auto& o : one.cylinders)
                    o.center += shift;
            }
            obstacles.boxes.insert(obstacles.boxes.end(), one.boxes.begin(), one.boxes.end());
            obstacles.spheres.insert(obstacles.spheres.end(), one.spheres.begin(),
                                     one.spheres.end());
            obstacles.cylinders.insert(obstacles.cylinders.end(), one.cylinders.begin(),
                                       one.cylinders.end());
        }
        auto block = std::make_shared<CollisionAvoidance>(model, traj, spheres, obstacles,
                                                          CollisionSettings());
        const FamilyCertificate f = certify_collisions(*block, z);
        BOOST_TEST_MESSAGE(traj->name() << ": " << f.describe());
        const double sampled = test::sampled_clearance(*block, z, 1.0);
        if (sampled <= 0.0) {
            BOOST_TEST(f.verdict != Verdict::Certified);
            continue;
        }
        BOOST_REQUIRE(f.verdict == Verdict::Certified);
        checked++;
        std::vector<double> random_times(50000);
        for (double& t : random_times) {
            t = uniform(rng);
        }
        const double least = test::clearance_at(*block, z, random_times);
        BOOST_TEST(f.worst.margin <= least);
        BOOST_TEST(f.worst.margin <= sampled);
        BOOST_TEST(std::min(least, sampled) - f.worst.margin < 1e-3);
    }
    BOOST_TEST(checked == 2);
}

BOOST_AUTO_TEST_SUITE_END()
