// The trajectory viewer page in a real browser: headless Chromium loads the page from disk,
// the page shows a given sample and writes back the poses its scene objects hold, and they
// must equal RAPTOR's forward kinematics at that time (1e-9); a screenshot must show the robot
// (pixels of its colour in the middle of the 3D view, tests/viewer/check_screenshot.py).
// Mesh files: resolved and drawn (STL), or a warning in the page and a capsule, never a blank
// page. Without Chromium the browser cases say so and pass (the CI machine has it).
#include "TrajectoryViewer.h"

#include <boost/test/unit_test.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ArmourBezierCurves.h"
#include "DynamicsFixtures.h"
#include "FrameKinematics.h"
#include "KinovaCollisionSpheres.h"
#include "MeshFiles.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_Viewer)

using namespace RAPTOR;
namespace fs = std::filesystem;

namespace {

const fs::path kWork = fs::path(RAPTOR_TEST_OUTPUT_DIR) / "viewer";

std::string run(const std::string& command) {
    std::string out;
    FILE* pipe = popen(command.c_str(), "r");
    if (pipe == nullptr) {
        return out;
    }
    char buffer[4096];
    size_t n;
    while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0) {
        out.append(buffer, n);
    }
    pclose(pipe);
    return out;
}

bool have_chromium() {
    return std::string(RAPTOR_CHROMIUM).size() > 0 && fs::exists(RAPTOR_CHROMIUM);
}

/// Chromium as the machine's probe runs it: headless, no sandbox (root), software WebGL, no
/// network chatter; a fresh profile each time.
std::string chromium(const std::string& arguments) {
    static int profile = 0;
    const fs::path dir = kWork / ("profile_" + std::to_string(profile++));
    return run("timeout 120 " + std::string(RAPTOR_CHROMIUM) +
               " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
               " --disable-background-networking --disable-component-update --disable-sync"
               " --enable-unsafe-swiftshader --use-angle=swiftshader --virtual-time-budget=8000"
               " --user-data-dir=" +
               dir.string() + " " + arguments + " 2>/dev/null");
}

/// The Gen3 moving to a configuration (Armour, from rest), 201 uniform samples, around a box.
ViewerScene gen3_scene() {
    ViewerScene scene;
    scene.model = test::kinova();
    scene.spheres = Kinova::collision_spheres();
    BoxObstacle wall;
    wall.name = "wall";
    wall.center = Eigen::Vector3d(0.45, -0.2, 0.15);
    wall.half_sizes = Eigen::Vector3d(0.12, 0.03, 0.2);
    scene.boxes = {wall};
    scene.end_effector = "end_effector_link";
    scene.title = "viewer test";
    return scene;
}

const VecX& q0() {
    static const VecX q = (VecX(7) << 0.0, 0.8, 0.0, 1.5, 0.0, 0.8, 0.0).finished();
    return q;
}

ViewerSamples gen3_samples() {
    ArmourBezierCurves traj(1.0, 201, 7, Uniform, q0(), VecX::Zero(7), VecX::Zero(7));
    const VecX goal = (VecX(7) << 0.9, 0.6, 0.3, 1.2, -0.4, 1.0, 0.5).finished();
    return sample_trajectory(traj, goal);
}

std::string probe_block(const std::string& dom) {
    const std::string open = "<pre id=\"probe\">", close = "</pre>";
    const size_t a = dom.find(open);
    if (a == std::string::npos) {
        return "";
    }
    const size_t b = dom.find(close, a);
    return dom.substr(a + open.size(), b - a - open.size());
}

}  // namespace

