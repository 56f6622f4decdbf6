// Cross-check against an independent implementation, KDL (Debian's liborocos-kdl and
// kdl_parser), used only here: torques to 1e-9 relative, frame poses to 1e-12.
#include <boost/test/unit_test.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include "BaseParameters.h"
#include "DynamicsFixtures.h"
#include "FrameKinematics.h"
#include "Rnea.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_KdlComparison)

using namespace RAPTOR;

namespace {

KDL::Tree kdl_tree(const std::string& path) {
    KDL::Tree tree;
    BOOST_REQUIRE(kdl_parser::treeFromFile(path, tree));
    return tree;
}

KDL::JntArray to_kdl(const VecX& x) {
    KDL::JntArray out(static_cast<unsigned>(x.size()));
    out.data = x;
    return out;
}

double pose_error(const KDL::Frame& kdl, const FrameKinematics& fk) {
    double err = 0.0;
    for (int r = 0; r < 3; r++) {
        err = std::max(err, std::abs(kdl.p(r) - fk.position(r)));
        for (int c = 0; c < 3; c++) {
            err = std::max(err, std::abs(kdl.M(r, c) - fk.rotation(r, c)));
        }
    }
    return err;
}

/// A serial chain from root_link to tip_link: KDL's chain joints are RAPTOR's joints in order.
void compare_chain(const std::string& path, const std::string& root_link,
                   const std::string& tip_link, unsigned seed) {
    const auto model = test::load(path);
    const KDL::Tree tree = kdl_tree(path);
    KDL::Chain chain;
    BOOST_REQUIRE(tree.getChain(root_link, tip_link, chain));
    BOOST_REQUIRE_EQUAL(static_cast<int>(chain.getNrOfJoints()), model->nv());
    const Eigen::Vector3d g = model->gravity();
    KDL::ChainIdSolver_RNE id(chain, KDL::Vector(g.x(), g.y(), g.z()));
    KDL::ChainFkSolverPos_recursive fk_kdl(chain);
    Rnea rnea(model);
    FrameKinematics fk(model, tip_link);
    std::mt19937 rng(seed);
    double worst_tau = 0.0, worst_pose = 0.0;
    for (int trial = 0; trial < 20; trial++) {
        const VecX q = test::random_state(model->nv(), rng, 3.0);
        const VecX v = test::random_state(model->nv(), rng, 2.0);
        const VecX a = test::random_state(model->nv(), rng, 4.0);
        KDL::JntArray torques(chain.getNrOfJoints());
        KDL::Wrenches f_ext(chain.getNrOfSegments(), KDL::Wrench::Zero());
        BOOST_REQUIRE(id.CartToJnt(to_kdl(q), to_kdl(v), to_kdl(a), f_ext, torques) >= 0);
        rnea.compute(q, v, a);
        worst_tau = std::max(worst_tau, (rnea.tau - torques.data).cwiseAbs().maxCoeff() /
                                            std::max(1.0, torques.data.cwiseAbs().maxCoeff()));
        KDL::Frame pose;
        BOOST_REQUIRE(fk_kdl.JntToCart(to_kdl(q), pose) >= 0);
        fk.compute(q, false);
        worst_pose = std::max(worst_pose, pose_error(pose, fk));
    }
    BOOST_TEST_MESSAGE(model->name()
                       << ": torque relative error " << worst_tau << ", pose error " << worst_pose);
    BOOST_TEST(worst_tau < 1e-9);
    BOOST_TEST(worst_pose < 1e-12);
}

}  // namespace

BOOST_AUTO_TEST_CASE(kinova_gen3_matches_kdl) {
    compare_chain(std::string(RAPTOR_ROBOTS_DIR) + "/kinova-gen3/gen3.urdf", "base_link",
                  "end_effector_link", 1);
    compare_chain(std::string(RAPTOR_ROBOTS_DIR) + "/kinova-gen3/gen3.urdf", "base_link",
                  "camera_depth_frame", 2);
}

BOOST_AUTO_TEST_CASE(random_chains_match_kdl) {
    for (unsigned seed = 1; seed <= 10; seed++) {
        const std::string path = test::write_urdf("kdl_chain_" + std::to_string(seed),
                                                  test::random_chain_urdf(seed, 3 + seed % 6));
        compare_chain(path, "link_0", "tool", seed);
    }
}

