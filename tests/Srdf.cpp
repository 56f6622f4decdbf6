#include "Srdf.h"

#include <boost/test/unit_test.hpp>

#include "CollisionAvoidance.h"
#include "CollisionGeometry.h"
#include "Polynomial.h"
#include "RaptorError.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_Srdf)

using namespace RAPTOR;

namespace {

const std::string kPanda = std::string(RAPTOR_MBM_DIR) + "/panda/";

void check_refused(const std::string& text, const std::vector<std::string>& pieces) {
    try {
        parse_srdf(text, "bad.srdf");
        BOOST_ERROR("accepted: " << text);
    } catch (const RaptorError& e) {
        for (const std::string& piece : pieces) {
            BOOST_TEST(std::string(e.what()).find(piece) != std::string::npos,
                       "'" << piece << "' not in: " << e.what());
        }
    }
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_benchmark_panda_srdf) {
    const Srdf srdf = read_srdf(kPanda + "panda.srdf");
    BOOST_TEST(srdf.robot_name == "panda");
    BOOST_TEST(srdf.disabled_collisions.size() == 34);  // its 34 <disable_collisions>, all distinct
    BOOST_TEST(srdf.disabled_collisions.allowed("panda_link3", "panda_link5"));  // "Never"
    BOOST_TEST(srdf.disabled_collisions.allowed("panda_link5", "panda_link4"));  // "Adjacent"
    BOOST_TEST(!srdf.disabled_collisions.allowed("panda_link5", "panda_link7"));
    BOOST_TEST(!srdf.disabled_collisions.allowed("panda_link1", "panda_hand"));
    BOOST_TEST(srdf.group_states.at("panda_arm/ready").at("panda_joint4") == -2.356);
    BOOST_TEST(srdf.chains.at("panda_arm").second == "panda_link8");

    ModelOptions options;
    options.accept_inconsistent_inertia = true;
    options.print_warnings = false;
    const auto model =
        std::make_shared<const Model>(Model::from_urdf(kPanda + "panda_spherized.urdf", options));
    srdf.check_links(*model);

    // Self-collision rows of the spherized Panda: exactly the sphere pairs on link pairs the SRDF
    // leaves checked (and on different bodies).
    SphereCoverSettings cover;
    cover.print_warnings = false;
    const std::vector<CollisionSphere> spheres = collision_spheres_from_urdf(*model, cover).spheres;
    BOOST_TEST_REQUIRE(!spheres.empty());
    CollisionSettings settings;
    settings.self_collision = true;
    settings.skip_adjacent_bodies = false;
    settings.allowed = srdf.disabled_collisions;
    const auto pairs = CollisionAvoidance::self_pairs(*model, spheres, settings);
    int expected = 0;
    for (size_t a = 0; a < spheres.size(); a++) {
        for (size_t b = a + 1; b < spheres.size(); b++) {
            const int body_a = model->frames()[model->frame_id(spheres[a].frame)].body;
            const int body_b = model->frames()[model->frame_id(spheres[b].frame)].body;
            if (body_a != body_b &&
                !srdf.disabled_collisions.allowed(spheres[a].frame, spheres[b].frame)) {
                expected++;
            }
        }
    }
    BOOST_TEST(static_cast<int>(pairs.size()) == expected);
    BOOST_TEST(expected > 0);
    bool link5_link7 = false;
    for (const auto& [a, b] : pairs) {
        BOOST_TEST(!srdf.disabled_collisions.allowed(spheres[a].frame, spheres[b].frame));
        link5_link7 = link5_link7 ||
                      (spheres[a].frame == "panda_link5" && spheres[b].frame == "panda_link7") ||
                      (spheres[a].frame == "panda_link7" && spheres[b].frame == "panda_link5");
    }
    BOOST_TEST(link5_link7);  // the pair the benchmark's README warns about is checked
    auto traj = std::make_shared<Polynomial>(1.0, 2, 7, Chebyshev, 3);
    CollisionAvoidance rows(model, traj, spheres, Obstacles(), settings);
    BOOST_TEST(rows.m == 2 * expected);
}

BOOST_AUTO_TEST_CASE(bad_srdfs_are_refused) {
    check_refused("<robot><disable_collisions link1=\"a\"/></robot>",
                  {"bad.srdf:1", "<disable_collisions>", "link2"});
    check_refused("<robot", {"bad.srdf", "not valid XML"});
    check_refused("<robotx/>", {"expected a <robot> root"});
    check_refused(
        "<robot><group_state group=\"g\" name=\"s\"><joint name=\"j\" value=\"1x\"/>"
        "</group_state></robot>",
        {"joint 'j' value '1x' is not a finite number"});
    const Srdf other = parse_srdf(
        "<robot name=\"r\"><disable_collisions link1=\"elbow\" link2=\"panda_link1\"/></robot>",
        "other.srdf");
    ModelOptions options;
    options.accept_inconsistent_inertia = true;
    options.print_warnings = false;
    const Model model = Model::from_urdf(kPanda + "panda.urdf", options);
    try {
        other.check_links(model);
        BOOST_ERROR("an SRDF naming an unknown link was accepted");
    } catch (const RaptorError& e) {
        BOOST_TEST(std::string(e.what()).find("other.srdf") != std::string::npos);
        BOOST_TEST(std::string(e.what()).find("'elbow'") != std::string::npos);
    }
    BOOST_CHECK_THROW(read_srdf("/no/such.srdf"), RaptorError);
}

BOOST_AUTO_TEST_SUITE_END()
