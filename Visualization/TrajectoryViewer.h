#ifndef RAPTOR_TRAJECTORY_VIEWER_H
#define RAPTOR_TRAJECTORY_VIEWER_H

#include <memory>
#include <string>
#include <vector>

#include "CollisionAvoidance.h"
#include "Model.h"
#include "Trajectories.h"

namespace RAPTOR {

/// What the page shows besides the motion.
struct ViewerScene {
    std::shared_ptr<const Model> model;
    /// The URDF the model came from: its <visual> boxes, cylinders, spheres and STL meshes are
    /// drawn (empty: model->source()). A link without usable visuals gets capsules along its
    /// segments.
    std::string urdf_path;
    /// Folders that hold ROS packages, for package://NAME/... mesh URIs (ROS_PACKAGE_PATH,
    /// when set, is searched too; a folder named NAME above the URDF as well).
    std::vector<std::string> package_dirs;
    std::vector<CollisionSphere> spheres;
    std::vector<BoxObstacle> boxes;
    std::vector<SphereObstacle> sphere_obstacles;
    std::vector<CylinderObstacle> cylinders;
    /// The frame whose path is drawn as a line (empty: the last frame).
    std::string end_effector;
    /// Limits drawn with the curves, dim nv (empty: the model's; +-inf: none).
    VecX q_lower, q_upper, velocity, torque;
    std::string title = "RAPTOR trajectory";
};

/// The motion: joint positions, velocities, accelerations at increasing times.
struct ViewerSamples {
    VecX t;
    std::vector<VecX> q, q_d, q_dd;  // q_d and q_dd may be empty (zero)
};

/// The samples of a trajectory at z on its own grid (a fine uniform one, for the page).
ViewerSamples sample_trajectory(Trajectories& trajectory, const VecX& z);

struct ViewerResult {
    bool written = false;
    std::string path;
    /// Why it was not written (three.js missing), or "" when it was.
    std::string skipped;
    /// Also shown in the page and printed to the browser console: meshes that could not be
    /// resolved or read (a capsule is drawn instead).
    std::vector<std::string> warnings;
};

/// Writes a single self-contained HTML file (three.js from Debian's libjs-three embedded; it
/// works offline, without a server): the robot's links, collision spheres (toggle), obstacles
/// (translucent), the end-effector path, the base frame and a floor grid in 3D with orbit and
/// zoom; a time slider with play/pause, speed and loop; at each time the joint values and
/// torques and the smallest sphere-obstacle clearance (the pair named); position, velocity and
/// torque curves with their limits, a cursor on the slider's time, violations in red.
/// Every pose in the page comes from RAPTOR's forward kinematics at the samples (written into
/// the page as data); torques from RNEA. Throws RaptorError on bad input (sizes, unknown
/// frames) or when the file cannot be written; returns skipped when three.js was not found at
/// configure time or is gone.
ViewerResult write_trajectory_html(const std::string& path, const ViewerScene& scene,
                                   const ViewerSamples& samples);

/// True when three.js was found at configure time (the viewer can be written).
bool trajectory_viewer_available();

}  // namespace RAPTOR

#endif
