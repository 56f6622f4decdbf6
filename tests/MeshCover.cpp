#include "MeshCover.h"
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <random>

#include "MeshFiles.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_MeshCover)

using namespace RAPTOR;
using Vec3 = Eigen::Vector3d;

namespace {

namespace fs = std::filesystem;
const fs::path kWork = fs::path(RAPTOR_TEST_OUTPUT_DIR) / "mesh_cover";
const std::string kMeshes = std::string(RAPTOR_MBM_DIR) + "/panda/meshes/collision/";

/// A box of full sizes `size` centred at the origin, as an OBJ with quads in the three index
/// forms (outward-facing corners in counter-clockwise order).
std::string box_obj(const Vec3& size) {
    std::string text = "# box\no box\n";
    for (int k = 0; k < 8; k++) {
        const Vec3 v(((k & 1) ? 0.5 : -0.5) * size(0), ((k & 2) ? 0.5 : -0.5) * size(1),
                     ((k & 4) ? 0.5 : -0.5) * size(2));
        text += "v " + std::to_string(v(0)) + " " + std::to_string(v(1)) + " " +
                std::to_string(v(2)) + "\n";
    }
    text += "vn 0 0 1\nvt 0 0\n";
    // Faces: -x, +x, -y, +y, -z, +z (corner indices 1-based).
    text += "f 1 5 7 3\nf 2/1 4/1 8/1 6/1\nf 1//1 2//1 6//1 5//1\nf 3/1/1 7/1/1 8/1/1 4/1/1\n";
    text += "f 1 3 4 2\nf -4 -3 -1 -2\n";  // the last: 5 6 8 7 by relative indices
    return text;
}

fs::path write(const std::string& name, const std::string& text) {
    fs::create_directories(kWork);
    const fs::path path = kWork / name;
    std::ofstream(path) << text;
    return path;
}

/// Uniform random points on every triangle.
std::vector<Vec3> random_surface_points(const TriangleMesh& mesh, int per_triangle, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Vec3> out;
    for (int k = 0; k < mesh.size(); k++) {
        const auto& t = mesh.triangle(k);
        for (int i = 0; i < per_triangle; i++) {
            double a = u(rng), b = u(rng);
            if (a + b > 1.0) {
                a = 1.0 - a;
                b = 1.0 - b;
            }
            out.push_back(t[0] + a * (t[1] - t[0]) + b * (t[2] - t[0]));
        }
    }
    return out;
}

bool in_union(const std::vector<LocalSphere>& spheres, const Vec3& p) {
    for (const LocalSphere& s : spheres) {
        if ((p - s.center).norm() <= s.radius) {
            return true;
        }
    }
    return false;
}

/// How far the union reaches beyond the solid, measured: points on each sphere's surface
/// (a Fibonacci lattice) that no other sphere contains, their distance to the solid.
double measured_excess(const std::vector<LocalSphere>& spheres, const TriangleMesh& mesh,
                       int per_sphere) {
    double worst = 0.0;
    const double golden = M_PI * (3.0 - std::sqrt(5.0));
    for (size_t k = 0; k < spheres.size(); k++) {
        for (int i = 0; i < per_sphere; i++) {
            const double z = 1.0 - 2.0 * (i + 0.5) / per_sphere, r = std::sqrt(1.0 - z * z);
            const Vec3 p =
                spheres[k].center +
                spheres[k].radius * Vec3(r * std::cos(golden * i), r * std::sin(golden * i), z);
            bool inside_other = false;
            for (size_t o = 0; o < spheres.size() && !inside_other; o++) {
                inside_other = o != k && (p - spheres[o].center).norm() < spheres[o].radius;
            }
            if (!inside_other && !mesh.contains(p)) {
                worst = std::max(worst, mesh.distance(p));
            }
        }
    }
    return worst;
}

}  // namespace

BOOST_AUTO_TEST_CASE(obj_reader_forms_and_errors) {
    const fs::path box = write("box.obj", box_obj(Vec3(0.2, 0.1, 0.05)));
    const std::vector<float> triangles = read_obj(box.string(), Vec3(1, 2, 1));
    BOOST_TEST(triangles.size() == 12u * 9u);  // six quads, fanned
    BOOST_TEST(read_mesh(box.string()).size() == triangles.size());
    float y_max = 0.0f;
    for (size_t k = 1; k < triangles.size(); k += 3) {
        y_max = std::max(y_max, triangles[k]);
    }
    BOOST_TEST(std::abs(y_max - 0.1f) < 1e-6f);  // scaled by 2 in y
    const TriangleMesh mesh(triangles);
    BOOST_TEST(std::abs(mesh.winding_number(Vec3(0.01, 0.02, 0.0)) - 1.0) < 1e-9);
    BOOST_TEST(std::abs(mesh.winding_number(Vec3(0.3, 0.0, 0.0))) < 1e-9);
    BOOST_TEST(std::abs(mesh.distance(Vec3(0.3, 0.0, 0.0)) - 0.2) < 1e-6);
    BOOST_TEST(std::abs(mesh.distance(Vec3(0.0, 0.0, 0.01)) - 0.015) < 1e-6);

    try {
        read_obj(write("bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n").string());
        BOOST_FAIL("a face naming vertex 4 of 3 was read");
    } catch (const RaptorError& e) {
        BOOST_TEST(std::string(e.what()).find("bad_index.obj:4: face corner 4 names no vertex") !=
                   std::string::npos);
    }
    BOOST_CHECK_THROW(read_obj(write("no_faces.obj", "v 0 0 0\n").string()), RaptorError);
    BOOST_CHECK_THROW(read_obj(write("bad_vertex.obj", "v 0 x 0\nf 1 1 1\n").string()),
                      RaptorError);
    BOOST_CHECK_THROW(read_obj((kWork / "missing.obj").string()), RaptorError);
    BOOST_CHECK_THROW(read_mesh(write("mesh.dae", "<COLLADA/>").string()), RaptorError);
    BOOST_CHECK_THROW(TriangleMesh(std::vector<float>(10, 0.0f)), RaptorError);
}

