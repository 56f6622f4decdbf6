// Collision spheres from URDF <collision> geometry: every point of a primitive lies in the union
// of its spheres (sampled), and the union reaches beyond the primitive by no more than the
// stated excess (sampled on every sphere, including the directions where the bound is reached).
#include "CollisionGeometry.h"

#include <boost/test/unit_test.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "DynamicsFixtures.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_CollisionGeometry)

using namespace RAPTOR;
namespace fs = std::filesystem;

namespace {

using Distance = std::function<double(const Eigen::Vector3d&)>;  // 0 inside the primitive

double box_distance(const Eigen::Vector3d& size, const Eigen::Vector3d& p) {
    return (p.cwiseAbs() - size / 2).cwiseMax(0.0).norm();
}

double cylinder_distance(double r, double L, const Eigen::Vector3d& p) {
    const double radial = std::max(0.0, std::hypot(p.x(), p.y()) - r);
    const double axial = std::max(0.0, std::abs(p.z()) - L / 2);
    return std::hypot(radial, axial);
}

double union_margin(const std::vector<LocalSphere>& spheres, const Eigen::Vector3d& p) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& s : spheres) {
        best = std::min(best, (p - s.center).norm() - s.radius);
    }
    return best;  // <= 0: inside the union
}

/// Samples inside the primitive (by rejection from its bounding box) must be in the union; points
/// on every sphere must be within `excess` of the primitive. Returns the largest distance seen.
double check_cover(const std::vector<LocalSphere>& spheres, const Eigen::Vector3d& bounding_size,
                   const Distance& distance, double excess, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    int outside = 0;
    for (int k = 0; k < 20000; k++) {
        const Eigen::Vector3d p =
            bounding_size.cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
        if (distance(p) == 0.0 && union_margin(spheres, p) > 1e-12) {
            outside++;
        }
    }
    BOOST_TEST(outside == 0);
    std::normal_distribution<double> n(0.0, 1.0);
    double worst = 0.0;
    for (const auto& s : spheres) {
        std::vector<Eigen::Vector3d> directions;
        for (int axis = 0; axis < 3; axis++) {
            directions.push_back(Eigen::Vector3d::Unit(axis));
            directions.push_back(-Eigen::Vector3d::Unit(axis));
        }
        for (int k = 0; k < 300; k++) {
            directions.push_back(Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized());
        }
        for (const auto& d : directions) {
            worst = std::max(worst, distance(s.center + s.radius * d));
        }
    }
    BOOST_TEST(worst <= excess + 1e-12, "sampled excess " << worst << ", stated " << excess);
    return worst;
}

}  // namespace

BOOST_AUTO_TEST_CASE(boxes_are_covered_within_the_stated_excess) {
    const std::vector<Eigen::Vector3d> sizes = {
        {0.2, 0.2, 0.2}, {0.4, 0.3, 0.02}, {0.5, 0.04, 0.04}, {0.05, 0.3, 0.12}};
    unsigned seed = 1;
    for (const auto& size : sizes) {
        for (double max_excess : {0.03, 0.01}) {
            double excess = -1;
            const auto spheres = cover_box(size, max_excess, 512, &excess);
            BOOST_TEST_MESSAGE("box " << size.transpose() << ", max excess " << max_excess << ": "
                                      << spheres.size() << " spheres, excess " << excess);
            BOOST_TEST(excess <= max_excess);
            BOOST_TEST(static_cast<int>(spheres.size()) <= 512);
            const double worst = check_cover(
                spheres, size, [&](const Eigen::Vector3d& p) { return box_distance(size, p); },
                excess, seed++);
            BOOST_TEST(worst >= excess - 1e-9);  // the bound is reached: it is the true excess
        }
    }
    // A cap on the count: the excess grows and is reported.
    double capped = 0;
    const auto few = cover_box(Eigen::Vector3d(0.4, 0.3, 0.02), 0.001, 4, &capped);
    BOOST_TEST(few.size() <= 4u);
    BOOST_TEST(capped > 0.001);
    check_cover(
        few, Eigen::Vector3d(0.4, 0.3, 0.02),
        [&](const Eigen::Vector3d& p) {
            return box_distance({0.4, 0.3, 0.02}, p);
        },
        capped, 99);
}

