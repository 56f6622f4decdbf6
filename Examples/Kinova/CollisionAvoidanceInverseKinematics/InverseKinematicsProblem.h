#ifndef RAPTOR_KINOVA_INVERSE_KINEMATICS_PROBLEM_H
#define RAPTOR_KINOVA_INVERSE_KINEMATICS_PROBLEM_H

// The example's problem, in a header so that tests/Optimizer.cpp checks its assembled
// derivatives too.

#include <cmath>

#include "KinovaCollisionSpheres.h"
#include "KinovaConstants.h"
#include "RAPTOR.h"

namespace RAPTOR {
namespace Kinova {

/// The example's target: the tool flange just beyond the wall, 0.45 m out and 0.42 m up,
/// pointing down (tool z axis along -z of the base) and turned 0.3 rad about it.
inline Eigen::Vector3d inverse_kinematics_target_position() {
    return Eigen::Vector3d(0.35, -0.35, 0.42);
}
inline Eigen::Matrix3d inverse_kinematics_target_rotation() {
    return (Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()) *
            Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()))
        .toRotationMatrix();
}

class InverseKinematicsProblem : public Optimizer {
  public:
    void set_parameters(std::shared_ptr<const Model> model, const VecX& q_start,
                        const Eigen::Vector3d& p_target, const Eigen::Matrix3d& R_target,
                        const std::vector<BoxObstacle>& boxes) {
        traj = std::make_shared<Plain>(model->nv());
        add_constraint(std::make_shared<JointLimits>(
            traj, Eigen::Map<const VecX>(Kinova::JOINT_LIMITS_LOWER, 7),
            Eigen::Map<const VecX>(Kinova::JOINT_LIMITS_UPPER, 7), model->joint_names()));
        collision = std::make_shared<CollisionAvoidance>(
            model, traj, Kinova::collision_spheres(), boxes, std::vector<SphereObstacle>{}, 0.01);
        add_constraint(collision);
        pose = std::make_shared<KinematicsConstraints>(model, traj, "end_effector_link",
                                                       std::vector<int>{0}, p_target, R_target);
        add_constraint(pose);
        add_cost(std::make_shared<TargetConfiguration>(traj, q_start, std::vector<int>{0}));
        initial_guess = q_start;
    }
    std::shared_ptr<CollisionAvoidance> collision;
    std::shared_ptr<KinematicsConstraints> pose;
};

}  // namespace Kinova
}  // namespace RAPTOR

#endif
