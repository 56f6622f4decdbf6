#include "TriangleDistance.h"
#include <boost/test/unit_test.hpp>

#include <random>

#include "MeshCover.h"
#include "MeshFiles.h"
#include "RaptorError.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_TriangleDistance)

using namespace RAPTOR;
using Vec3 = Eigen::Vector3d;

namespace {

Vec3 random_point(std::mt19937& rng, double scale) {
    std::uniform_real_distribution<double> u(-scale, scale);
    return Vec3(u(rng), u(rng), u(rng));
}

Triangle random_triangle(std::mt19937& rng, const Vec3& around, double size) {
    return {around + random_point(rng, size), around + random_point(rng, size),
            around + random_point(rng, size)};
}

/// Points of t on a barycentric grid of n steps per edge; every point of t lies within
/// longest edge / n of one.
std::vector<Vec3> grid_points(const Triangle& t, int n) {
    std::vector<Vec3> out;
    for (int i = 0; i <= n; i++) {
        for (int j = 0; i + j <= n; j++) {
            out.push_back(t[0] + (t[1] - t[0]) * (double(i) / n) + (t[2] - t[0]) * (double(j) / n));
        }
    }
    return out;
}

double longest_edge(const Triangle& t) {
    return std::max({(t[1] - t[0]).norm(), (t[2] - t[1]).norm(), (t[0] - t[2]).norm()});
}

/// The distance between two triangles from the other side: the least exact point-to-triangle
/// distance over a fine grid of each, an upper bound within the grid's spacing.
double sampled_distance(const Triangle& a, const Triangle& b, int n) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [from, to] : {std::pair<const Triangle*, const Triangle*>{&a, &b}, {&b, &a}}) {
        for (const Vec3& p : grid_points(*from, n)) {
            const Triangle& t = *to;
            best = std::min(best, (closest_point_on_triangle(p, t[0], t[1], t[2]) - p).norm());
        }
    }
    return best;
}

}  // namespace

BOOST_AUTO_TEST_CASE(segment_distance_matches_a_fine_sampling) {
    std::mt19937 rng(5);
    for (int trial = 0; trial < 300; trial++) {
        Vec3 p0 = random_point(rng, 1.0), p1 = random_point(rng, 1.0);
        Vec3 q0 = random_point(rng, 1.0), q1 = random_point(rng, 1.0);
        if (trial % 10 == 1) {
            q1 = q0 + (p1 - p0) * 0.7;  // parallel
        } else if (trial % 10 == 2) {
            p1 = p0;  // a point against a segment
        } else if (trial % 10 == 3) {
            p1 = p0;
            q1 = q0;  // two points
        }
        const double exact = segment_distance(p0, p1, q0, q1);
        // The exact distance from each sample of one segment to the other, both ways.
        auto to_segment = [](const Vec3& x, const Vec3& a, const Vec3& b) {
            const Vec3 d = b - a;
            const double len2 = d.squaredNorm();
            const double t = len2 > 0.0 ? std::clamp((x - a).dot(d) / len2, 0.0, 1.0) : 0.0;
            return (a + t * d - x).norm();
        };
        double sampled = std::numeric_limits<double>::infinity();
        const int n = 4000;
        for (int k = 0; k <= n; k++) {
            sampled = std::min(sampled, to_segment(p0 + (p1 - p0) * (double(k) / n), q0, q1));
            sampled = std::min(sampled, to_segment(q0 + (q1 - q0) * (double(k) / n), p0, p1));
        }
        const double spacing = std::max((p1 - p0).norm(), (q1 - q0).norm()) / n;
        BOOST_TEST(exact <= sampled + 1e-12);
        BOOST_TEST(sampled - exact <= spacing + 1e-12);
    }
}

