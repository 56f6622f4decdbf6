#include "SignedDistance.h"

#include <boost/test/unit_test.hpp>

#include <random>

#include "FiniteDifference.h"
#include "RaptorError.h"
#include "Spatial.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_SignedDistance)

using namespace RAPTOR;

namespace {

/// A random cylinder: centre within 1 m, any orientation, radius 0.1-0.3, length 0.2-1.
CylinderObstacle random_cylinder(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    CylinderObstacle c;
    c.center = Eigen::Vector3d(u(rng), u(rng), u(rng));
    c.rotation = rpy_to_rotation(3 * u(rng), 3 * u(rng), 3 * u(rng));
    c.radius = 0.2 + 0.1 * u(rng);
    c.half_length = 0.3 + 0.2 * u(rng);
    return c;
}

/// Reference distance from a fine sampling of the cylinder's surface (side and both caps):
/// +min outside, -min inside; accurate to about the sampling step.
double brute_force_distance(const Eigen::Vector3d& point, const CylinderObstacle& c) {
    const Eigen::Vector3d x = c.rotation.transpose() * (point - c.center);
    double best = std::numeric_limits<double>::infinity();
    const int n_angle = 720, n_height = 400, n_radius = 200;
    for (int a = 0; a < n_angle; a++) {
        const double phi = 2 * M_PI * a / n_angle;
        const Eigen::Vector2d dir(std::cos(phi), std::sin(phi));
        for (int k = 0; k <= n_height; k++) {  // the side
            const double z = c.half_length * (2.0 * k / n_height - 1.0);
            best = std::min(best,
                            (Eigen::Vector3d(c.radius * dir(0), c.radius * dir(1), z) - x).norm());
        }
        for (int k = 0; k <= n_radius; k++) {  // the caps
            const double r = c.radius * k / n_radius;
            for (double z : {-c.half_length, c.half_length}) {
                best = std::min(best, (Eigen::Vector3d(r * dir(0), r * dir(1), z) - x).norm());
            }
        }
    }
    const bool inside = std::hypot(x(0), x(1)) < c.radius && std::abs(x(2)) < c.half_length;
    return inside ? -best : best;
}

enum class Region { Side, Cap, Rim, InsideSide, InsideCap };

/// A point of the given region, in the cylinder's coordinates, at least `clear` away from the
/// region's boundaries (where the Hessian jumps), so that finite differences stay inside it.
Eigen::Vector3d point_in(Region region, const CylinderObstacle& c, std::mt19937& rng,
                         double clear) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double phi = 2 * M_PI * unit(rng);
    const double sign = unit(rng) < 0.5 ? -1.0 : 1.0;
    double rho = 0, z = 0;
    const double r = c.radius, h = c.half_length;
    switch (region) {
        case Region::Side:
            rho = r + clear + 0.3 * unit(rng);
            z = (h - clear) * (2 * unit(rng) - 1);
            break;
        case Region::Cap:
            rho = (r - 2 * clear) * unit(rng) + clear;
            z = sign * (h + clear + 0.3 * unit(rng));
            break;
        case Region::Rim:
            rho = r + clear + 0.2 * unit(rng);
            z = sign * (h + clear + 0.2 * unit(rng));
            break;
        case Region::InsideSide: {  // nearer the side than the caps: r - rho < h - |z|
            const double depth = (std::min(r, h) - 2 * clear) * unit(rng) + clear / 2;
            rho = r - depth;
            z = sign * (h - depth - clear - (h - depth - clear) * unit(rng));
            break;
        }
        case Region::InsideCap: {  // nearer a cap: h - |z| < r - rho
            const double depth = (std::min(r, h) - 2 * clear) * unit(rng) + clear / 2;
            z = sign * (h - depth);
            rho = (r - depth - clear) * unit(rng);
            rho = std::max(rho, clear);
            break;
        }
    }
    const Eigen::Vector3d local(rho * std::cos(phi), rho * std::sin(phi), z);
    return c.center + c.rotation * local;
}

}  // namespace