BOOST_AUTO_TEST_CASE(stl_files_and_mesh_uris) {
    fs::create_directories(kWork / "pkg" / "demo_description" / "meshes");
    // A binary STL with one triangle, and an ASCII one with two.
    const fs::path binary = kWork / "pkg" / "demo_description" / "meshes" / "one.stl";
    {
        std::ofstream out(binary, std::ios::binary);
        const char header[80] = {};
        out.write(header, 80);
        const uint32_t count = 1;
        out.write(reinterpret_cast<const char*>(&count), 4);
        const float tri[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 2, 0};
        out.write(reinterpret_cast<const char*>(tri), 48);
        const uint16_t attribute = 0;
        out.write(reinterpret_cast<const char*>(&attribute), 2);
    }
    const std::vector<float> one = read_stl(binary.string(), Eigen::Vector3d(2, 3, 4));
    BOOST_TEST(one.size() == 9u);
    BOOST_TEST(one[3] == 2.0f);  // x of the second vertex, scaled by 2
    BOOST_TEST(one[7] == 6.0f);  // y of the third, scaled by 3
    const fs::path ascii = kWork / "two.stl";
    std::ofstream(ascii)
        << "solid two\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
           "vertex 0 1 0\nendloop\nendfacet\nfacet normal 0 0 1\nouter loop\n"
           "vertex 1 1 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid\n";
    BOOST_TEST(read_stl(ascii.string()).size() == 18u);
    std::ofstream(kWork / "bad.stl") << "this is not a mesh";
    BOOST_CHECK_THROW(read_stl((kWork / "bad.stl").string()), RaptorError);
    BOOST_CHECK_THROW(read_stl((kWork / "missing.stl").string()), RaptorError);

    const std::string urdf = (kWork / "robot.urdf").string();
    BOOST_TEST(resolve_mesh_uri("package://demo_description/meshes/one.stl", urdf,
                                {(kWork / "pkg").string()}) == binary.string());
    BOOST_TEST(resolve_mesh_uri("file://" + binary.string(), urdf, {}) == binary.string());
    BOOST_TEST(resolve_mesh_uri("two.stl", urdf, {}) == ascii.string());
    std::string tried;
    BOOST_TEST(resolve_mesh_uri("package://nothing/x.stl", urdf, {"/no/such"}, &tried).empty());
    BOOST_TEST(tried.find("/no/such/nothing/x.stl") != std::string::npos, tried);
}

BOOST_AUTO_TEST_CASE(bad_input_is_a_clear_error) {
    ViewerScene scene = gen3_scene();
    ViewerSamples samples = gen3_samples();
    samples.q[3].resize(6);
    BOOST_CHECK_THROW(write_trajectory_html((kWork / "x.html").string(), scene, samples),
                      RaptorError);
    samples = gen3_samples();
    scene.end_effector = "no_such_frame";
    BOOST_CHECK_THROW(write_trajectory_html((kWork / "x.html").string(), scene, samples),
                      RaptorError);
}

BOOST_AUTO_TEST_CASE(the_browser_shows_our_forward_kinematics) {
    fs::create_directories(kWork);
    const std::string page = (kWork / "trajectory.html").string();
    const ViewerSamples samples = gen3_samples();
    const ViewerResult result = write_trajectory_html(page, gen3_scene(), samples);
    if (!trajectory_viewer_available()) {
        BOOST_TEST_MESSAGE("three.js (libjs-three) missing: " << result.skipped);
        BOOST_TEST(!result.written);
        return;
    }
    BOOST_REQUIRE(result.written);
    BOOST_TEST(result.warnings.empty());
    if (!have_chromium()) {
        BOOST_TEST_MESSAGE("Chromium is not installed: the browser checks are skipped");
        return;
    }
    const auto model = test::kinova();
    for (int sample : {0, 77, 200}) {
        const std::string dom =
            chromium("--dump-dom \"file://" + page + "#probe=" + std::to_string(sample) + "\"");
        BOOST_REQUIRE_MESSAGE(dom.find("<title>ready: viewer test</title>") != std::string::npos,
                              "the page did not signal ready");
        std::istringstream probe(probe_block(dom));
        std::string word;
        int shown = -1;
        double t = 0;
        probe >> word >> shown >> word >> t;
        BOOST_TEST(shown == sample);
        BOOST_TEST(t == samples.t(sample));
        int frames = 0;
        double worst = 0.0;
        std::string name;
        while (probe >> name) {
            Eigen::Vector3d p;
            double qx, qy, qz, qw;
            probe >> p.x() >> p.y() >> p.z() >> qx >> qy >> qz >> qw;
            FrameKinematics fk(model, name);
            fk.compute(samples.q[sample], false);
            const Eigen::Matrix3d R =
                Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
            worst = std::max({worst, (p - fk.position).cwiseAbs().maxCoeff(),
                              (R - fk.rotation).cwiseAbs().maxCoeff()});
            frames++;
        }
        BOOST_TEST_MESSAGE("sample " << sample << ": " << frames << " frames, largest difference "
                                     << worst);
        BOOST_TEST(frames == static_cast<int>(model->frames().size()));
        BOOST_TEST(worst < 1e-9);
    }
    // A screenshot shows the robot: its colour in the middle of the 3D view (which is the
    // window's left part, 60% of its height, beside a 330 px side panel).
    const std::string png = (kWork / "viewer_screenshot.png").string();
    fs::remove(png);
    chromium("--window-size=1280,900 --screenshot=" + png + " \"file://" + page + "#probe=100\"");
    BOOST_REQUIRE(fs::exists(png));
    const int status = std::system(("/usr/bin/python3 " + std::string(RAPTOR_TEST_SOURCE_DIR) +
                                    "/viewer/check_screenshot.py " + png + " 150 60 800 480 800")
                                       .c_str());
    if (WEXITSTATUS(status) == 77) {
        BOOST_TEST_MESSAGE("python3-pil missing: the screenshot's pixels are not checked");
    } else {
        BOOST_TEST(WEXITSTATUS(status) == 0, "the screenshot does not show the robot");
    }
}

