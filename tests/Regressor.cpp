#include "Regressor.h"

#include <boost/test/unit_test.hpp>

#include "DynamicsFixtures.h"
#include "Rnea.h"
#include "RneaDerivatives.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_Regressor)

using namespace RAPTOR;

namespace {

/// Every kind of model in the tests: the Gen3, the tree robot, the 8-DOF mimic Panda, random
/// chains with damping and friction, random mimic trees.
std::vector<std::shared_ptr<const Model>> models() {
    std::vector<std::shared_ptr<const Model>> out = {
        test::kinova(), test::tree_robot(),
        test::load(std::string(RAPTOR_ROBOTS_DIR) + "/franka-panda/panda_mimic.urdf")};
    for (unsigned seed : {3u, 4u, 5u}) {
        out.push_back(test::load(test::write_urdf("regressor_chain_" + std::to_string(seed),
                                                  test::random_chain_urdf(seed, 6, true))));
        out.push_back(test::mimic_tree(seed));
    }
    return out;
}

double relative(const VecX& a, const VecX& b) {
    return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

}  // namespace

BOOST_AUTO_TEST_CASE(regressor_times_parameters_is_rnea) {
    for (const auto& model : models()) {
        Regressor regressor(model);
        Rnea rnea(model);
        std::mt19937 rng(11);
        const VecX offsets = test::random_state(model->nv(), rng, 0.5);
        const VecX pi = model_parameters(*model, offsets);
        BOOST_REQUIRE_EQUAL(pi.size(), regressor.num_parameters());
        BOOST_REQUIRE_EQUAL(static_cast<int>(parameter_names(*model).size()),
                            regressor.num_parameters());
        double worst = 0.0;
        for (int trial = 0; trial < 20; trial++) {
            const VecX q = test::random_state(model->nv(), rng, 2.0);
            const VecX v = test::random_state(model->nv(), rng, 2.0);
            const VecX a = test::random_state(model->nv(), rng, 4.0);
            regressor.compute(q, v, a);
            rnea.compute(q, v, a);
            worst = std::max(worst, relative(regressor.Y * pi, rnea.tau + offsets));
        }
        BOOST_TEST_MESSAGE(model->name() << ": |Y pi - rnea| relative " << worst);
        BOOST_TEST(worst < 1e-12, model->name() << ": " << worst);
    }
}

BOOST_AUTO_TEST_CASE(vertical_axis_closed_form) {
    // A body turning about the vertical axis through its origin, gravity along that axis:
    // tau = Izz_o a + f_c sign(v) + f_v v + I_a a + tau_0, every other column zero.
    const std::string urdf =
        "<?xml version=\"1.0\"?><robot name=\"turntable\"><link name=\"base\"/>"
        "<joint name=\"j\" type=\"continuous\"><parent link=\"base\"/><child link=\"disc\"/>"
        "<axis xyz=\"0 0 1\"/></joint><link name=\"disc\"><inertial><origin xyz=\"0.1 0.2 0.3\"/>"
        "<mass value=\"2\"/><inertia ixx=\"0.2\" ixy=\"0.01\" ixz=\"0.02\" iyy=\"0.25\" "
        "iyz=\"0.03\" izz=\"0.3\"/></inertial></link></robot>";
    Regressor regressor(test::load(test::write_urdf("turntable", urdf)));
    VecX q(1), v(1), a(1);
    q << 0.7;
    v << -1.3;
    a << 2.5;
    regressor.compute(q, v, a);
    VecX expected = VecX::Zero(14);
    expected(9) = a(0);   // Izz
    expected(10) = -1.0;  // sign(v)
    expected(11) = v(0);
    expected(12) = a(0);
    expected(13) = 1.0;
    BOOST_TEST((regressor.Y.row(0).transpose() - expected).cwiseAbs().maxCoeff() < 1e-14);
}

BOOST_AUTO_TEST_CASE(parameters_round_trip) {
    const auto model = test::kinova();
    for (int b = 0; b < model->nb(); b++) {
        const RigidBodyInertia& I = model->inertias()[b];
        const RigidBodyInertia back = inertia_from_parameters(body_parameters(I));
        BOOST_TEST(std::abs(back.mass - I.mass) < 1e-14);
        BOOST_TEST((back.com - I.com).norm() < 1e-14);
        BOOST_TEST((back.inertia_com - I.inertia_com).norm() < 1e-14);
    }
    VecX bad = VecX::Zero(10);
    BOOST_CHECK_EXCEPTION(inertia_from_parameters(bad), RaptorError, [](const RaptorError& e) {
        return std::string(e.what()).find("mass must be positive") != std::string::npos;
    });
    BOOST_CHECK_THROW(Regressor(model).compute(VecX::Zero(6), VecX::Zero(7), VecX::Zero(7)),
                      RaptorError);
}

BOOST_AUTO_TEST_CASE(directional_derivative_matches_finite_differences) {
    for (const auto& model : models()) {
        Regressor regressor(model), probe(model);
        std::mt19937 rng(12);
        const int n = model->nv();
        double worst = 0.0;
        for (int trial = 0; trial < 4; trial++) {
            const VecX q = test::random_state(n, rng, 2.0), v = test::random_state(n, rng, 2.0),
                       a = test::random_state(n, rng, 4.0);
            const VecX dq = test::random_state(n, rng), dv = test::random_state(n, rng),
                       da = test::random_state(n, rng);
            regressor.compute_directional_derivative(q, v, a, dq, dv, da);
            probe.compute(q, v, a);
            BOOST_TEST((regressor.Y - probe.Y).cwiseAbs().maxCoeff() < 1e-13);
            const double h = 1e-6;
            probe.compute(q + h * dq, v + h * dv, a + h * da);
            const MatX plus = probe.Y;
            probe.compute(q - h * dq, v - h * dv, a - h * da);
            const MatX fd = (plus - probe.Y) / (2 * h);
            // The Coulomb column is piecewise constant: v stays away from 0 at these states
            // unless it crosses it, which the finite difference would see as a jump.
            worst = std::max(worst, (regressor.dY - fd).cwiseAbs().maxCoeff() /
                                        std::max(1.0, fd.cwiseAbs().maxCoeff()));
        }
        BOOST_TEST_MESSAGE(model->name() << ": directional derivative vs central FD " << worst);
        BOOST_TEST(worst < 1e-7, model->name() << ": " << worst);
    }
}

BOOST_AUTO_TEST_CASE(momentum_regressor) {
    for (const auto& model : models()) {
        Regressor regressor(model), probe(model);
        const auto no_gravity =
            std::make_shared<const Model>(model->with_gravity(Eigen::Vector3d::Zero()));
        Rnea rnea_no_gravity(no_gravity), rnea(model);
        std::mt19937 rng(13);
        const int n = model->nv();
        const VecX pi = model_parameters(*model);
        const VecX zero = VecX::Zero(n);
        double worst_p = 0.0, worst_rate = 0.0;
        for (int trial = 0; trial < 6; trial++) {
            const VecX q = test::random_state(n, rng, 2.0), v = test::random_state(n, rng, 2.0);
            regressor.compute_momentum(q, v);
            // p = M(q) v = RNEA(q, 0, v) without gravity (damping and friction see v = 0).
            rnea_no_gravity.compute(q, zero, v);
            worst_p = std::max(worst_p, relative(regressor.Y_momentum * pi, rnea_no_gravity.tau));
            // C^T v - g = Mdot v - (C v + g), with Mdot v by central differences of M(q) v
            // along v and C v + g = RNEA(q, v, 0) less the joint terms.
            const double h = 1e-6;
            rnea_no_gravity.compute(q + h * v, zero, v);
            const VecX plus = rnea_no_gravity.tau;
            rnea_no_gravity.compute(q - h * v, zero, v);
            const VecX mdot_v = (plus - rnea_no_gravity.tau) / (2 * h);
            rnea.compute(q, v, zero);
            VecX joint_terms(n);
            for (int j = 0; j < n; j++) {
                joint_terms(j) = model->damping()(j) * v(j) + model->friction()(j) * sign(v(j));
            }
            const VecX expected = mdot_v - (rnea.tau - joint_terms);
            worst_rate = std::max(worst_rate, relative(regressor.Y_momentum_rate * pi, expected));
        }
        BOOST_TEST_MESSAGE(model->name() << ": momentum " << worst_p << ", rate " << worst_rate);
        BOOST_TEST(worst_p < 1e-12);
        BOOST_TEST(worst_rate < 1e-7);
    }
}

BOOST_AUTO_TEST_CASE(rnea_with_given_body_parameters) {
    // Rnea::set_body_parameters with any parameters (not physical ones) computes Y pi plus the
    // model's joint terms, and its derivative classes follow.
    for (const auto& model : models()) {
        Regressor regressor(model);
        RneaDerivatives derivatives(model);
        std::mt19937 rng(14);
        const int n = model->nv(), body_count = kBodyParameters * model->nb();
        VecX pi = model_parameters(*model);
        pi.head(body_count) = test::random_state(body_count, rng, 1.0);
        derivatives.set_body_parameters(pi.head(body_count));
        const VecX q = test::random_state(n, rng, 2.0), v = test::random_state(n, rng, 2.0),
                   a = test::random_state(n, rng, 4.0);
        regressor.compute(q, v, a);
        derivatives.compute(q, v, a);
        BOOST_TEST(relative(derivatives.tau, regressor.Y * pi) < 1e-12, model->name());
        // M(q) column k = d tau / d a_k, against the regressor at a = e_k less a = 0.
        regressor.compute(q, v, VecX::Zero(n));
        const VecX bias = regressor.Y * pi;
        regressor.compute(q, v, VecX::Unit(n, 0));
        BOOST_TEST(relative(derivatives.dtau_da.col(0), regressor.Y * pi - bias) < 1e-12,
                   model->name());
    }
    BOOST_CHECK_THROW(Rnea(test::kinova()).set_body_parameters(VecX::Zero(3)), RaptorError);
}

BOOST_AUTO_TEST_SUITE_END()
