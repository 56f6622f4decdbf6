// Robots/kinova-gen3/gen3_planning.json (what the Python module's raptor.kinova reads from the
// installed robot descriptions) holds the same figures as the C++ examples' headers.
#include <yaml-cpp/yaml.h>

#include <boost/test/unit_test.hpp>
#include <cmath>
#include <limits>

#include "DataPaths.h"
#include "KinovaCollisionSpheres.h"
#include "KinovaConstants.h"
#include "KinovaTrajectoryOptimizer.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_KinovaData)

using namespace RAPTOR;

namespace {

YAML::Node data() {
    return YAML::LoadFile(robots_directory() + "/kinova-gen3/gen3_planning.json");
}

/// JSON has no infinity: the file writes "inf" / "-inf".
double number(const YAML::Node& node) {
    const std::string text = node.as<std::string>();
    if (text == "inf") {
        return std::numeric_limits<double>::infinity();
    }
    if (text == "-inf") {
        return -std::numeric_limits<double>::infinity();
    }
    return node.as<double>();
}

VecX vector(const YAML::Node& node) {
    VecX v(node.size());
    for (size_t i = 0; i < node.size(); i++) {
        v(i) = number(node[i]);
    }
    return v;
}

void check_equal(const YAML::Node& node, const double (&expected)[Kinova::NUM_JOINTS]) {
    const VecX v = vector(node);
    BOOST_TEST_REQUIRE(v.size() == Kinova::NUM_JOINTS);
    for (int j = 0; j < Kinova::NUM_JOINTS; j++) {
        BOOST_TEST(v(j) == expected[j]);
    }
}

}  // namespace

BOOST_AUTO_TEST_CASE(limits_are_the_headers) {
    const YAML::Node limits = data()["user_guide_limits"];
    check_equal(limits["position_lower"], Kinova::JOINT_LIMITS_LOWER);
    check_equal(limits["position_upper"], Kinova::JOINT_LIMITS_UPPER);
    check_equal(limits["velocity"], Kinova::VELOCITY_LIMITS);
    check_equal(limits["acceleration"], Kinova::ACCELERATION_LIMITS);
    check_equal(limits["torque"], Kinova::TORQUE_LIMITS);
}

BOOST_AUTO_TEST_CASE(collision_spheres_are_the_headers) {
    const YAML::Node spheres = data()["collision_spheres"];
    const auto expected = Kinova::collision_spheres();
    BOOST_TEST_REQUIRE(spheres.size() == expected.size());
    for (size_t s = 0; s < expected.size(); s++) {
        BOOST_TEST(spheres[s]["name"].as<std::string>() == expected[s].name);
        BOOST_TEST(spheres[s]["frame"].as<std::string>() == expected[s].frame);
        BOOST_TEST(number(spheres[s]["radius"]) == expected[s].radius);
        BOOST_TEST((vector(spheres[s]["center"]) - expected[s].center).norm() == 0.0);
    }
}

BOOST_AUTO_TEST_CASE(example_scene_is_the_main_example) {
    const YAML::Node scene = data()["example_scene"];
    const auto expected = Kinova::TrajectoryTask::default_scene();
    BOOST_TEST((vector(scene["q0"]) - expected.q0).norm() == 0.0);
    BOOST_TEST((vector(scene["q_d0"]) - expected.q_d0).norm() == 0.0);
    BOOST_TEST((vector(scene["q_dd0"]) - expected.q_dd0).norm() == 0.0);
    BOOST_TEST((vector(scene["q_goal"]) - expected.q_goal).norm() == 0.0);
    BOOST_TEST(number(scene["T"]) == expected.T);
    BOOST_TEST(scene["N"].as<int>() == expected.N);
    BOOST_TEST(number(scene["safety_margin"]) == expected.safety_margin);
    BOOST_TEST_REQUIRE(scene["boxes"].size() == expected.boxes.size());
    for (size_t b = 0; b < expected.boxes.size(); b++) {
        const YAML::Node box = scene["boxes"][b];
        BOOST_TEST(box["name"].as<std::string>() == expected.boxes[b].name);
        BOOST_TEST((vector(box["center"]) - expected.boxes[b].center).norm() == 0.0);
        BOOST_TEST((vector(box["half_sizes"]) - expected.boxes[b].half_sizes).norm() == 0.0);
        for (int r = 0; r < 3; r++) {
            const VecX row = vector(box["rotation"][r]);
            BOOST_TEST((row.transpose() - expected.boxes[b].rotation.row(r)).norm() == 0.0);
        }
    }
}

BOOST_AUTO_TEST_SUITE_END()