BOOST_AUTO_TEST_CASE(cylinder_distance_by_hand) {
    CylinderObstacle c;  // a can on its side: axis along world x
    c.center = Eigen::Vector3d(1, 2, 3);
    c.rotation = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    c.radius = 0.1;
    c.half_length = 0.3;
    Eigen::Vector3d n;
    Eigen::Matrix3d H;
    // Beside it (world +y, 0.5 from the axis): 0.4, along +y, curvature across the axis.
    BOOST_TEST(std::abs(signed_distance(Eigen::Vector3d(1, 2.5, 3), c, &n, &H) - 0.4) < 1e-15);
    BOOST_TEST((n - Eigen::Vector3d(0, 1, 0)).norm() < 1e-15);
    BOOST_TEST(std::abs(H(2, 2) - 1 / 0.5) < 1e-14);  // world z is the tangent direction
    BOOST_TEST(std::abs(H(0, 0)) < 1e-15);            // none along the axis
    // Beyond a cap (world x = 1.5): 0.2 along +x, no curvature.
    BOOST_TEST(std::abs(signed_distance(Eigen::Vector3d(1.5, 2.05, 3), c, &n, &H) - 0.2) < 1e-15);
    BOOST_TEST((n - Eigen::Vector3d(1, 0, 0)).norm() < 1e-15);
    BOOST_TEST(H.norm() < 1e-15);
    // Past the rim: 0.3 beyond the cap's plane and 0.4 beyond the side: 0.5.
    BOOST_TEST(std::abs(signed_distance(Eigen::Vector3d(1.6, 2.5, 3), c, &n, &H) - 0.5) < 1e-15);
    BOOST_TEST((n - Eigen::Vector3d(0.6, 0.8, 0)).norm() < 1e-15);
    // Inside, nearer the side (0.04 from it) than a cap (0.2): -0.04.
    BOOST_TEST(std::abs(signed_distance(Eigen::Vector3d(1.1, 2.06, 3), c, &n) + 0.04) < 1e-15);
    BOOST_TEST((n - Eigen::Vector3d(0, 1, 0)).norm() < 1e-15);
    // Inside, nearer the -x cap (0.05): -0.05.
    BOOST_TEST(std::abs(signed_distance(Eigen::Vector3d(0.75, 2, 3.01), c, &n) + 0.05) < 1e-15);
    BOOST_TEST((n - Eigen::Vector3d(-1, 0, 0)).norm() < 1e-15);
    // On the axis, at the centre: the side is nearer (0.1 < 0.3).
    BOOST_TEST(std::abs(signed_distance(c.center, c, &n, &H) + 0.1) < 1e-15);
    BOOST_TEST(n.allFinite());
    BOOST_TEST(H.allFinite());
}

BOOST_AUTO_TEST_CASE(cylinder_distance_against_brute_force) {
    std::mt19937 rng(21);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 30; trial++) {
        const CylinderObstacle c = random_cylinder(rng);
        const Eigen::Vector3d point = c.center + 0.7 * Eigen::Vector3d(u(rng), u(rng), u(rng));
        const double d = signed_distance(point, c);
        const double reference = brute_force_distance(point, c);
        BOOST_TEST(std::abs(d - reference) < 3e-3,
                   "trial " << trial << ": " << d << " vs " << reference);
    }
}

BOOST_AUTO_TEST_CASE(cylinder_derivatives_against_finite_differences) {
    // In every region, also near the rims and caps (1e-4 from where the Hessian jumps; the
    // difference step is 1e-7).
    std::mt19937 rng(22);
    int checked = 0;
    for (Region region :
         {Region::Side, Region::Cap, Region::Rim, Region::InsideSide, Region::InsideCap}) {
        for (double clear : {0.02, 1e-3, 1e-4}) {
            for (int trial = 0; trial < 8; trial++) {
                const CylinderObstacle c = random_cylinder(rng);
                const Eigen::Vector3d p = point_in(region, c, rng, clear);
                Eigen::Vector3d n;
                Eigen::Matrix3d H;
                signed_distance(p, c, &n, &H);
                const auto distance = [&](const Eigen::VectorXd& x) {
                    return Eigen::VectorXd::Constant(1, signed_distance(Eigen::Vector3d(x), c));
                };
                const auto gradient = [&](const Eigen::VectorXd& x) {
                    Eigen::Vector3d g;
                    signed_distance(Eigen::Vector3d(x), c, &g);
                    return Eigen::VectorXd(g);
                };
                const Eigen::MatrixXd n_fd = central_difference_jacobian(distance, p, 1e-7);
                const Eigen::MatrixXd H_fd = central_difference_jacobian(gradient, p, 1e-7);
                BOOST_TEST(relative_max_error(n.transpose(), n_fd) < 1e-6,
                           "region " << static_cast<int>(region) << ", clear " << clear);
                // The Hessian's scale is 1 / rho: relative to it.
                BOOST_TEST((H - H_fd).cwiseAbs().maxCoeff() <
                               1e-5 * std::max(1.0, H_fd.cwiseAbs().maxCoeff()),
                           "region " << static_cast<int>(region) << ", clear " << clear << ":\n"
                                     << H << "\nvs\n"
                                     << H_fd);
                BOOST_TEST(std::abs((H - H.transpose()).maxCoeff()) < 1e-12);
                checked++;
            }
        }
    }
    BOOST_TEST(checked == 5 * 3 * 8);
}