BOOST_AUTO_TEST_CASE(samples_cover_every_face_within_the_stated_radius) {
    const TriangleMesh mesh(read_obj(write("box.obj", box_obj(Vec3(0.2, 0.1, 0.05))).string()));
    double h = 0.0;
    const std::vector<Vec3> samples = mesh.surface_samples(0.01, &h, nullptr);
    BOOST_TEST(h <= 0.01 / std::sqrt(3.0) * (1.0 + 1e-6));
    for (const Vec3& p : random_surface_points(mesh, 200, 3)) {
        double nearest = 1e9;
        for (const Vec3& s : samples) {
            nearest = std::min(nearest, (p - s).norm());
        }
        BOOST_REQUIRE(nearest <= h);
    }
}

BOOST_AUTO_TEST_CASE(cover_contains_every_face_and_states_its_true_excess) {
    const TriangleMesh box(read_obj(write("box.obj", box_obj(Vec3(0.2, 0.1, 0.05))).string()));
    for (const auto& [name, mesh, max_excess, max_count] :
         {std::make_tuple(std::string("box"), box, 0.02, 64),
          std::make_tuple(std::string("link5.obj"), TriangleMesh(read_obj(kMeshes + "link5.obj")),
                          0.02, 64),
          std::make_tuple(std::string("hand.obj"), TriangleMesh(read_obj(kMeshes + "hand.obj")),
                          0.015, 48)}) {
        double excess = 0.0;
        const std::vector<LocalSphere> spheres = cover_mesh(mesh, max_excess, max_count, &excess);
        BOOST_TEST_MESSAGE(name << ": " << spheres.size() << " spheres, excess " << excess);
        BOOST_TEST(static_cast<int>(spheres.size()) <= max_count);
        BOOST_TEST(excess <= max_excess, name << ": excess " << excess);
        int outside = 0;
        for (const Vec3& p : random_surface_points(mesh, 40, 5)) {
            outside += !in_union(spheres, p);
        }
        BOOST_TEST(outside == 0, name << ": " << outside << " surface points outside");
        // The stated excess bounds the measured one, and is not far above it.
        const double measured = measured_excess(spheres, mesh, 400);
        BOOST_TEST_MESSAGE(name << ": measured excess " << measured);
        BOOST_TEST(measured <= excess + 1e-9);
        BOOST_TEST(measured >= 0.3 * excess,
                   name << ": measured " << measured << ", stated " << excess);
        // Deterministic.
        double again = 0.0;
        const std::vector<LocalSphere> twice = cover_mesh(mesh, max_excess, max_count, &again);
        BOOST_REQUIRE(twice.size() == spheres.size());
        for (size_t k = 0; k < spheres.size(); k++) {
            BOOST_TEST((twice[k].center - spheres[k].center).norm() == 0.0);
            BOOST_TEST(twice[k].radius == spheres[k].radius);
        }
    }
    // Too few spheres: the cover still contains the surface and states what it reaches.
    double excess = 0.0;
    const std::vector<LocalSphere> two = cover_mesh(box, 1e-4, 2, &excess);
    BOOST_TEST(two.size() == 2u);
    BOOST_TEST(excess > 1e-4);
    for (const Vec3& p : random_surface_points(box, 40, 6)) {
        BOOST_REQUIRE(in_union(two, p));
    }
    BOOST_CHECK_THROW(cover_mesh(box, 0.0, 4, &excess), RaptorError);
}

BOOST_AUTO_TEST_CASE(grow_to_contain_grows_only_what_must) {
    const TriangleMesh box(read_obj(write("box.obj", box_obj(Vec3(0.2, 0.1, 0.05))).string()));
    std::vector<LocalSphere> spheres = {{Vec3(-0.05, 0, 0), 0.03}, {Vec3(0.05, 0, 0), 0.03}};
    const double growth = grow_to_contain(spheres, box, 0.004);
    BOOST_TEST(growth > 0.0);
    for (const Vec3& p : random_surface_points(box, 100, 7)) {
        BOOST_REQUIRE(in_union(spheres, p));
    }
    // Already containing: nothing grows.
    std::vector<LocalSphere> big = {{Vec3::Zero(), 0.2}};
    BOOST_TEST(grow_to_contain(big, box, 0.004) == 0.0);
    BOOST_TEST(big[0].radius == 0.2);
    std::vector<LocalSphere> none;
    BOOST_CHECK_THROW(grow_to_contain(none, box, 0.004), RaptorError);
}

BOOST_AUTO_TEST_SUITE_END()
