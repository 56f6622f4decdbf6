#include "Rnea.h"

#include <boost/test/unit_test.hpp>

#include "DynamicsFixtures.h"
#include "FiniteDifference.h"
#include "JointTransforms.h"
#include "RneaDerivatives.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_Rnea)

using namespace RAPTOR;

namespace {

const double g = 9.81;

std::string one_joint_urdf(const std::string& type, const std::string& axis,
                           const std::string& origin_rpy, const std::string& com, double mass,
                           const std::string& dynamics = "") {
    return "<?xml version=\"1.0\"?><robot name=\"one_joint\"><link name=\"base\"/>"
           "<joint name=\"j\" type=\"" +
           type + "\"><origin xyz=\"0 0 0\" rpy=\"" + origin_rpy +
           "\"/><parent link=\"base\"/><child link=\"body\"/><axis xyz=\"" + axis +
           "\"/><limit lower=\"-3\" upper=\"3\" effort=\"100\" velocity=\"10\"/>" + dynamics +
           "</joint><link name=\"body\"><inertial><origin xyz=\"" + com + "\"/><mass value=\"" +
           std::to_string(mass) +
           "\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"0.015\"/>"
           "</inertial></link></robot>";
}

/// M(q) column by column from RNEA itself: tau is linear in a.
MatX mass_matrix(Rnea& rnea, const VecX& q) {
    const int n = static_cast<int>(q.size());
    const VecX zero = VecX::Zero(n);
    rnea.compute(q, zero, zero);
    const VecX bias = rnea.tau;
    MatX M(n, n);
    for (int k = 0; k < n; k++) {
        rnea.compute(q, zero, VecX::Unit(n, k));
        M.col(k) = rnea.tau - bias;
    }
    return M;
}

double potential_energy(const Model& model, const VecX& q) {
    std::vector<Transform> X;
    compute_body_poses(model, q, X);
    double U = 0.0;
    for (int i = 0; i < model.nv(); i++) {
        U -= model.inertias()[i].mass * model.gravity().dot(X[i].act(model.inertias()[i].com));
    }
    return U;
}

std::vector<std::shared_ptr<const Model>> property_models() {
    return {test::kinova(), test::tree_robot(),
            test::load(test::write_urdf("rnea_properties_chain", test::random_chain_urdf(21, 6)))};
}

}  // namespace

BOOST_AUTO_TEST_CASE(pendulum_closed_form) {
    // Arm along x, swinging about y: height -l sin q, so tau_g = -m g l cos q.
    const double m = 1.7, l = 0.4, d = 0.3, f = 0.2, Ia = 0.05;
    const auto model = std::make_shared<const Model>(
        Model::from_urdf(
            test::write_urdf("pendulum",
                             one_joint_urdf("revolute", "0 1 0", "0 0 0", "0.4 0 0", m,
                                            "<dynamics damping=\"0.3\" friction=\"0.2\"/>")))
            .with_armature(VecX::Constant(1, Ia)));
    Rnea rnea(model);
    std::mt19937 rng(1);
    for (int trial = 0; trial < 10; trial++) {
        const VecX q = test::random_state(1, rng, 3), v = test::random_state(1, rng, 2),
                   a = test::random_state(1, rng, 5);
        rnea.compute(q, v, a);
        const double expected =
            (0.02 + m * l * l + Ia) * a(0) - m * g * l * std::cos(q(0)) + d * v(0) + f * sign(v(0));
        BOOST_TEST(std::abs(rnea.tau(0) - expected) < 1e-12);
    }
}

