// The reference scene sized like the peers' Kinova example (issue: performance):
// ArmourBezierCurves, T = 1 s, N = 16 Chebyshev instances, start at rest at q = 0, cost
// |q(t_8) - q_des|^2 with q_des = 1 rad for every joint, 5 boxes of 0.1 m at (10, 0, 0.3 i)
// (out of reach), joint, velocity and torque limits (+-90 N m joints 1-4, +-45 N m joints 5-7),
// exact Hessian, initial guess z = 0, tol = constr_viol_tol = 1e-4, Ipopt's default barrier.
#ifndef RAPTOR_BENCHMARKS_REFERENCE_SCENE_H
#define RAPTOR_BENCHMARKS_REFERENCE_SCENE_H

#include <IpIpoptApplication.hpp>

#include "KinovaCollisionSpheres.h"
#include "KinovaConstants.h"
#include "RAPTOR.h"

namespace RAPTOR {
namespace bench {

class ReferenceScene : public Optimizer {
  public:
    void set_parameters(std::shared_ptr<const Model> model) {
        const VecX zero = VecX::Zero(7);
        traj = std::make_shared<ArmourBezierCurves>(1.0, 16, 7, Chebyshev, zero, zero, zero);
        auto dynamics = std::make_shared<InverseDynamics>(model, traj);
        const VecX velocity = Eigen::Map<const VecX>(Kinova::VELOCITY_LIMITS, 7);
        add_constraint(std::make_shared<JointLimits>(
            traj, Eigen::Map<const VecX>(Kinova::JOINT_LIMITS_LOWER, 7),
            Eigen::Map<const VecX>(Kinova::JOINT_LIMITS_UPPER, 7)));
        add_constraint(std::make_shared<VelocityLimits>(traj, -velocity, velocity));
        add_constraint(std::make_shared<TorqueLimits>(
            dynamics, Eigen::Map<const VecX>(Kinova::TORQUE_LIMITS, 7)));
        std::vector<BoxObstacle> boxes;
        for (int i = 0; i < 5; i++) {
            BoxObstacle box;
            box.center = Eigen::Vector3d(10.0, 0.0, 0.3 * i);
            box.half_sizes = Eigen::Vector3d::Constant(0.05);
            box.name = "box_" + std::to_string(i);
            boxes.push_back(box);
        }
        add_constraint(
            std::make_shared<CollisionAvoidance>(model, traj, Kinova::collision_spheres(), boxes));
        add_cost(std::make_shared<TargetConfiguration>(traj, VecX::Ones(7), std::vector<int>{8}));
        initial_guess = zero;
    }
};

/// The reference scene's Ipopt options (the peers' defaults) with the given linear solver.
inline Ipopt::SmartPtr<Ipopt::IpoptApplication> reference_scene_ipopt(const std::string& solver) {
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    app->Options()->SetNumericValue("tol", 1e-4);
    app->Options()->SetNumericValue("constr_viol_tol", 1e-4);
    set_linear_solver(*app, solver);
    app->Options()->SetStringValue("hessian_approximation", "exact");
    app->Options()->SetIntegerValue("print_level", 0);
    app->Initialize();
    return app;
}

}  // namespace bench
}  // namespace RAPTOR

#endif