BOOST_AUTO_TEST_CASE(tree_robot_matches_kdl_tree_solver) {
    const std::string path = std::string(RAPTOR_TEST_DATA_DIR) + "/tree_robot.urdf";
    const auto model = test::load(path);
    const KDL::Tree tree = kdl_tree(path);
    BOOST_REQUIRE_EQUAL(static_cast<int>(tree.getNrOfJoints()), model->nv());
    // KDL numbers tree joints its own way: map by the moved link's name.
    std::vector<int> kdl_index(model->nv());
    for (int i = 0; i < model->nv(); i++) {
        const auto element = tree.getSegment(model->body_names()[i]);
        BOOST_REQUIRE(element != tree.getSegments().end());
        kdl_index[i] = static_cast<int>(GetTreeElementQNr(element->second));
    }
    const auto permute = [&](const VecX& x) {
        KDL::JntArray out(model->nv());
        for (int i = 0; i < model->nv(); i++) {
            out(kdl_index[i]) = x(i);
        }
        return out;
    };
    const Eigen::Vector3d g = model->gravity();
    KDL::TreeIdSolver_RNE id(tree, KDL::Vector(g.x(), g.y(), g.z()));
    KDL::TreeFkSolverPos_recursive fk_kdl(tree);
    Rnea rnea(model);
    std::mt19937 rng(4);
    for (int trial = 0; trial < 20; trial++) {
        const VecX q = test::random_state(model->nv(), rng, 1.0);
        const VecX v = test::random_state(model->nv(), rng, 2.0);
        const VecX a = test::random_state(model->nv(), rng, 4.0);
        KDL::JntArray torques(model->nv());
        BOOST_REQUIRE(id.CartToJnt(permute(q), permute(v), permute(a), KDL::WrenchMap(), torques) >=
                      0);
        // KDL knows no joint damping or friction: compare the rigid-body part.
        rnea.compute(q, v, a);
        VecX tau = rnea.tau;
        for (int i = 0; i < model->nv(); i++) {
            tau(i) -= model->damping()(i) * v(i) + model->friction()(i) * sign(v(i));
        }
        double err = 0.0;
        for (int i = 0; i < model->nv(); i++) {
            err = std::max(err, std::abs(tau(i) - torques(kdl_index[i])));
        }
        BOOST_TEST(err / std::max(1.0, tau.cwiseAbs().maxCoeff()) < 1e-9);
        for (const char* frame : {"tip", "side", "welded"}) {
            KDL::Frame pose;
            BOOST_REQUIRE(fk_kdl.JntToCart(permute(q), pose, frame) >= 0);
            FrameKinematics fk(model, frame);
            fk.compute(q, false);
            BOOST_TEST(pose_error(pose, fk) < 1e-12);
        }
    }
}