BOOST_AUTO_TEST_CASE(meshes_are_drawn_or_replaced_with_a_warning) {
    // tests/data/with_meshes.urdf names package:// and file:// meshes that do not exist, and
    // a second copy of it here gets one STL that does.
    fs::create_directories(kWork / "pkg" / "some_description" / "meshes");
    fs::copy_file(kWork / "pkg" / "demo_description" / "meshes" / "one.stl",
                  kWork / "pkg" / "some_description" / "meshes" / "forearm.stl",
                  fs::copy_options::overwrite_existing);
    ViewerScene scene;
    scene.model = std::make_shared<const Model>(
        Model::from_urdf(std::string(RAPTOR_TEST_DATA_DIR) + "/with_meshes.urdf"));
    scene.package_dirs = {(kWork / "pkg").string()};
    scene.title = "meshes";
    ViewerSamples samples;
    samples.t = Eigen::Vector2d(0.0, 1.0);
    samples.q = {VecX::Zero(2), VecX::Constant(2, 0.5)};
    if (!trajectory_viewer_available()) {
        return;
    }
    const std::string page = (kWork / "meshes.html").string();
    const ViewerResult result = write_trajectory_html(page, scene, samples);
    BOOST_REQUIRE(result.written);
    // base.stl does not exist; arm.dae is not STL; forearm.stl is found and drawn.
    BOOST_TEST(result.warnings.size() == 2u);
    for (const std::string& w : result.warnings) {
        BOOST_TEST_MESSAGE(w);
        BOOST_TEST((w.find("'base'") != std::string::npos || w.find("'arm'") != std::string::npos));
        BOOST_TEST(w.find("capsule") != std::string::npos);
    }
    std::ifstream in(page);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    BOOST_TEST(text.find("\"kind\":\"mesh\"") != std::string::npos);
    if (have_chromium()) {
        const std::string dom = chromium("--dump-dom \"file://" + page + "#probe=1\"");
        BOOST_TEST(dom.find("<title>ready: meshes</title>") != std::string::npos);
        BOOST_TEST(dom.find("cannot be resolved") != std::string::npos);  // shown in the page
    }
}

BOOST_AUTO_TEST_CASE(urdf_visual_primitives_are_drawn) {
    if (!trajectory_viewer_available()) {
        return;
    }
    fs::create_directories(kWork);
    ViewerScene scene;
    scene.model = std::make_shared<const Model>(
        Model::from_urdf(std::string(RAPTOR_TEST_DATA_DIR) + "/with_visuals.urdf"));
    scene.title = "visuals";
    ViewerSamples samples;
    samples.t = Eigen::Vector3d(0.0, 0.5, 1.0);
    samples.q = {VecX::Zero(2), VecX::Constant(2, 0.4), VecX::Constant(2, 0.8)};
    const std::string page = (kWork / "visuals.html").string();
    const ViewerResult result = write_trajectory_html(page, scene, samples);
    BOOST_REQUIRE(result.written);
    BOOST_TEST(result.warnings.empty());
    std::ifstream in(page);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (const char* kind : {"box", "cylinder", "sphere"}) {
        BOOST_TEST(text.find(std::string("\"kind\":\"") + kind + "\"") != std::string::npos, kind);
    }
    BOOST_TEST(text.find("\"kind\":\"capsule\"") == std::string::npos);  // every link has visuals
    BOOST_TEST(text.find("\"color\":[0.10000000149011612,0.30000001192092896") !=
               std::string::npos);  // the arm's colour (urdfdom keeps floats)
    if (have_chromium()) {
        const std::string dom = chromium("--dump-dom \"file://" + page + "#probe=2\"");
        BOOST_TEST(dom.find("<title>ready: visuals</title>") != std::string::npos);
        BOOST_TEST(probe_block(dom).find("hand ") != std::string::npos);
    }
}

BOOST_AUTO_TEST_SUITE_END()
