#include "Spatial.h"

#include <boost/test/unit_test.hpp>
#include <random>

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_Spatial)

using namespace RAPTOR;

BOOST_AUTO_TEST_CASE(rpy_round_trip_and_axis_order) {
    // Fixed-axis roll-pitch-yaw: roll about x first, then pitch about y, then yaw about z.
    const Eigen::Matrix3d Rx = rpy_to_rotation(0.7, 0, 0);
    BOOST_TEST(
        (Rx * Eigen::Vector3d::UnitY() - Eigen::Vector3d(0, std::cos(0.7), std::sin(0.7))).norm() <
        1e-15);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    for (int trial = 0; trial < 100; trial++) {
        const Eigen::Vector3d rpy(2 * u(rng), u(rng), 2 * u(rng));
        const Eigen::Matrix3d R = rpy_to_rotation(rpy(0), rpy(1), rpy(2));
        BOOST_TEST((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-14);
        BOOST_TEST((rotation_to_rpy(R) - rpy).norm() < 1e-12);
    }
}

BOOST_AUTO_TEST_CASE(transform_composition_and_inverse) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    const Transform A(rpy_to_rotation(u(rng), u(rng), u(rng)),
                      Eigen::Vector3d(u(rng), u(rng), u(rng)));
    const Transform B(rpy_to_rotation(u(rng), u(rng), u(rng)),
                      Eigen::Vector3d(u(rng), u(rng), u(rng)));
    const Eigen::Vector3d x(u(rng), u(rng), u(rng));
    BOOST_TEST(((A * B).act(x) - A.act(B.act(x))).norm() < 1e-15);
    BOOST_TEST(((A * A.inverse()).p).norm() < 1e-15);
    BOOST_TEST(((A.inverse() * A).R - Eigen::Matrix3d::Identity()).norm() < 1e-15);
}

BOOST_AUTO_TEST_CASE(inertia_of_two_point_masses) {
    // Two 1 kg point masses at +-1 on x: com at 0, I = diag(0, 2, 2).
    RigidBodyInertia a, b;
    a.mass = b.mass = 1.0;
    a.com = Eigen::Vector3d(1, 0, 0);
    b.com = Eigen::Vector3d(-1, 0, 0);
    const RigidBodyInertia sum = a + b;
    BOOST_TEST(sum.mass == 2.0);
    BOOST_TEST(sum.com.norm() == 0.0);
    BOOST_TEST((sum.inertia_com - Eigen::Vector3d(0, 2, 2).asDiagonal().toDenseMatrix()).norm() <
               1e-15);
    // Adding a massless body changes nothing.
    const RigidBodyInertia same = sum + RigidBodyInertia();
    BOOST_TEST((same.inertia_com - sum.inertia_com).norm() == 0.0);
    BOOST_TEST((sum.inertia_origin() - sum.inertia_com).norm() == 0.0);
}

namespace {

/// 6x6 matrices of the motion and force cross products: crm(v) m = v x m, crf(v) f = v x* f.
Eigen::Matrix<double, 6, 6> crm(const Vec6& v) {
    Eigen::Matrix<double, 6, 6> X = Eigen::Matrix<double, 6, 6>::Zero();
    X.topLeftCorner<3, 3>() = skew(v.head<3>());
    X.bottomRightCorner<3, 3>() = skew(v.head<3>());
    X.bottomLeftCorner<3, 3>() = skew(v.tail<3>());
    return X;
}

SpatialInertia random_inertia(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-1, 1), pos(0.1, 1.0);
    RigidBodyInertia body;
    body.mass = 0.5 + 2 * pos(rng);
    body.com = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.3;
    const Eigen::Matrix3d R = rpy_to_rotation(3 * u(rng), 1.5 * u(rng), 3 * u(rng));
    const double a = pos(rng), b = pos(rng), c = pos(rng);
    body.inertia_com = R * Eigen::Vector3d(b + c, a + c, a + b).asDiagonal() * R.transpose();
    return SpatialInertia(body);
}

}  // namespace

BOOST_AUTO_TEST_CASE(inertia_in_parent_frame_and_its_rate) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int trial = 0; trial < 20; trial++) {
        const SpatialInertia I = random_inertia(rng);
        const Transform X(rpy_to_rotation(3 * u(rng), 1.5 * u(rng), 3 * u(rng)),
                          Eigen::Vector3d(u(rng), u(rng), u(rng)));
        // In the parent frame, the momentum of any motion is the momentum in the body frame
        // carried over: I' (X m) = X* (I m).
        const SpatialInertia parent = I.expressed_in_parent(X);
        Vec6 m;
        m << u(rng), u(rng), u(rng), u(rng), u(rng), u(rng);
        BOOST_TEST((parent * X.act_motion(m) - X.act_force(I * m)).norm() < 1e-13);
        // dI/dt = v x* I - I v x, as 6x6 matrices (crf(v) = -crm(v)^T).
        Vec6 v;
        v << u(rng), u(rng), u(rng), u(rng), u(rng), u(rng);
        const Eigen::Matrix<double, 6, 6> expected =
            -crm(v).transpose() * I.matrix() - I.matrix() * crm(v);
        BOOST_TEST((I.rate(v).matrix() - expected).norm() < 1e-13);
        // And it is the derivative of the inertia of a body that moves with velocity v.
        const double h = 1e-6;
        const Eigen::Matrix<double, 6, 6> fd =
            (I.expressed_in_parent(
                  Transform(Eigen::AngleAxisd(h * v.head<3>().norm(), v.head<3>().normalized())
                                .toRotationMatrix(),
                            h * v.tail<3>()))
                 .matrix() -
             I.expressed_in_parent(
                  Transform(Eigen::AngleAxisd(-h * v.head<3>().norm(), v.head<3>().normalized())
                                .toRotationMatrix(),
                            -h * v.tail<3>()))
                 .matrix()) /
            (2 * h);
        BOOST_TEST((I.rate(v).matrix() - fd).norm() < 1e-8);
    }
}

BOOST_AUTO_TEST_SUITE_END()