namespace {

/// Column k of a body's 10 parameters, from KDL alone: tau is linear in the inertia, so
/// tau_kdl(I + E_k) - tau_kdl(I) is the column exactly (to rounding), with E_k the unit change
/// of (m, h, Ixx, Ixy, Ixz, Iyy, Iyz, Izz about the link origin).
KDL::RigidBodyInertia perturbed(const KDL::RigidBodyInertia& I, int k) {
    double m = I.getMass();
    Eigen::Vector3d h = m * Eigen::Map<const Eigen::Vector3d>(I.getCOG().data);
    Eigen::Matrix3d Io = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(
        I.getRotationalInertia().data);
    static const int rows[6] = {0, 0, 0, 1, 1, 2}, cols[6] = {0, 1, 2, 1, 2, 2};
    if (k == 0) {
        m += 1.0;
    } else if (k <= 3) {
        h(k - 1) += 1.0;
    } else {
        Io(rows[k - 4], cols[k - 4]) += 1.0;
        if (rows[k - 4] != cols[k - 4]) {
            Io(cols[k - 4], rows[k - 4]) += 1.0;
        }
    }
    const Eigen::Vector3d c = h / m;
    const Eigen::Matrix3d Ic =
        Io - m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
    return KDL::RigidBodyInertia(
        m, KDL::Vector(c.x(), c.y(), c.z()),
        KDL::RotationalInertia(Ic(0, 0), Ic(1, 1), Ic(2, 2), Ic(0, 1), Ic(0, 2), Ic(1, 2)));
}

VecX kdl_torque(const KDL::Chain& chain, const Eigen::Vector3d& g, const VecX& q, const VecX& v,
                const VecX& a) {
    KDL::ChainIdSolver_RNE id(chain, KDL::Vector(g.x(), g.y(), g.z()));
    KDL::JntArray torques(chain.getNrOfJoints());
    KDL::Wrenches f_ext(chain.getNrOfSegments(), KDL::Wrench::Zero());
    BOOST_REQUIRE(id.CartToJnt(to_kdl(q), to_kdl(v), to_kdl(a), f_ext, torques) >= 0);
    return torques.data;
}

/// The inertial columns of the regressor from KDL (nv x 10 nv), then the joint-space columns
/// written out (sign(v_j), v_j, a_j, 1 in row j).
MatX kdl_regressor(const KDL::Chain& chain, const Eigen::Vector3d& g, const VecX& q, const VecX& v,
                   const VecX& a) {
    const int nv = static_cast<int>(chain.getNrOfJoints());
    MatX Y = MatX::Zero(nv, kBodyParameters * nv + kJointParameters * nv);
    const VecX base = kdl_torque(chain, g, q, v, a);
    int body = 0;
    for (size_t s = 0; s < chain.segments.size(); s++) {
        if (chain.segments[s].getJoint().getType() == KDL::Joint::None) {
            continue;
        }
        for (int k = 0; k < kBodyParameters; k++) {
            KDL::Chain changed = chain;
            changed.segments[s].setInertia(perturbed(chain.segments[s].getInertia(), k));
            Y.col(kBodyParameters * body + k) = kdl_torque(changed, g, q, v, a) - base;
        }
        body++;
    }
    for (int j = 0; j < nv; j++) {
        const int c = kBodyParameters * nv + kJointParameters * j;
        Y(j, c) = sign(v(j));
        Y(j, c + 1) = v(j);
        Y(j, c + 2) = a(j);
        Y(j, c + 3) = 1.0;
    }
    return Y;
}

}  // namespace

BOOST_AUTO_TEST_CASE(regressor_and_base_parameter_count_match_kdl) {
    const std::vector<std::pair<std::string, std::string>> robots = {
        {std::string(RAPTOR_ROBOTS_DIR) + "/kinova-gen3/gen3.urdf", "end_effector_link"},
        {test::write_urdf("kdl_regressor_chain", test::random_chain_urdf(8, 6)), "tool"}};
    for (const auto& [path, tip] : robots) {
        const auto model = test::load(path);
        KDL::Chain chain;
        const std::string root = path.find("gen3") != std::string::npos ? "base_link" : "link_0";
        BOOST_REQUIRE(kdl_tree(path).getChain(root, tip, chain));
        Regressor regressor(model);
        std::mt19937 rng(31);
        const int nv = model->nv(), samples = 60;
        MatX W(samples * nv, regressor.num_parameters());
        double worst = 0.0;
        for (int s = 0; s < samples; s++) {
            const VecX q = test::random_state(nv, rng, 3.0), v = test::random_state(nv, rng, 2.0),
                       a = test::random_state(nv, rng, 4.0);
            const MatX Y_kdl = kdl_regressor(chain, model->gravity(), q, v, a);
            regressor.compute(q, v, a);
            worst = std::max(worst, (regressor.Y - Y_kdl).cwiseAbs().maxCoeff() /
                                        std::max(1.0, Y_kdl.cwiseAbs().maxCoeff()));
            W.middleRows(s * nv, nv) = Y_kdl;
        }
        // The count from KDL's regressor by singular values, against BaseParameters' QR.
        Eigen::JacobiSVD<MatX> svd(W);
        const VecX sv = svd.singularValues();
        int rank = 0;
        while (rank < sv.size() && sv(rank) > 1e-10 * sv(0)) {
            rank++;
        }
        const BaseParameters base(model);
        BOOST_TEST_MESSAGE(model->name() << ": regressor vs KDL " << worst << "; base parameters "
                                         << base.num_base() << ", KDL regressor rank " << rank);
        BOOST_TEST(worst < 1e-9);
        BOOST_TEST(rank == base.num_base());
    }
}

BOOST_AUTO_TEST_SUITE_END()
