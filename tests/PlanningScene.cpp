#include "PlanningScene.h"

#include <boost/test/unit_test.hpp>

#include <Eigen/Geometry>
#include <filesystem>

#include "RaptorError.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_PlanningScene)

using namespace RAPTOR;

namespace {

const std::string kProblems = RAPTOR_MBM_PROBLEMS;

/// The scene's message must name each of the given pieces.
void check_refused(const std::string& text, const std::vector<std::string>& pieces) {
    try {
        parse_planning_scene(text, "bad_scene.yaml");
        BOOST_ERROR("accepted: " << text);
    } catch (const RaptorError& e) {
        const std::string message = e.what();
        for (const std::string& piece : pieces) {
            BOOST_TEST(message.find(piece) != std::string::npos,
                       "'" << piece << "' not in: " << message);
        }
        BOOST_TEST(message.find("bad_scene.yaml") != std::string::npos, message);
    }
}

const char* const kOneBox = R"(
world:
  collision_objects:
    - id: crate
      primitives:
        - type: %TYPE%
          dimensions: %DIMS%
      primitive_poses:
        - position: [0.5, 0, 0.2]
          orientation: %QUAT%
)";

std::string one_box(const std::string& type, const std::string& dims,
                    const std::string& quat = "[0, 0, 0, 1]") {
    std::string text = kOneBox;
    for (const auto& [key, value] :
         {std::make_pair(std::string("%TYPE%"), type), std::make_pair(std::string("%DIMS%"), dims),
          std::make_pair(std::string("%QUAT%"), quat)}) {
        text.replace(text.find(key), key.size(), value);
    }
    return text;
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_motionbenchmaker_scene) {
    const PlanningScene scene =
        read_planning_scene(kProblems + "/bookshelf_small_panda/scene0001.yaml");
    BOOST_TEST(scene.obstacles.boxes.size() == 4u);
    BOOST_TEST(scene.obstacles.cylinders.size() == 3u);
    BOOST_TEST(scene.obstacles.spheres.empty());
    const CylinderObstacle& can = scene.obstacles.cylinders[0];
    BOOST_TEST(can.name == "Can1");
    BOOST_TEST(can.half_length == 0.07);
    BOOST_TEST(can.radius == 0.03);
    BOOST_TEST(
        (can.center - Eigen::Vector3d(0.2477726773362563, -1.073506349336661, 0.2979866994332424))
            .norm() == 0.0);
    // Orientation [x, y, z, w] = [0, 0, -0.5234, 0.8521]: a turn about z by 2 atan2(z, w).
    const double angle = 2 * std::atan2(-0.5233762232815127, 0.8521017127688338);
    BOOST_TEST(
        (can.rotation - Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix())
            .norm() < 1e-12);
    const BoxObstacle& shelf = scene.obstacles.boxes[0];
    BOOST_TEST(shelf.name == "shelf_bottom");
    BOOST_TEST((shelf.half_sizes - Eigen::Vector3d(0.6, 0.5, 0.02)).norm() < 1e-15);
    // Obstacle ids by Obstacles index: boxes first.
    BOOST_TEST_REQUIRE(scene.object_ids.size() == 7u);
    BOOST_TEST(scene.object_ids[0] == "shelf_bottom");
    BOOST_TEST(scene.object_ids[4] == "Can1");
    // The allowed collision matrix, both orders.
    BOOST_TEST(scene.allowed.allowed("panda_hand", "panda_leftfinger"));
    BOOST_TEST(scene.allowed.allowed("panda_leftfinger", "panda_hand"));
    BOOST_TEST(scene.allowed.allowed("panda_link0", "panda_link1"));
    BOOST_TEST(!scene.allowed.allowed("panda_hand", "panda_link0"));
    BOOST_TEST(scene.allowed.allowed("panda_link1", "panda_link4"));
    BOOST_TEST(!scene.allowed.allowed("panda_link1", "panda_link5"));
    BOOST_TEST(scene.robot_state.at("panda_finger_joint1") == 0.0);
}

BOOST_AUTO_TEST_CASE(every_benchmark_scene_reads) {
    int scenes = 0, cylinders = 0;
    for (const auto& family : std::filesystem::directory_iterator(kProblems)) {
        for (const auto& file : std::filesystem::directory_iterator(family.path())) {
            const std::string name = file.path().filename().string();
            if (name.rfind("scene", 0) != 0) {
                continue;
            }
            const PlanningScene scene = read_planning_scene(file.path().string());
            BOOST_TEST(scene.obstacles.size() > 0, file.path());
            BOOST_TEST(scene.allowed.size() > 0, file.path());
            scene.obstacles.validate(file.path().string());
            cylinders += static_cast<int>(scene.obstacles.cylinders.size());
            scenes++;
        }
    }
    BOOST_TEST(scenes == 420);
    BOOST_TEST(cylinders == 1620);  // grep -c "type: cylinder" over the scenes
}