BOOST_AUTO_TEST_CASE(obstacles_index_boxes_spheres_then_cylinders) {
    Obstacles o;
    o.boxes.push_back(BoxObstacle());
    o.boxes.back().name = "b";
    o.spheres.push_back(SphereObstacle{Eigen::Vector3d(1, 0, 0), 0.1, "s"});
    o.cylinders.push_back(CylinderObstacle());
    o.cylinders.back().center = Eigen::Vector3d(0, 1, 0);
    o.cylinders.back().name = "c";
    BOOST_TEST(o.size() == 3);
    BOOST_TEST(o.description(0) == "box b");
    BOOST_TEST(o.description(1) == "sphere obstacle s");
    BOOST_TEST(o.description(2) == "cylinder c");
    const Eigen::Vector3d p(0.3, 0.7, 0.2);
    BOOST_TEST(o.signed_distance(2, p) == signed_distance(p, o.cylinders[0]));
    BOOST_TEST(o.signed_distance(1, p) == signed_distance(p, o.spheres[0]));
    o.validate("test");
    o.cylinders[0].radius = 0;
    BOOST_CHECK_EXCEPTION(o.validate("test"), RaptorError, [](const RaptorError& e) {
        return std::string(e.what()).find("cylinder 0 (c)") != std::string::npos;
    });
    o.cylinders[0].radius = 0.1;
    o.cylinders[0].rotation(0, 0) = 2;
    BOOST_CHECK_THROW(o.validate("test"), RaptorError);
}

BOOST_AUTO_TEST_CASE(distance_only_calls_agree_with_the_full_ones) {
    // Without gradient and Hessian the box and cylinder functions take a short path (the
    // checks' and the sampler's); it must give the value of the full computation.
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    double worst = 0.0;
    int inside = 0;
    for (int trial = 0; trial < 50; trial++) {
        BoxObstacle box;
        box.center = Eigen::Vector3d(u(rng), u(rng), u(rng));
        box.rotation = rpy_to_rotation(3 * u(rng), 3 * u(rng), 3 * u(rng));
        box.half_sizes = Eigen::Vector3d(0.4 + 0.3 * u(rng), 0.4 + 0.3 * u(rng), 0.2);
        const CylinderObstacle cylinder = random_cylinder(rng);
        for (int k = 0; k < 40; k++) {
            const Eigen::Vector3d p = 1.2 * Eigen::Vector3d(u(rng), u(rng), u(rng));
            Eigen::Vector3d g;
            Eigen::Matrix3d H;
            const double box_full = signed_distance(p, box, &g, &H);
            const double cylinder_full = signed_distance(p, cylinder, &g, nullptr);
            inside += (box_full < 0.0) + (cylinder_full < 0.0);
            worst = std::max(worst, std::abs(signed_distance(p, box) - box_full));
            worst = std::max(worst, std::abs(signed_distance(p, cylinder) - cylinder_full));
        }
    }
    BOOST_TEST(worst < 1e-15);
    BOOST_TEST(inside > 20);  // both sides of the short path (40 with this seed)
}

BOOST_AUTO_TEST_CASE(obstacle_in_frame_gives_the_signed_distances_of_placed_points) {
    // Boxes, spheres and cylinders in any pose; points of a frame in any pose, near and inside
    // the obstacles (faces, edges, rims, caps, deep inside), against Obstacles::signed_distance
    // of the placed point.
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Obstacles o;
    for (int k = 0; k < 3; k++) {
        BoxObstacle box;
        box.center = Eigen::Vector3d(u(rng), u(rng), u(rng));
        box.rotation = rpy_to_rotation(3 * u(rng), 3 * u(rng), 3 * u(rng));
        box.half_sizes = Eigen::Vector3d(0.3 + 0.2 * u(rng), 0.3 + 0.2 * u(rng), 0.05);
        o.boxes.push_back(box);
        o.spheres.push_back(
            SphereObstacle{Eigen::Vector3d(u(rng), u(rng), u(rng)), 0.2 + 0.1 * u(rng), "s"});
        o.cylinders.push_back(random_cylinder(rng));
    }
    // A large cylinder, so that points lie more than 1 m inside it too.
    CylinderObstacle big = random_cylinder(rng);
    big.radius = 3.0;
    big.half_length = 3.0;
    o.cylinders.push_back(big);
    double worst = 0.0, deepest = 0.0;
    int inside = 0;
    for (int trial = 0; trial < 200; trial++) {
        const Eigen::Matrix3d R = rpy_to_rotation(3 * u(rng), 3 * u(rng), 3 * u(rng));
        const Eigen::Vector3d p(u(rng), u(rng), u(rng));
        for (int k = 0; k < o.size(); k++) {
            const ObstacleInFrame seen(o, k, R, p);
            for (int point = 0; point < 20; point++) {
                const Eigen::Vector3d x = 1.5 * Eigen::Vector3d(u(rng), u(rng), u(rng));
                const double expected = o.signed_distance(k, R * x + p);
                inside += expected < 0.0;
                deepest = std::min(deepest, expected);
                worst = std::max(worst, std::abs(seen.distance(x) - expected));
            }
        }
    }
    BOOST_TEST(worst < 1e-13);
    BOOST_TEST(inside > 2000);   // the inside branches were taken
    BOOST_TEST(deepest < -1.0);  // and more than 1 m inside the big cylinder
    BOOST_CHECK_EXCEPTION(
        ObstacleInFrame(o, o.size(), Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()),
        RaptorError, [](const RaptorError& e) {
            return std::string(e.what()).find("obstacle 10 of 10") != std::string::npos;
        });
}

BOOST_AUTO_TEST_SUITE_END()
