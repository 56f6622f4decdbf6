#ifndef RAPTOR_KINOVA_COLLISION_SPHERES_H
#define RAPTOR_KINOVA_COLLISION_SPHERES_H

// The project's default collision spheres for the Kinova Gen3 (no gripper), written from the
// published joint origins (shared/reference/kinova-gen3-parameters.md): each moving link is
// the segment from its own frame origin (its joint) to the next joint's origin, and is covered
// by spheres spaced at most SPACING apart along that segment. The radii cover a tube around
// each segment of TUBE_RADIUS (arm links) or WRIST_TUBE_RADIUS (wrist links and bracelet),
// our stand-in for the actuator shells (the Gen3's actuators are about 9 cm and 7 cm across);
// tests/KinovaCollisionSpheres.cpp samples those tubes and checks every point is inside a
// sphere. The bracelet also gets a sphere on the camera module.

#include <cmath>
#include <string>
#include <vector>

#include "CollisionAvoidance.h"
#include "Model.h"

namespace RAPTOR {
namespace Kinova {

constexpr double SPACING = 0.08;
constexpr double TUBE_RADIUS = 0.045;
constexpr double WRIST_TUBE_RADIUS = 0.035;

/// Radius that covers a tube of radius rho between spheres spaced s apart: sqrt((s/2)^2 + rho^2).
inline double covering_radius(double tube_radius) {
    return std::sqrt(SPACING * SPACING / 4.0 + tube_radius * tube_radius);
}

/// The moving links with the segment each covers: (link, end point of the segment in that link).
inline std::vector<std::pair<std::string, Eigen::Vector3d>> link_segments() {
    return {{"shoulder_link", Eigen::Vector3d(0, 0.005375, -0.12838)},
            {"half_arm_1_link", Eigen::Vector3d(0, -0.21038, -0.006375)},
            {"half_arm_2_link", Eigen::Vector3d(0, 0.006375, -0.21038)},
            {"forearm_link", Eigen::Vector3d(0, -0.20843, -0.006375)},
            {"spherical_wrist_1_link", Eigen::Vector3d(0, 0.00017505, -0.10593)},
            {"spherical_wrist_2_link", Eigen::Vector3d(0, -0.10593, -0.00017505)},
            {"bracelet_link", Eigen::Vector3d(0, 0, -0.061525)}};
}

inline std::vector<CollisionSphere> collision_spheres() {
    std::vector<CollisionSphere> spheres;
    int link_index = 0;
    for (const auto& [link, end] : link_segments()) {
        const bool wrist = link_index >= 4;
        const double radius = covering_radius(wrist ? WRIST_TUBE_RADIUS : TUBE_RADIUS);
        const int count = static_cast<int>(std::ceil(end.norm() / SPACING)) + 1;
        for (int k = 0; k < count; k++) {
            const Eigen::Vector3d center = end * (static_cast<double>(k) / (count - 1));
            spheres.push_back({link, center, radius, link + "_" + std::to_string(k)});
        }
        link_index++;
    }
    // The vision module on the bracelet, below the tool flange on its +y side (camera_link sits
    // at y = 0.056 in the end-effector frame).
    spheres.push_back({"bracelet_link", Eigen::Vector3d(0, -0.05, -0.06), 0.04, "camera_module"});
    return spheres;
}

}  // namespace Kinova
}  // namespace RAPTOR

#endif
