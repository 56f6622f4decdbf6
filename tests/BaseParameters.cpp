#include "BaseParameters.h"

#include <boost/test/unit_test.hpp>

#include <fstream>

#include "DynamicsFixtures.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_BaseParameters)

using namespace RAPTOR;

namespace {

const char* kLink =
    "<inertial><origin xyz=\"0.2 0.05 0.01\"/><mass value=\"1.3\"/><inertia ixx=\"0.02\" "
    "ixy=\"0.001\" ixz=\"0\" iyy=\"0.025\" iyz=\"0\" izz=\"0.03\"/></inertial>";

/// n links on parallel z axes, 0.5 m apart along x: a turntable (n = 1) or a planar arm.
std::shared_ptr<const Model> planar_arm(int n, const Eigen::Vector3d& gravity) {
    std::string urdf = "<?xml version=\"1.0\"?><robot name=\"planar_" + std::to_string(n) +
                       "\"><link name=\"l0\"/>";
    for (int i = 1; i <= n; i++) {
        urdf += "<joint name=\"j" + std::to_string(i) + "\" type=\"continuous\"><origin xyz=\"" +
                (i == 1 ? "0" : "0.5") + " 0 0\"/><parent link=\"l" + std::to_string(i - 1) +
                "\"/><child link=\"l" + std::to_string(i) + "\"/><axis xyz=\"0 0 1\"/></joint>" +
                "<link name=\"l" + std::to_string(i) + "\">" + kLink + "</link>";
    }
    urdf += "</robot>";
    const Model model = Model::from_urdf(test::write_urdf("planar_" + std::to_string(n), urdf));
    return std::make_shared<const Model>(model.with_gravity(gravity));
}

}  // namespace

BOOST_AUTO_TEST_CASE(closed_form_counts) {
    // Closed-form counts (Khalil and Dombre 2002, 12.3): one joint-space group (Coulomb,
    // viscous, offset) per joint plus the inertial combinations.
    // Turntable, gravity along the axis: Izz + armature only -> 1 + 3.
    BOOST_TEST(BaseParameters(planar_arm(1, Eigen::Vector3d(0, 0, -9.81))).num_base() == 4);
    // Pendulum, gravity across the axis: Izz + armature, hx, hy -> 3 + 3.
    BOOST_TEST(BaseParameters(planar_arm(1, Eigen::Vector3d(0, -9.81, 0))).num_base() == 6);
    // Planar two-link arm in a vertical plane: ZZ1R (with the armature of joint 1), MX1R, MY1R,
    // ZZ2R, MX2, MY2, the armature of joint 2 -> 7 + 6.
    BOOST_TEST(BaseParameters(planar_arm(2, Eigen::Vector3d(0, -9.81, 0))).num_base() == 13);
    // The same arm lying flat (gravity along the axes): MX1R, MY1R drop out -> 5 + 6.
    BOOST_TEST(BaseParameters(planar_arm(2, Eigen::Vector3d(0, 0, -9.81))).num_base() == 11);
}