BOOST_AUTO_TEST_CASE(triangle_distance_matches_a_fine_sampling_and_is_zero_when_crossing) {
    std::mt19937 rng(11);
    int touching = 0;
    for (int trial = 0; trial < 400; trial++) {
        const Triangle a = random_triangle(rng, Vec3::Zero(), 1.0);
        // Apart, near, overlapping; some parallel copies and shared corners.
        Triangle b = random_triangle(rng, random_point(rng, trial % 3 == 0 ? 0.3 : 2.0), 1.0);
        if (trial % 7 == 0) {
            const Vec3 shift = random_point(rng, 0.5);
            b = {a[0] + shift, a[1] + shift, a[2] + shift};
        } else if (trial % 11 == 0) {
            b[0] = a[1];
        }
        const double exact = triangle_distance(a, b);
        BOOST_TEST(exact == triangle_distance(b, a), boost::test_tools::tolerance(1e-12));
        const int n = 120;
        const double sampled = sampled_distance(a, b, n);
        const double spacing = std::max(longest_edge(a), longest_edge(b)) / n;
        BOOST_TEST(exact <= sampled + 1e-12);
        BOOST_TEST(sampled - exact <= spacing);
        touching += exact == 0.0;
    }
    BOOST_TEST(touching > 20);  // crossing pairs were among them
    // One that pierces another through its face: no edge pair or corner is near the crossing.
    const Triangle flat = {Vec3(-1, -1, 0), Vec3(1, -1, 0), Vec3(0, 1, 0)};
    const Triangle needle = {Vec3(0, 0, -1), Vec3(0.01, 0, 1), Vec3(-0.01, 0.01, 1)};
    BOOST_TEST(triangle_distance(flat, needle) == 0.0);
    BOOST_TEST(triangle_distance(needle, flat) == 0.0);
    // Lifted just above it: the corners at z = -1 become z = 1e-3.
    const Triangle above = {Vec3(0, 0, 1e-3), Vec3(0.01, 0, 1), Vec3(-0.01, 0.01, 1)};
    BOOST_TEST(triangle_distance(flat, above) == 1e-3, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(tree_distance_is_the_least_pair_and_respects_the_cutoff) {
    std::mt19937 rng(3);
    auto soup = [&](int count, double spread) {
        std::vector<Triangle> out;
        for (int k = 0; k < count; k++) {
            out.push_back(random_triangle(rng, random_point(rng, spread), 0.05));
        }
        return out;
    };
    for (int trial = 0; trial < 40; trial++) {
        const std::vector<Triangle> a = soup(1 + trial * 3, 0.3), b = soup(2 + trial * 2, 0.3);
        Transform pose(
            Eigen::AngleAxisd(0.3 * trial, random_point(rng, 1.0).normalized()).toRotationMatrix(),
            random_point(rng, trial % 2 ? 0.2 : 1.0));
        double brute = std::numeric_limits<double>::infinity();
        for (const Triangle& ta : a) {
            for (const Triangle& tb : b) {
                brute = std::min(brute, triangle_distance(ta, {pose.act(tb[0]), pose.act(tb[1]),
                                                               pose.act(tb[2])}));
            }
        }
        const TriangleTree ta(a), tb(b);
        BOOST_TEST(ta.size() == static_cast<int>(a.size()));
        BOOST_TEST(ta.distance(tb, pose) == brute, boost::test_tools::tolerance(1e-12));
        BOOST_TEST(tb.distance(ta, pose.inverse()) == brute, boost::test_tools::tolerance(1e-12));
        for (const double cutoff : {0.5 * brute, brute + 0.01, -1.0}) {
            BOOST_TEST(ta.distance(tb, pose, cutoff) == std::min(brute, cutoff),
                       boost::test_tools::tolerance(1e-12));
        }
    }
    const TriangleTree empty, one(soup(1, 0.1));
    BOOST_TEST(empty.distance(one, Transform()) == std::numeric_limits<double>::infinity());
    BOOST_TEST(one.distance(empty, Transform(), 0.2) == 0.2);
    std::vector<Triangle> bad = soup(3, 0.1);
    bad[2][1](0) = std::numeric_limits<double>::quiet_NaN();
    try {
        TriangleTree tree(bad);
        BOOST_FAIL("a corner that is not finite was accepted");
    } catch (const RaptorError& e) {
        BOOST_TEST(std::string(e.what()).find("triangle 2") != std::string::npos);
    }
}

BOOST_AUTO_TEST_CASE(tree_distance_between_two_panda_links_matches_brute_force) {
    // The benchmark Panda's link5 and hand meshes (300 and 200 triangles) at poses from far to
    // touching: the tree skips most pairs and finds the least of all 60,000.
    const std::string dir = std::string(RAPTOR_MBM_DIR) + "/panda/meshes/collision/";
    auto triangles_of = [&](const std::string& file) {
        const std::vector<float> f = read_mesh(dir + file, Vec3::Ones());
        std::vector<Triangle> out;
        for (size_t k = 0; k + 8 < f.size(); k += 9) {
            out.push_back({Vec3(f[k], f[k + 1], f[k + 2]), Vec3(f[k + 3], f[k + 4], f[k + 5]),
                           Vec3(f[k + 6], f[k + 7], f[k + 8])});
        }
        return out;
    };
    const std::vector<Triangle> link5 = triangles_of("link5.obj"), hand = triangles_of("hand.obj");
    const TriangleTree t5(link5), th(hand);
    std::mt19937 rng(17);
    int touching = 0;
    for (int trial = 0; trial < 12; trial++) {
        const Transform pose(
            Eigen::AngleAxisd(0.5 * trial, random_point(rng, 1.0).normalized()).toRotationMatrix(),
            random_point(rng, 0.05 + 0.02 * trial));
        double brute = std::numeric_limits<double>::infinity();
        for (const Triangle& a : link5) {
            for (const Triangle& b : hand) {
                brute = std::min(
                    brute, triangle_distance(a, {pose.act(b[0]), pose.act(b[1]), pose.act(b[2])}));
            }
        }
        BOOST_TEST(t5.distance(th, pose) == brute, boost::test_tools::tolerance(1e-12));
        touching += brute == 0.0;
    }
    BOOST_TEST(touching > 0);
    BOOST_TEST(touching < 12);
}

BOOST_AUTO_TEST_SUITE_END()