BOOST_AUTO_TEST_CASE(primitives_poses_and_matrix_forms) {
    // Sphere, MoveIt's numeric types, map-style poses, an object pose composed with its
    // primitives', REMOVE skipped, default entries.
    const std::string text = R"(
name: handmade
world:
  collision_objects:
    - id: ball
      primitives: [{type: sphere, dimensions: [0.1]}]
      primitive_poses: [{position: {x: 1, y: 2, z: 3}, orientation: {x: 0, y: 0, z: 0, w: 1}}]
    - id: rack
      pose: {position: [1, 0, 0], orientation: [0, 0, 0.7071067811865476, 0.7071067811865476]}
      primitives:
        - {type: 1, dimensions: [0.2, 0.4, 0.6]}
        - {type: 3, dimensions: [0.5, 0.05]}
      primitive_poses:
        - {position: [0.5, 0, 0]}
        - {position: [0, 0, 1], orientation: [0, 0, 0, 1]}
    - id: gone
      operation: REMOVE
      primitives: [{type: box, dimensions: [1, 1, 1]}]
      primitive_poses: [{position: [0, 0, 0]}]
allowed_collision_matrix:
  entry_names: [rack, link_a]
  entry_values: [[false, true], [true, false]]
  default_entry_names: [link_b]
  default_entry_values: [true]
)";
    const PlanningScene scene = parse_planning_scene(text);
    BOOST_TEST(scene.name == "handmade");
    BOOST_TEST_REQUIRE(scene.obstacles.size() == 3);
    BOOST_TEST((scene.obstacles.spheres[0].center - Eigen::Vector3d(1, 2, 3)).norm() == 0.0);
    BOOST_TEST(scene.obstacles.spheres[0].radius == 0.1);
    // The box: 0.5 along the object's x, which the object's quarter turn about z sends to +y.
    const BoxObstacle& box = scene.obstacles.boxes[0];
    BOOST_TEST(box.name == "rack[0]");
    BOOST_TEST((box.center - Eigen::Vector3d(1, 0.5, 0)).norm() < 1e-12);
    BOOST_TEST((box.rotation * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm() < 1e-12);
    const CylinderObstacle& cylinder = scene.obstacles.cylinders[0];
    BOOST_TEST(cylinder.name == "rack[1]");
    BOOST_TEST((cylinder.center - Eigen::Vector3d(1, 0, 1)).norm() < 1e-12);
    BOOST_TEST(cylinder.half_length == 0.25);
    BOOST_TEST(cylinder.radius == 0.05);
    // The matrix names the object: both its primitives are allowed against link_a.
    BOOST_TEST(scene.allowed.allowed("link_a", "rack[0]"));
    BOOST_TEST(scene.allowed.allowed("rack[1]", "link_a"));
    BOOST_TEST(!scene.allowed.allowed("link_a", "ball"));
    BOOST_TEST(scene.allowed.allowed("link_b", "ball"));  // a default entry
    BOOST_TEST(scene.allowed.allowed("anything", "link_b"));
    BOOST_TEST((scene.object_ids == std::vector<std::string>{"rack", "ball", "rack"}));
}

BOOST_AUTO_TEST_CASE(bad_scenes_are_refused_naming_what_and_where) {
    BOOST_CHECK_NO_THROW(parse_planning_scene(one_box("box", "[1, 1, 1]")));
    check_refused(one_box("cone", "[1, 1]"),
                  {"world.collision_objects[0] (crate).primitives[0].type", "'cone'"});
    check_refused(one_box("box", "[1, -1, 1]"), {"crate", "dimensions[1]", "-1"});
    check_refused(one_box("box", "[1, 1]"), {"crate", "dimensions", "2 values, expected 3"});
    check_refused(one_box("cylinder", "[0.5, .nan]"), {"crate", "dimensions[1]"});
    check_refused(one_box("sphere", "[1, 2]"), {"crate", "dimensions"});
    check_refused(one_box("box", "[1, 1, 1]", "[0, 0, 0, 2]"), {"crate", "orientation", "norm 2"});
    check_refused(one_box("box", "[1, 1, 1]", "[0, 0, 0]"), {"crate", "orientation"});
    check_refused(one_box("box", "[1, 1, x]"), {"crate", "dimensions[2]", "expected a number"});
    check_refused("world: {collision_objects: [{id: mesh_thing, meshes: [{vertices: []}]}]}",
                  {"mesh_thing", "meshes are not supported"});
    check_refused(
        "world: {collision_objects: [{id: two, primitives: [{type: box, dimensions: [1, 1, 1]}]}]}",
        {"two", "1 primitives but 0 primitive_poses"});
    check_refused("world: {collision_objects: [{primitives: []}]}",
                  {"world.collision_objects[0].id", "missing"});
    check_refused(
        "allowed_collision_matrix: {entry_names: [a, b], entry_values: [[false, true], "
        "[false, false]]}",
        {"allowed_collision_matrix.entry_values", "not symmetric"});
    check_refused("allowed_collision_matrix: {entry_names: [a, b], entry_values: [[false]]}",
                  {"allowed_collision_matrix.entry_values", "2 rows"});
    check_refused("world: [unclosed", {"not valid YAML"});
    check_refused("- a list", {"expected a YAML map"});
    check_refused(
        "world: {collision_objects: [{id: a, primitives: [{type: box, dimensions: [1, "
        "1, 1]}], primitive_poses: [{position: [0, 0, 0]}]}, {id: a, primitives: "
        "[{type: box, dimensions: [1, 1, 1]}], primitive_poses: [{position: [0, 0, "
        "0]}]}]}",
        {"two obstacles are named 'a'"});
    BOOST_CHECK_EXCEPTION(
        read_planning_scene("/no/such/scene.yaml"), RaptorError, [](const RaptorError& e) {
            return std::string(e.what()).find("/no/such/scene.yaml: cannot open") !=
                   std::string::npos;
        });
}

BOOST_AUTO_TEST_SUITE_END()