BOOST_AUTO_TEST_CASE(cylinders_are_covered_within_the_stated_excess) {
    struct Case {
        double r, L, max_excess;
    };
    unsigned seed = 10;
    for (const Case& c : {Case{0.02, 0.4, 0.01}, Case{0.06, 0.3, 0.03}, Case{0.1, 0.05, 0.05},
                          Case{0.06, 0.3, 0.005}}) {
        double excess = -1;
        const auto spheres = cover_cylinder(c.r, c.L, c.max_excess, 64, &excess);
        BOOST_TEST_MESSAGE("cylinder r " << c.r << " L " << c.L << ": " << spheres.size()
                                         << " spheres, excess " << excess);
        const double worst = check_cover(
            spheres, Eigen::Vector3d(2 * c.r, 2 * c.r, c.L),
            [&](const Eigen::Vector3d& p) { return cylinder_distance(c.r, c.L, p); }, excess,
            seed++);
        BOOST_TEST(worst >= excess - 1e-9);  // the stated excess is the true one
        // Axial spheres cannot come closer than r (sqrt 2 - 1); a cylinder shorter than its
        // diameter is best covered by one sphere, sqrt(r^2 + L^2/4) - L/2 beyond its caps.
        BOOST_TEST(excess >= c.r * (std::sqrt(2.0) - 1) - 1e-12);
        if (c.L < 2 * c.r) {
            BOOST_TEST(spheres.size() == 1u);
            BOOST_TEST(std::abs(excess - (std::hypot(c.r, c.L / 2) - c.L / 2)) < 1e-15);
        } else if (c.max_excess >= c.r * (std::sqrt(2.0) - 1) * 1.2) {
            BOOST_TEST(excess <= c.max_excess);
        } else {
            // Out of reach: the count nearest d = 2 r (within the granularity of L / n).
            BOOST_TEST(excess <= c.r * (std::sqrt(2.0) - 1) * 1.2);
        }
    }
    BOOST_CHECK_THROW(cover_cylinder(0.0, 1.0, 0.01, 4, nullptr), RaptorError);
    BOOST_CHECK_THROW(cover_box(Eigen::Vector3d(1, -1, 1), 0.01, 4, nullptr), RaptorError);
    BOOST_CHECK_THROW(cover_box(Eigen::Vector3d(1, 1, 1), 0.01, 0, nullptr), RaptorError);
}