BOOST_AUTO_TEST_CASE(planar_two_link_closed_form) {
    const double m1 = 1.3, m2 = 0.8, l1 = 0.5, lc1 = 0.22, lc2 = 0.17, I1 = 0.03, I2 = 0.02;
    const std::string urdf =
        "<?xml version=\"1.0\"?><robot name=\"two_link\"><link name=\"base\"/>"
        "<joint name=\"j1\" type=\"continuous\"><parent link=\"base\"/><child link=\"l1\"/><axis "
        "xyz=\"0 0 1\"/></joint>"
        "<link name=\"l1\"><inertial><origin xyz=\"0.22 0 0\"/><mass value=\"1.3\"/>"
        "<inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.025\" iyz=\"0\" "
        "izz=\"0.03\"/></inertial></link>"
        "<joint name=\"j2\" type=\"continuous\"><origin xyz=\"0.5 0 0\"/><parent "
        "link=\"l1\"/><child link=\"l2\"/>"
        "<axis xyz=\"0 0 1\"/></joint>"
        "<link name=\"l2\"><inertial><origin xyz=\"0.17 0 0\"/><mass value=\"0.8\"/>"
        "<inertia ixx=\"0.005\" ixy=\"0\" ixz=\"0\" iyy=\"0.018\" iyz=\"0\" "
        "izz=\"0.02\"/></inertial></link></robot>";
    // Gravity along -y, in the plane of motion.
    const auto model =
        std::make_shared<const Model>(Model::from_urdf(test::write_urdf("two_link", urdf))
                                          .with_gravity(Eigen::Vector3d(0, -g, 0)));
    Rnea rnea(model);
    std::mt19937 rng(2);
    for (int trial = 0; trial < 10; trial++) {
        const VecX q = test::random_state(2, rng, 3), v = test::random_state(2, rng, 2),
                   a = test::random_state(2, rng, 5);
        const double c1 = std::cos(q(0)), c2 = std::cos(q(1)), s2 = std::sin(q(1)),
                     c12 = std::cos(q(0) + q(1));
        const double M11 =
            I1 + I2 + m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * c2);
        const double M12 = I2 + m2 * (lc2 * lc2 + l1 * lc2 * c2);
        const double M22 = I2 + m2 * lc2 * lc2;
        const double h = -m2 * l1 * lc2 * s2;
        const double g1 = (m1 * lc1 + m2 * l1) * g * c1 + m2 * lc2 * g * c12;
        const double g2 = m2 * lc2 * g * c12;
        const double tau1 = M11 * a(0) + M12 * a(1) + h * v(1) * v(1) + 2 * h * v(0) * v(1) + g1;
        const double tau2 = M12 * a(0) + M22 * a(1) - h * v(0) * v(0) + g2;
        rnea.compute(q, v, a);
        BOOST_TEST(std::abs(rnea.tau(0) - tau1) < 1e-12);
        BOOST_TEST(std::abs(rnea.tau(1) - tau2) < 1e-12);
    }
}

BOOST_AUTO_TEST_CASE(prismatic_joint_closed_form) {
    // A slider along a tilted axis: tau = m (a - g . u_world), whatever the position.
    const double m = 2.5;
    const auto model = test::load(test::write_urdf(
        "prismatic", one_joint_urdf("prismatic", "0 0.6 0.8", "0.4 -0.3 0.2", "0.1 0.2 0", m)));
    const Eigen::Vector3d u = rpy_to_rotation(0.4, -0.3, 0.2) * Eigen::Vector3d(0, 0.6, 0.8);
    Rnea rnea(model);
    std::mt19937 rng(3);
    for (int trial = 0; trial < 10; trial++) {
        const VecX q = test::random_state(1, rng, 1), v = test::random_state(1, rng, 2),
                   a = test::random_state(1, rng, 5);
        rnea.compute(q, v, a);
        BOOST_TEST(std::abs(rnea.tau(0) - m * (a(0) - Eigen::Vector3d(0, 0, -g).dot(u))) < 1e-12);
    }
}

BOOST_AUTO_TEST_CASE(tilted_axis_closed_form) {
    // Rotation about a unit axis u: M = u^T I_c u + m |u x c|^2 (constant), tau_g = -m g . (u x R
    // c).
    const double m = 1.2;
    const Eigen::Vector3d u = Eigen::Vector3d(1, 2, 2) / 3.0, c(0.3, -0.1, 0.2);
    const auto model = test::load(test::write_urdf(
        "tilted", one_joint_urdf("revolute", "1 2 2", "0 0 0", "0.3 -0.1 0.2", m)));
    const Eigen::Matrix3d Ic = Eigen::Vector3d(0.01, 0.02, 0.015).asDiagonal();
    const double M = u.dot(Ic * u) + m * u.cross(c).squaredNorm();
    Rnea rnea(model);
    std::mt19937 rng(4);
    for (int trial = 0; trial < 10; trial++) {
        const VecX q = test::random_state(1, rng, 3), v = test::random_state(1, rng, 2),
                   a = test::random_state(1, rng, 5);
        const Eigen::Vector3d r = Eigen::AngleAxisd(q(0), u) * c;
        rnea.compute(q, v, a);
        BOOST_TEST(std::abs(rnea.tau(0) -
                            (M * a(0) - m * Eigen::Vector3d(0, 0, -g).dot(u.cross(r)))) < 1e-12);
    }
}