BOOST_AUTO_TEST_CASE(base_regressor_reproduces_torques) {
    std::vector<std::shared_ptr<const Model>> models = {
        test::kinova(), test::tree_robot(),
        test::load(std::string(RAPTOR_ROBOTS_DIR) + "/franka-panda/panda_mimic.urdf"),
        test::mimic_tree(7)};
    for (const auto& model : models) {
        const BaseParameters base(model);
        Regressor regressor(model);
        std::mt19937 rng(99);  // states the factorization has not seen
        double worst = 0.0;
        for (int trial = 0; trial < 3; trial++) {
            // Any parameter vector, physical or not: the identity is exact for all.
            const VecX pi = test::random_state(base.num_parameters(), rng, 1.0);
            for (int s = 0; s < 10; s++) {
                regressor.compute(test::random_state(model->nv(), rng, 2.0),
                                  test::random_state(model->nv(), rng, 2.0),
                                  test::random_state(model->nv(), rng, 4.0));
                const VecX full = regressor.Y * pi;
                const VecX reduced = base.base_regressor(regressor.Y) * base.base_parameters(pi);
                worst = std::max(worst, (full - reduced).cwiseAbs().maxCoeff() /
                                            std::max(1.0, full.cwiseAbs().maxCoeff()));
            }
        }
        BOOST_TEST_MESSAGE(model->name() << ": " << base.num_base() << " base of "
                                         << base.num_parameters() << ", |Y pi - Yb pib| " << worst);
        BOOST_TEST(worst < 1e-9, model->name() << ": " << worst);
        // The base regressor has full column rank.
        MatX W(30 * model->nv(), base.num_base());
        for (int s = 0; s < 30; s++) {
            regressor.compute(test::random_state(model->nv(), rng, 2.0),
                              test::random_state(model->nv(), rng, 2.0),
                              test::random_state(model->nv(), rng, 4.0));
            W.middleRows(s * model->nv(), model->nv()) = base.base_regressor(regressor.Y);
        }
        Eigen::JacobiSVD<MatX> svd(W);
        const VecX s = svd.singularValues();
        BOOST_TEST(s(s.size() - 1) > 1e-9 * s(0), model->name());
    }
}

BOOST_AUTO_TEST_CASE(describe_and_errors) {
    const BaseParameters base(planar_arm(2, Eigen::Vector3d(0, -9.81, 0)));
    bool found_grouping = false;
    for (int k = 0; k < base.num_base(); k++) {
        const std::string d = base.describe(k);
        BOOST_TEST_MESSAGE(d);
        // ZZ1R = Izz1 + armature1 + 0.25 m2 (+ the second link's inertia moved to joint 1).
        found_grouping |=
            d.find("l1.Izz") != std::string::npos && d.find("j1.armature") != std::string::npos;
    }
    BOOST_TEST(found_grouping);
    BOOST_CHECK_THROW(base.describe(base.num_base()), RaptorError);
    BOOST_CHECK_THROW(base.base_regressor(MatX::Zero(2, 3)), RaptorError);
    BOOST_CHECK_THROW(BaseParameters(test::kinova(), 0), RaptorError);
}

BOOST_AUTO_TEST_CASE(kinova_gen3_count) {
    // Rule-based count (Khalil and Dombre 2002, 12.3.2) for seven revolute joints with
    // consecutive axes exactly perpendicular and the first one along gravity: each link keeps 7
    // of its 10 inertial parameters (YY, MZ and M group into the link and its parent), the first
    // only ZZ1R (-6); the armature of joint 1 adds to ZZ1R, and that of joint 2 to ZZ2R (axis 2
    // stays perpendicular to the fixed axis 1, so Izz2 sees q2'' alone, as the armature does);
    // those of joints 3-7 stay (+5); the Coulomb, viscous and offset terms (+21):
    // 49 - 6 + 5 + 21 = 69.
    std::ifstream in(std::string(RAPTOR_ROBOTS_DIR) + "/kinova-gen3/gen3.urdf");
    std::string urdf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // The published joint origins round pi and pi/2 (rpy 3.1416, 1.5708: 7e-6 and 3.7e-6 rad
    // off): with those exact the count is 69.
    for (const auto& [rounded, exact] :
         {std::pair<std::string, std::string>{"\"3.1416 ", "\"3.14159265358979 "},
          {"\"1.5708 ", "\"1.5707963267949 "},
          {"\"-1.5708 ", "\"-1.5707963267949 "}}) {
        for (size_t at = urdf.find(rounded); at != std::string::npos;
             at = urdf.find(rounded, at + 1)) {
            urdf.replace(at, rounded.size(), exact);
        }
    }
    const BaseParameters exact(test::load(test::write_urdf("gen3_exact_angles", urdf)));
    BOOST_TEST(exact.num_base() == 69);
    // The published file: the 3.7e-6 rad tilts make three more combinations identifiable in
    // exact arithmetic (72), with singular values 4e-6 .. 6e-7 of the largest (the next is
    // 3e-16): not in practice.
    const BaseParameters published(test::kinova());
    BOOST_TEST(published.num_base() == 72);
}

BOOST_AUTO_TEST_SUITE_END()