BOOST_AUTO_TEST_CASE(a_urdf_gets_spheres_from_every_geometry_kind) {
    // A mesh, in millimetres, of a box [10, 30] x [0, 5] x [-5, 5] (one facet per face is enough
    // for the bounding box): with scale 0.001 it spans 2 x 0.5 x 1 cm.
    const fs::path packages = fs::temp_directory_path() / "raptor_test_packages";
    fs::create_directories(packages / "tools" / "meshes");
    {
        std::ofstream stl(packages / "tools" / "meshes" / "tool.stl");
        stl << "solid tool\n";
        const double corners[][3] = {{10, 0, -5}, {30, 0, -5}, {30, 5, 5}, {10, 5, 5}};
        for (int f = 0; f < 2; f++) {
            stl << " facet normal 0 0 0\n  outer loop\n";
            for (int v = 0; v < 3; v++) {
                const double* c = corners[(f * 2 + v) % 4];
                stl << "   vertex " << c[0] << " " << c[1] << " " << c[2] << "\n";
            }
            stl << "  endloop\n endfacet\n";
        }
        stl << "endsolid tool\n";
    }
    const std::string xml = R"(<robot name="r">
  <link name="base"><collision><geometry><box size="0.4 0.3 0.1"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="arm">
    <inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <collision><origin xyz="0 0 0.2"/><geometry><cylinder radius="0.02" length="0.4"/></geometry></collision>
    <collision><origin xyz="0.1 0 0"/><geometry><sphere radius="0.07"/></geometry></collision>
  </link>
  <joint name="weld" type="fixed"><parent link="arm"/><child link="tool"/><origin xyz="0 0 0.5"/></joint>
  <link name="tool"><collision><origin xyz="0 0 0.1" rpy="0 0 1.5707963267948966"/><geometry><mesh filename="package://tools/meshes/tool.stl" scale="0.001 0.001 0.001"/></geometry></collision>
    <collision><geometry><box size="0.05 0.05 0.02"/></geometry></collision></link>
  <joint name="j2" type="revolute"><parent link="tool"/><child link="finger"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/><origin xyz="0 0 0.1"/></joint>
  <link name="finger"><inertial><mass value="0.1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <collision><geometry><mesh filename="package://missing/finger.stl"/></geometry></collision></link>
  <joint name="j3" type="revolute"><parent link="finger"/><child link="bare"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/><origin xyz="0 0 0.1"/></joint>
  <link name="bare"><inertial><mass value="0.1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
</robot>)";
    const Model model = Model::from_urdf(test::write_urdf("collision_kinds", xml));
    SphereCoverSettings settings;
    settings.max_excess = 0.01;
    settings.package_dirs = {packages.string()};
    const SphereCover cover = collision_spheres_from_urdf(model, settings);
    BOOST_REQUIRE(cover.shape_excess.size() == 6u);
    BOOST_TEST(cover.shape_excess[0] == -1.0);  // on the base: skipped
    BOOST_TEST(cover.shape_excess[1] <= 0.01);  // the thin cylinder meets 1 cm
    BOOST_TEST(cover.shape_excess[2] == 0.0);   // a sphere is exact
    BOOST_TEST(cover.shape_excess[3] <= 0.01);  // the mesh's bounding box
    BOOST_TEST(cover.shape_excess[5] == -1.0);  // the unreadable mesh
    int on_arm = 0, on_tool = 0, segment = 0;
    bool exact_sphere = false;
    for (const CollisionSphere& s : cover.spheres) {
        on_arm += s.frame == "arm";
        on_tool += s.frame == "tool";
        segment += s.name.find("_segment") != std::string::npos;
        exact_sphere = exact_sphere || (s.frame == "arm" && s.radius == 0.07 &&
                                        (s.center - Eigen::Vector3d(0.1, 0, 0)).norm() < 1e-15);
    }
    BOOST_TEST(exact_sphere);
    BOOST_TEST(on_arm >= 2);
    BOOST_TEST(on_tool >= 2);
    BOOST_TEST(segment >= 1);  // the finger's fallback
    // Every mesh vertex, scaled, turned and placed by the origin, lies in the tool's spheres.
    std::vector<LocalSphere> tool;
    for (const CollisionSphere& s : cover.spheres) {
        if (s.frame == "tool") {
            tool.push_back({s.center, s.radius});
        }
    }
    for (const Eigen::Vector3d& v : {Eigen::Vector3d(10, 0, -5), Eigen::Vector3d(30, 5, 5),
                                     Eigen::Vector3d(20, 2.5, 0), Eigen::Vector3d(30, 0, 5)}) {
        const Eigen::Vector3d turned(-v.y() * 0.001, v.x() * 0.001, v.z() * 0.001 + 0.1);
        // The mesh is read as floats: corners sit on a sphere's surface to ~1e-9.
        BOOST_TEST(union_margin(tool, turned) <= 1e-7, v.transpose());
    }
    // The warnings name the unreadable mesh and the body without geometry.
    std::string all;
    for (const auto& w : cover.warnings) {
        all += w + "\n";
    }
    BOOST_TEST(all.find("link 'finger': collision mesh 'package://missing/finger.stl' cannot be "
                        "resolved") != std::string::npos,
               all);
    BOOST_TEST(all.find("(link 'bare') has no <collision> element") != std::string::npos, all);

    // ROS_PACKAGE_PATH finds the package as well.
    ::setenv("ROS_PACKAGE_PATH", packages.string().c_str(), 1);
    SphereCoverSettings from_environment;
    const SphereCover again = collision_spheres_from_urdf(model, from_environment);
    ::unsetenv("ROS_PACKAGE_PATH");
    BOOST_TEST(again.shape_excess[3] >= 0.0);
}

BOOST_AUTO_TEST_SUITE_END()