BOOST_AUTO_TEST_CASE(mass_matrix_properties) {
    for (const auto& model : property_models()) {
        Rnea rnea(model);
        RneaDerivatives derivatives(model);
        std::mt19937 rng(5);
        const int n = model->nv();
        for (int trial = 0; trial < 5; trial++) {
            const VecX q = test::random_state(n, rng, 3), v = test::random_state(n, rng, 2);
            const MatX M = mass_matrix(rnea, q);
            BOOST_TEST((M - M.transpose()).cwiseAbs().maxCoeff() < 1e-12);
            BOOST_TEST(Eigen::SelfAdjointEigenSolver<MatX>(M).eigenvalues().minCoeff() > 0.0);
            derivatives.compute(q, v, VecX::Zero(n));
            BOOST_TEST((derivatives.dtau_da - M).cwiseAbs().maxCoeff() < 1e-12);
        }
    }
}

BOOST_AUTO_TEST_CASE(power_balance_mdot_minus_2c) {
    // v^T (Mdot - 2 C) v = 0 (kinetic energy balance), with C v = tau(q, v, 0) - tau(q, 0, 0)
    // less damping and friction, and Mdot = dM/dq . v by central differences.
    for (const auto& model : property_models()) {
        Rnea rnea(model);
        std::mt19937 rng(6);
        const int n = model->nv();
        for (int trial = 0; trial < 5; trial++) {
            const VecX q = test::random_state(n, rng, 3), v = test::random_state(n, rng, 2);
            const double h = 1e-6;
            const MatX Mdot =
                (mass_matrix(rnea, q + h * v) - mass_matrix(rnea, q - h * v)) / (2 * h);
            rnea.compute(q, VecX::Zero(n), VecX::Zero(n));
            const VecX gravity = rnea.tau;
            rnea.compute(q, v, VecX::Zero(n));
            // Damping and friction dissipate: take them out of the velocity terms.
            VecX Cv = rnea.tau - gravity;
            for (int i = 0; i < n; i++) {
                Cv(i) -= model->damping()(i) * v(i) + model->friction()(i) * sign(v(i));
            }
            const double vMv = v.dot(Mdot * v), vCv = v.dot(Cv);
            BOOST_TEST(std::abs(vMv - 2 * vCv) < 1e-6 * std::max(1.0, std::abs(vMv)));
        }
    }
}

BOOST_AUTO_TEST_CASE(gravity_is_the_gradient_of_potential_energy) {
    for (const auto& model : property_models()) {
        Rnea rnea(model);
        std::mt19937 rng(7);
        const int n = model->nv();
        for (int trial = 0; trial < 5; trial++) {
            const VecX q = test::random_state(n, rng, 3);
            rnea.compute(q, VecX::Zero(n), VecX::Zero(n));
            const MatX grad = central_difference_jacobian(
                [&](const VecX& x) { return VecX::Constant(1, potential_energy(*model, x)); }, q);
            BOOST_TEST(relative_max_error(rnea.tau.transpose(), grad) < 1e-8);
        }
    }
}

BOOST_AUTO_TEST_CASE(wrong_sizes_raise) {
    Rnea rnea(test::kinova());
    BOOST_CHECK_THROW(rnea.compute(VecX::Zero(7), VecX::Zero(6), VecX::Zero(7)), RaptorError);
    try {
        rnea.compute(VecX::Zero(8), VecX::Zero(7), VecX::Zero(7));
    } catch (const RaptorError& e) {
        BOOST_TEST(std::string(e.what()) == "Rnea::compute: q has size 8, expected 7");
    }
}

BOOST_AUTO_TEST_SUITE_END()
