// Mimic joints as coupled degrees of freedom: every algorithm on a model with <mimic> joints
// against the same robot without the tags, in which the coupled joints are driven by hand
// (q_body = G q + c), and the loader's rules (DOF order, limits, damping, refusals).
#include <boost/test/unit_test.hpp>

#include <regex>

#include "CollisionAvoidance.h"
#include "CollisionGeometry.h"
#include "ConstraintChecks.h"
#include "DynamicsFixtures.h"
#include "FrameKinematics.h"
#include "JointTransforms.h"
#include "Polynomial.h"
#include "RneaSecondDerivatives.h"
#include "TorqueLimits.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_MimicJoints)

using namespace RAPTOR;

namespace {

const std::string kPandaMimic = std::string(RAPTOR_ROBOTS_DIR) + "/franka-panda/panda_mimic.urdf";

std::string read(const std::string& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string without_mimic_tags(const std::string& xml) {
    return std::regex_replace(xml, std::regex("<mimic[^>]*/>"), "");
}

/// A model with mimic joints and its reference: the same file without the tags, so every joint
/// is a DOF there. G (reference DOFs x model DOFs) and c map the model's q to the reference's.
struct Pair {
    std::shared_ptr<const Model> model, reference;
    MatX G;
    VecX c;
};

Pair with_reference(const std::string& name, const std::string& xml) {
    Pair p;
    p.model = test::load(test::write_urdf(name, xml));
    p.reference = test::load(test::write_urdf(name + "_reference", without_mimic_tags(xml)));
    BOOST_REQUIRE(p.reference->nv() == p.model->nb());
    p.G = MatX::Zero(p.reference->nv(), p.model->nv());
    p.c = VecX::Zero(p.reference->nv());
    for (int b = 0; b < p.model->nb(); b++) {
        const int r = p.reference->joint_id(p.model->body_joint_names()[b]);
        p.G(r, p.model->body_dofs()[b]) = p.model->body_multipliers()(b);
        p.c(r) = p.model->body_offsets()(b);
    }
    return p;
}

/// T_model[j](k, m) = sum G(r, j) G(s, k) G(t, m) T_reference[r](s, t).
std::vector<MatX> contract(const std::vector<MatX>& T, const MatX& G) {
    std::vector<MatX> out(G.cols(), MatX::Zero(G.cols(), G.cols()));
    for (int j = 0; j < G.cols(); j++) {
        for (int r = 0; r < G.rows(); r++) {
            out[j] += G(r, j) * (G.transpose() * T[r] * G);
        }
    }
    return out;
}

double max_error(const std::vector<MatX>& A, const std::vector<MatX>& B) {
    double err = 0.0;
    for (size_t j = 0; j < A.size(); j++) {
        err = std::max(err, (A[j] - B[j]).cwiseAbs().maxCoeff());
    }
    return err;
}

/// Dynamics and kinematics of the mimic model equal the reference's with the coupled joints
/// driven by hand: tau = G^T tau_ref, dtau/dx = G^T D_ref G, the tensors contracted by G on
/// all three indices, the weighted Hessians with weights G lambda; every frame's pose,
/// Jacobians J_ref G and Hessians G^T H_ref G.
void check_against_reference(const Pair& p, unsigned seed, double tol) {
    std::mt19937 rng(seed);
    const int n = p.model->nv();
    const VecX q = test::random_state(n, rng, 1.0), v = test::random_state(n, rng, 1.0),
               a = test::random_state(n, rng, 1.0), lambda = test::random_state(n, rng, 1.0);
    const VecX qr = p.G * q + p.c, vr = p.G * v, ar = p.G * a;
    const MatX& G = p.G;

    RneaSecondDerivatives mine(p.model), ref(p.reference);
    mine.compute(q, v, a);
    ref.compute(qr, vr, ar);
    const double scale = std::max(1.0, ref.tau.cwiseAbs().maxCoeff());
    BOOST_TEST((mine.tau - G.transpose() * ref.tau).cwiseAbs().maxCoeff() < tol * scale);
    BOOST_TEST((mine.dtau_dq - G.transpose() * ref.dtau_dq * G).cwiseAbs().maxCoeff() <
               tol * scale);
    BOOST_TEST((mine.dtau_dv - G.transpose() * ref.dtau_dv * G).cwiseAbs().maxCoeff() <
               tol * scale);
    BOOST_TEST((mine.dtau_da - G.transpose() * ref.dtau_da * G).cwiseAbs().maxCoeff() <
               tol * scale);
    BOOST_TEST(max_error(mine.d2tau_dq2, contract(ref.d2tau_dq2, G)) < tol * scale);
    BOOST_TEST(max_error(mine.d2tau_dqdv, contract(ref.d2tau_dqdv, G)) < tol * scale);
    BOOST_TEST(max_error(mine.d2tau_dv2, contract(ref.d2tau_dv2, G)) < tol * scale);
    BOOST_TEST(max_error(mine.d2tau_dqda, contract(ref.d2tau_dqda, G)) < tol * scale);

    // The plain and first-order classes agree with the full one.
    Rnea plain(p.model);
    plain.compute(q, v, a);
    BOOST_TEST((plain.tau - mine.tau).cwiseAbs().maxCoeff() < 1e-12 * scale);
    RneaDerivatives first(p.model);
    first.compute(q, v, a);
    BOOST_TEST((first.dtau_dq - mine.dtau_dq).cwiseAbs().maxCoeff() < tol * scale);

    mine.compute_weighted(q, v, a, lambda);
    ref.compute_weighted(qr, vr, ar, G * lambda);
    BOOST_TEST((mine.tau - G.transpose() * ref.tau).cwiseAbs().maxCoeff() < tol * scale);
    BOOST_TEST((mine.grad_q - G.transpose() * ref.grad_q).cwiseAbs().maxCoeff() < tol * scale);
    BOOST_TEST((mine.grad_v - G.transpose() * ref.grad_v).cwiseAbs().maxCoeff() < tol * scale);
    BOOST_TEST((mine.grad_a - G.transpose() * ref.grad_a).cwiseAbs().maxCoeff() < tol * scale);
    for (const auto& [H, H_ref] :
         {std::make_pair(&mine.H_qq, &ref.H_qq), std::make_pair(&mine.H_qv, &ref.H_qv),
          std::make_pair(&mine.H_vv, &ref.H_vv), std::make_pair(&mine.H_qa, &ref.H_qa)}) {
        BOOST_TEST((*H - G.transpose() * *H_ref * G).cwiseAbs().maxCoeff() < tol * scale);
    }

    for (const Frame& frame : p.model->frames()) {
        FrameKinematics fk(p.model, frame.name), fk_ref(p.reference, frame.name);
        fk.compute(q, true, true);
        fk_ref.compute(qr, true, true);
        BOOST_TEST((fk.position - fk_ref.position).norm() < 1e-13, frame.name);
        BOOST_TEST((fk.rotation - fk_ref.rotation).norm() < 1e-13, frame.name);
        BOOST_TEST((fk.jacobian_position - fk_ref.jacobian_position * G).norm() < 1e-13,
                   frame.name);
        BOOST_TEST((fk.jacobian_rotation - fk_ref.jacobian_rotation * G).norm() < 1e-13,
                   frame.name);
        for (int r = 0; r < 3; r++) {
            BOOST_TEST(
                (fk.hessian_position[r] - G.transpose() * fk_ref.hessian_position[r] * G).norm() <
                    1e-12,
                frame.name);
        }
        for (int e = 0; e < 9; e++) {
            BOOST_TEST(
                (fk.hessian_rotation[e] - G.transpose() * fk_ref.hessian_rotation[e] * G).norm() <
                    1e-12,
                frame.name);
        }
        // The DOFs that move the frame are the nonzero columns.
        for (int d = 0; d < n; d++) {
            const bool listed = std::count(fk.dofs.begin(), fk.dofs.end(), d) > 0;
            if (!listed) {
                BOOST_TEST(
                    fk.jacobian_position.col(d).norm() + fk.jacobian_rotation.col(d).norm() == 0.0);
            }
        }
        // The weighted position Hessian from the body-level Jacobians.
        const Eigen::Vector3d gamma = test::random_state(3, rng, 1.0);
        MatX H = MatX::Zero(n, n), expected = MatX::Zero(n, n);
        for (int r = 0; r < 3; r++) {
            expected += gamma(r) * fk.hessian_position[r];
        }
        add_weighted_position_hessian(*p.model, fk.chain, fk.body_jacobian_position(),
                                      fk.body_jacobian_rotation(), gamma, H);
        BOOST_TEST((H - expected).cwiseAbs().maxCoeff() < 1e-13, frame.name);
    }
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_stock_panda_loads_with_its_mimic_finger_as_8_dofs) {
    const Model model = Model::from_urdf(kPandaMimic);
    BOOST_TEST(model.nv() == 8);
    BOOST_TEST(model.nb() == 9);
    BOOST_TEST(model.has_mimic_joints());
    BOOST_TEST(model.joint_names().back() == "panda_finger_joint1");
    const int finger2 = model.body_id("panda_finger_joint2");
    BOOST_TEST(model.body_dofs()[finger2] == 7);
    BOOST_TEST(model.body_multipliers()(finger2) == 1.0);
    BOOST_TEST(model.body_offsets()(finger2) == 0.0);
    BOOST_TEST(model.dof_bodies()[7] == model.body_id("panda_finger_joint1"));
    BOOST_TEST(model.frame("panda_rightfinger").body == finger2);
    BOOST_TEST(model.warnings().empty());  // equal limits: nothing narrowed
    BOOST_TEST(model.summary().find("nb = 9") != std::string::npos);
    try {
        model.joint_id("panda_finger_joint2");
        BOOST_FAIL("a mimic joint has no DOF index");
    } catch (const RaptorError& e) {
        BOOST_TEST(std::string(e.what()).find("'panda_finger_joint2' is a mimic of "
                                              "'panda_finger_joint1', not a degree of freedom") !=
                   std::string::npos);
    }
    // The finger DOF's torque depends on the arm's motion and on its own; joint 1's too.
    BOOST_TEST(model.coupled_dofs(7).size() == 8u);
}

BOOST_AUTO_TEST_CASE(the_panda_matches_both_fingers_driven_by_hand) {
    // The stock coupling (q2 = q1), and a gripper whose fingers move against each other
    // (q2 = 0.04 - q1), with damping and friction on the mimic finger (folded into its DOF).
    const std::string stock = read(kPandaMimic);
    const std::string opposed = std::regex_replace(
        stock, std::regex("<mimic joint=\"panda_finger_joint1\" multiplier=\"1\" offset=\"0\"/>"),
        "<mimic joint=\"panda_finger_joint1\" multiplier=\"-1\" offset=\"0.04\"/>"
        "<dynamics damping=\"0.7\" friction=\"0.3\"/>");
    BOOST_REQUIRE(opposed != stock);
    for (unsigned seed : {1u, 2u, 3u}) {
        check_against_reference(with_reference("panda_mimic_stock", stock), seed, 1e-12);
        check_against_reference(with_reference("panda_mimic_opposed", opposed), seed, 1e-12);
    }
    const Pair p = with_reference("panda_mimic_opposed", opposed);
    BOOST_TEST(p.model->damping()(7) == 0.7);   // (-1)^2 * 0.7
    BOOST_TEST(p.model->friction()(7) == 0.3);  // |-1| * 0.3
}

BOOST_AUTO_TEST_CASE(random_trees_with_every_kind_of_mimic_match_their_reference) {
    // A mimic of an ancestor on the same chain, a gripper pair on sibling branches and a mimic of
    // a mimic, with random multipliers, offsets, damping and friction.
    for (unsigned seed : {1u, 2u, 3u, 4u}) {
        const Pair p = with_reference("mimic_tree_pair_" + std::to_string(seed),
                                      test::random_mimic_tree_urdf(seed));
        BOOST_TEST(p.model->nv() == 4);
        BOOST_TEST(p.model->nb() == 7);
        // r follows f2, which follows f1: k_r = k_r' k_f2, c_r = k_r' c_f2 + c_r'.
        const int r = p.model->body_id("r");
        BOOST_TEST(p.model->joint_names()[p.model->body_dofs()[r]] == "f1");
        check_against_reference(p, seed, 1e-11);
    }
}

BOOST_AUTO_TEST_CASE(body_and_dof_maps) {
    const auto model = test::mimic_tree(5);
    std::mt19937 rng(5);
    const VecX q = test::random_state(model->nv(), rng, 1.0);
    VecX q_body, v_body;
    body_positions(*model, q, q_body);
    body_rates(*model, q, v_body);
    for (int b = 0; b < model->nb(); b++) {
        const double k = model->body_multipliers()(b), c = model->body_offsets()(b);
        BOOST_TEST(q_body(b) == k * q(model->body_dofs()[b]) + c);
        BOOST_TEST(v_body(b) == k * q(model->body_dofs()[b]));
    }
    // dof_vector is the transpose of body_rates: y . (G x) = (G^T y) . x.
    const VecX y = test::random_state(model->nb(), rng, 1.0);
    VecX Gt_y;
    dof_vector(*model, y, Gt_y);
    BOOST_TEST(std::abs(y.dot(v_body) - Gt_y.dot(q)) < 1e-14);
    std::vector<Transform> X;
    compute_body_poses(*model, q, X);
    BOOST_TEST(static_cast<int>(X.size()) == model->nb());
    FrameKinematics fk(model, "tip");
    fk.compute(q, false);
    const Transform tip = X[model->frame("tip").body] * model->frame("tip").placement;
    BOOST_TEST((tip.p - fk.position).norm() < 1e-14);
}

BOOST_AUTO_TEST_CASE(torque_limits_and_collision_avoidance_on_a_mimic_model) {
    const auto model = test::load(kPandaMimic);
    const std::vector<CollisionSphere> spheres = {
        {"panda_leftfinger", Eigen::Vector3d(0, 0.01, 0.03), 0.02, "left"},
        {"panda_rightfinger", Eigen::Vector3d(0, -0.01, 0.03), 0.02, "right"},
        {"panda_link3", Eigen::Vector3d(0, 0, 0), 0.08, "elbow"}};
    BoxObstacle box;
    box.center = Eigen::Vector3d(0.4, 0.1, 0.5);
    box.half_sizes = Eigen::Vector3d(0.3, 0.3, 0.3);
    for (unsigned seed : {1u, 2u}) {
        std::mt19937 rng(seed);
        auto traj = std::make_shared<Polynomial>(1.0, 3, 8, Chebyshev, 3);
        const VecX z = test::random_state(traj->varLength, rng, 0.5);
        TorqueLimits torque(std::make_shared<InverseDynamics>(model, traj),
                            VecX::Constant(8, 50.0));
        test::check_constraint(torque, z, 1e-6, seed);
        CollisionAvoidance collision(model, traj, spheres, {box}, {}, 0.0, true);
        test::check_constraint(collision, z, 1e-6, seed);
    }
}

BOOST_AUTO_TEST_CASE(limits_are_narrowed_to_keep_mimics_inside_theirs) {
    // f2 = 2 f1 + 0.1 with f2 in [-0.5, 0.5]: f1 in [-0.3, 0.2], tighter than its own [-1, 1];
    // |2 v| <= 0.8 gives v <= 0.4.
    const std::string xml = R"(<robot name="narrow">
  <link name="base"/>
  <joint name="f1" type="prismatic"><parent link="base"/><child link="a"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="5" velocity="1"/></joint>
  <link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="f2" type="prismatic"><parent link="base"/><child link="b"/><axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="0.5" effort="5" velocity="0.8"/><mimic joint="f1" multiplier="2" offset="0.1"/></joint>
  <link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
</robot>)";
    ModelOptions quiet;
    quiet.print_warnings = false;
    const Model model = Model::from_urdf(test::write_urdf("mimic_narrow", xml), quiet);
    BOOST_TEST(model.nv() == 1);
    BOOST_TEST(std::abs(model.position_lower()(0) + 0.3) < 1e-15);
    BOOST_TEST(std::abs(model.position_upper()(0) - 0.2) < 1e-15);
    BOOST_TEST(std::abs(model.velocity_limits()(0) - 0.4) < 1e-15);
    BOOST_TEST(model.effort_limits()(0) == 5.0);
    BOOST_REQUIRE(model.warnings().size() == 1u);
    BOOST_TEST(model.warnings()[0].find("joint 'f1': position limits") != std::string::npos);
    BOOST_TEST(model.warnings()[0].find("mimic 'f2'") != std::string::npos);

    // A coupling no value of the master can satisfy.
    const std::string impossible =
        std::regex_replace(xml, std::regex("offset=\"0.1\""), "offset=\"3\"");
    try {
        Model::from_urdf(test::write_urdf("mimic_impossible", impossible));
        BOOST_FAIL("expected a RaptorError");
    } catch (const RaptorError& e) {
        BOOST_TEST(std::string(e.what()).find("joint 'f2' mimics 'f1'") != std::string::npos,
                   e.what());
        BOOST_TEST(std::string(e.what()).find("keeps it inside its limits") != std::string::npos,
                   e.what());
    }
}

BOOST_AUTO_TEST_CASE(bad_mimics_are_refused_naming_the_joints_and_the_file) {
    const std::string xml = read(kPandaMimic);
    const auto error_of = [&](const std::string& name, const std::string& text) {
        const std::string path = test::write_urdf(name, text);
        try {
            Model::from_urdf(path);
        } catch (const RaptorError& e) {
            const std::string message = e.what();
            BOOST_TEST(message.find(path) != std::string::npos, message);
            return message;
        }
        return std::string("no exception");
    };
    const std::string tag = "<mimic joint=\"panda_finger_joint1\" multiplier=\"1\" offset=\"0\"/>";
    const auto with_tag = [&](const std::string& replacement) {
        return std::regex_replace(xml, std::regex(tag), replacement);
    };
    const std::string unknown =
        error_of("mimic_unknown", with_tag("<mimic joint=\"panda_finger_joint9\"/>"));
    BOOST_TEST(unknown.find("joint 'panda_finger_joint2': <mimic joint=\"panda_finger_joint9\">: "
                            "no joint of that name") != std::string::npos,
               unknown);
    const std::string fixed =
        error_of("mimic_of_fixed", with_tag("<mimic joint=\"panda_hand_joint\"/>"));
    BOOST_TEST(fixed.find("that joint is fixed") != std::string::npos, fixed);
    const std::string nan = error_of(
        "mimic_nan", with_tag("<mimic joint=\"panda_finger_joint1\" multiplier=\"nan\"/>"));
    // urdfdom refuses a NaN itself (our own finiteness check guards what it lets through).
    BOOST_TEST(nan.find("multiplier") != std::string::npos, nan);
    BOOST_TEST(nan.find("panda_finger_joint2") != std::string::npos, nan);
    // finger 1 mimics finger 2, which mimics finger 1.
    const std::string loop = std::regex_replace(
        xml, std::regex("<axis xyz=\"0 1 0\"/>\n    <limit lower=\"0.0\" upper=\"0.04\""),
        "<axis xyz=\"0 1 0\"/><mimic joint=\"panda_finger_joint2\"/>\n    <limit lower=\"0.0\" "
        "upper=\"0.04\"");
    BOOST_REQUIRE(loop != xml);
    const std::string looped = error_of("mimic_loop", loop);
    BOOST_TEST(looped.find("mimic loop: panda_finger_joint") != std::string::npos, looped);
}

BOOST_AUTO_TEST_CASE(collision_spheres_on_a_model_with_mimic_bodies) {
    // Bodies outnumber DOFs: the warning for a body without <collision> names its own joint
    // (found by fuzz_urdf: it read the DOF names with a body index).
    const auto model = test::load(std::string(RAPTOR_TEST_DATA_DIR) + "/mimic_gripper.urdf");
    BOOST_TEST(model->nv() == 2);
    BOOST_TEST(model->nb() == 4);
    BOOST_TEST(model->body_offsets()(model->body_id("right_knuckle")) == 0.4);  // 10 * 0.04
    SphereCoverSettings quiet;
    quiet.print_warnings = false;
    const SphereCover cover = collision_spheres_from_urdf(*model, quiet);
    std::vector<std::string> uncovered;
    for (const std::string& warning : cover.warnings) {
        if (warning.find("has no <collision> element") != std::string::npos) {
            uncovered.push_back(warning.substr(0, warning.find("' (link")));
        }
    }
    BOOST_TEST((uncovered == std::vector<std::string>{"body of joint 'right_finger",
                                                      "body of joint 'right_knuckle"}));
    // The arm's cylinder and the left finger's box are covered.
    BOOST_TEST(cover.spheres.size() > 2u);
}

BOOST_AUTO_TEST_SUITE_END()
