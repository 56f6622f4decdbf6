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
    /// On N = 16 Chebyshev instances, or on the given ones (over [0, 1]).
    void set_parameters(std::shared_ptr<const Model> model_in, const VecX& tspan = VecX()) {
        model = std::move(model_in);
        const VecX zero = VecX::Zero(7);
        traj = tspan.size() > 0
                   ? std::make_shared<ArmourBezierCurves>(tspan, 7, zero, zero, zero)
                   : std::make_shared<ArmourBezierCurves>(1.0, 16, 7, Chebyshev, zero, zero, zero);
        auto dynamics = std::make_shared<InverseDynamics>(model, traj);
        const VecX velocity = Eigen::Map<const VecX>(Kinova::VELOCITY_LIMITS, 7);
        add_constraint(std::make_shared<JointLimits>(
            traj, Eigen::Map<const VecX>(Kinova::JOINT_LIMITS_LOWER, 7),
            Eigen::Map<const VecX>(Kinova::JOINT_LIMITS_UPPER, 7)));
        add_constraint(std::make_shared<VelocityLimits>(traj, -velocity, velocity));
        add_constraint(std::make_shared<TorqueLimits>(
            dynamics, Eigen::Map<const VecX>(Kinova::TORQUE_LIMITS, 7)));
        add_constraint(std::make_shared<CollisionAvoidance>(model, traj,
                                                            Kinova::collision_spheres(), boxes()));
        // The cost at the middle instance of the original grid (t_8 of 16 Chebyshev instances):
        // on a refined grid, the instance at that same time.
        const ArmourBezierCurves original(1.0, 16, 7, Chebyshev, zero, zero, zero);
        int middle = 0;
        for (int i = 0; i < traj->N; i++) {
            if (std::abs(traj->tspan(i) - original.tspan(8)) <
                std::abs(traj->tspan(middle) - original.tspan(8))) {
                middle = i;
            }
        }
        add_cost(
            std::make_shared<TargetConfiguration>(traj, VecX::Ones(7), std::vector<int>{middle}));
        initial_guess = zero;
    }

    bool build_on_grid(const VecX& tspan) override {
        set_parameters(model, tspan);
        return true;
    }

    /// 5 boxes of 0.1 m at (10, 0, 0.3 i): out of reach.
    static std::vector<BoxObstacle> boxes() {
        std::vector<BoxObstacle> out;
        for (int i = 0; i < 5; i++) {
            BoxObstacle box;
            box.center = Eigen::Vector3d(10.0, 0.0, 0.3 * i);
            box.half_sizes = Eigen::Vector3d::Constant(0.05);
            box.name = "box_" + std::to_string(i);
            out.push_back(box);
        }
        return out;
    }

    std::shared_ptr<const Model> model;
};

/// The reference scene's Ipopt options (the peers' defaults: monotone barrier, bound_push and
/// bound_frac 0.01, tol = constr_viol_tol = 1e-4) with the given linear solver, silent.
inline SolverSettings reference_scene_settings(const std::string& solver) {
    SolverSettings settings;
    settings.tol = 1e-4;
    settings.max_iter = 3000;
    settings.mu_strategy = "monotone";
    settings.bound_push = 0.01;
    settings.bound_frac = 0.01;
    settings.quiet = true;
    settings.linear_solver = solver;
    return settings;
}

inline Ipopt::SmartPtr<Ipopt::IpoptApplication> reference_scene_ipopt(const std::string& solver) {
    return make_ipopt(reference_scene_settings(solver));
}

}  // namespace bench
}  // namespace RAPTOR

#endif
