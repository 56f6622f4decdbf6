#include "KinovaCollisionSpheres.h"

#include <boost/test/unit_test.hpp>

#include "DynamicsFixtures.h"
#include "JointTransforms.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_KinovaCollisionSpheres)

using namespace RAPTOR;

BOOST_AUTO_TEST_CASE(segments_are_the_published_joint_origins) {
    // Each segment ends at the next joint's origin in the URDF (or at the tool flange).
    const auto model = test::kinova();
    const auto segments = Kinova::link_segments();
    for (int i = 0; i < 6; i++) {
        BOOST_TEST((segments[i].second - model->joint_placements()[i + 1].p).norm() < 1e-12);
    }
    BOOST_TEST((segments[6].second - model->frame("end_effector_link").placement.p).norm() < 1e-12);
}

BOOST_AUTO_TEST_CASE(spheres_cover_every_link_tube) {
    // Sample each link's tube (segment, radius TUBE_RADIUS or WRIST_TUBE_RADIUS): every sampled
    // point must lie inside a sphere on that link.
    const auto spheres = Kinova::collision_spheres();
    int link_index = 0;
    double worst_margin = 1.0;
    for (const auto& [link, end] : Kinova::link_segments()) {
        const double rho = link_index >= 4 ? Kinova::WRIST_TUBE_RADIUS : Kinova::TUBE_RADIUS;
        const Eigen::Vector3d axis = end.normalized();
        const Eigen::Vector3d u = axis.unitOrthogonal(), w = axis.cross(u);
        for (int a = 0; a <= 100; a++) {
            for (int b = 0; b < 36; b++) {
                for (double r : {0.0, 0.5 * rho, rho}) {
                    const double angle = 2 * M_PI * b / 36;
                    const Eigen::Vector3d p =
                        end * (a / 100.0) + r * (std::cos(angle) * u + std::sin(angle) * w);
                    double margin = -1.0;
                    for (const auto& s : spheres) {
                        if (s.frame == link) {
                            margin = std::max(margin, s.radius - (p - s.center).norm());
                        }
                    }
                    worst_margin = std::min(worst_margin, margin);
                }
            }
        }
        link_index++;
    }
    BOOST_TEST_MESSAGE("smallest margin inside a sphere: " << worst_margin);
    BOOST_TEST(worst_margin >= -1e-12);
}

BOOST_AUTO_TEST_CASE(every_moving_body_has_spheres) {
    const auto model = test::kinova();
    std::vector<int> count(7, 0);
    for (const auto& s : Kinova::collision_spheres()) {
        count[model->frames()[model->frame_id(s.frame)].body]++;
    }
    for (int c : count) {
        BOOST_TEST(c >= 2);
    }
}

BOOST_AUTO_TEST_SUITE_END()
