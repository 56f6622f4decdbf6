#include "ExcitingTrajectory.h"

#include <cmath>
#include <random>

#include "AccelerationLimits.h"
#include "JointLimits.h"
#include "TorqueLimits.h"
#include "TrajectoryTerminalConstraints.h"
#include "VelocityLimits.h"

namespace RAPTOR {

namespace {

VecX or_default(const VecX& given, const VecX& fallback, const char* name, int nv) {
    if (given.size() == 0) {
        return fallback;
    }
    check_size("ExcitingTrajectoryProblem", name, given.size(), nv);
    return given;
}

}  // namespace

ExcitingTrajectoryProblem::ExcitingTrajectoryProblem(std::shared_ptr<const Model> model_in,
                                                     std::shared_ptr<const BaseParameters> base_in,
                                                     const ExcitationSettings& settings_in)
    : model(std::move(model_in)), base(std::move(base_in)), settings(settings_in) {
    if (!model || !base) {
        throw RaptorError("ExcitingTrajectoryProblem: model or base parameters are null");
    }
    const int nv = model->nv();
    if (!(settings.duration > 0.0) || settings.instances < 2 || settings.harmonics < 1) {
        throw RaptorError(
            "ExcitingTrajectoryProblem: need duration > 0, instances >= 2 and "
            "harmonics >= 1");
    }
    settings.q_start = or_default(settings.q_start, VecX::Zero(nv), "q_start", nv);
    settings.position_lower =
        or_default(settings.position_lower, model->position_lower(), "position_lower", nv);
    settings.position_upper =
        or_default(settings.position_upper, model->position_upper(), "position_upper", nv);
    settings.velocity_limit =
        or_default(settings.velocity_limit, model->velocity_limits(), "velocity_limit", nv);
    settings.torque_limit =
        or_default(settings.torque_limit, model->effort_limits(), "torque_limit", nv);
    if (settings.acceleration_limit.size() != 0) {
        check_size("ExcitingTrajectoryProblem", "acceleration_limit",
                   settings.acceleration_limit.size(), nv);
    }
    cost_trajectory =
        make_trajectory(make_time_grid(settings.duration, settings.instances, Uniform));
    excitation = std::make_shared<ExcitationCost>(cost_trajectory, base, settings.criterion);
    if (settings.constraint_instances < 0 || settings.constraint_instances == 1) {
        throw RaptorError("ExcitingTrajectoryProblem: constraint_instances must be 0 or >= 2");
    }
    add_blocks(settings.constraint_instances > 0
                   ? make_time_grid(settings.duration, settings.constraint_instances, Uniform)
                   : cost_trajectory->tspan);

    // Initial guess: random coefficients, then the offsets c_j put q(0) at q_start; q_d(0) and
    // q_dd(0) are left to the constraints.
    const int n = settings.harmonics, block = 2 * n + 1;
    const double w = 2.0 * M_PI / settings.duration;
    std::mt19937 rng(settings.seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    initial_guess = VecX::Zero(traj->varLength);
    for (int j = 0; j < nv; j++) {
        double q0 = 0.0;
        for (int l = 1; l <= n; l++) {
            const double a = 0.15 * u(rng) / l, b = 0.15 * u(rng) / l;
            initial_guess(j * block + 2 * (l - 1)) = a;
            initial_guess(j * block + 2 * (l - 1) + 1) = b;
            q0 -= b / (l * w);
        }
        initial_guess(j * block + 2 * n) = settings.q_start(j) - q0;
    }
}

std::shared_ptr<FixedFrequencyFourierCurves> ExcitingTrajectoryProblem::make_trajectory(
    const VecX& tspan) const {
    return std::make_shared<FixedFrequencyFourierCurves>(tspan, model->nv(), settings.harmonics,
                                                         2.0 * M_PI / settings.duration);
}

void ExcitingTrajectoryProblem::add_blocks(const VecX& tspan) {
    const int nv = model->nv();
    traj = tspan.size() == cost_trajectory->tspan.size() && tspan == cost_trajectory->tspan
               ? cost_trajectory
               : make_trajectory(tspan);
    // The margins belong to the optimization's grid, not to the fine grid that verifies it.
    const int optimization_instances =
        settings.constraint_instances > 0 ? settings.constraint_instances : settings.instances;
    const bool margins = tspan.size() == optimization_instances;
    const auto with_margin = [margins](std::shared_ptr<Constraints> block, double margin) {
        if (margins) {
            block->repair_margin = margin;
        }
        return block;
    };
    add_constraint(
        with_margin(std::make_shared<JointLimits>(traj, settings.position_lower,
                                                  settings.position_upper, model->joint_names()),
                    settings.position_margin));
    add_constraint(
        with_margin(std::make_shared<VelocityLimits>(traj, -settings.velocity_limit,
                                                     settings.velocity_limit, model->joint_names()),
                    settings.velocity_margin));
    if (settings.acceleration_limit.size()) {
        add_constraint(with_margin(
            std::make_shared<AccelerationLimits>(traj, -settings.acceleration_limit,
                                                 settings.acceleration_limit, model->joint_names()),
            settings.acceleration_margin));
    }
    dynamics = std::make_shared<InverseDynamics>(model, traj);
    add_constraint(with_margin(std::make_shared<TorqueLimits>(dynamics, settings.torque_limit),
                               settings.torque_margin));
    add_constraint(std::make_shared<TrajectoryInitialConstraints>(traj, settings.q_start,
                                                                  VecX::Zero(nv), VecX::Zero(nv)));
    if (!settings.spheres.empty() && (!settings.boxes.empty() || settings.self_collision)) {
        add_constraint(std::make_shared<CollisionAvoidance>(
            model, traj, settings.spheres, settings.boxes, std::vector<SphereObstacle>{},
            settings.safety_margin, settings.self_collision));
    }
    add_cost(excitation, 1.0);
}

bool ExcitingTrajectoryProblem::build_on_grid(const VecX& tspan) {
    // Uniform grids only (the fine-grid check's): a repair then tightens the failing blocks'
    // margins on the same grid (Optimizer::solve's fallback) instead of adding instances, which
    // made each re-solve of this nonconvex cost wander off and never settled in 4 rounds.
    const int n = static_cast<int>(tspan.size());
    if (n < 2 || std::abs(tspan(0)) > 1e-12 || std::abs(tspan(n - 1) - settings.duration) > 1e-9) {
        return false;
    }
    const double h = settings.duration / (n - 1);
    for (int i = 1; i < n; i++) {
        if (std::abs(tspan(i) - tspan(i - 1) - h) > 1e-9 * h) {
            return false;
        }
    }
    add_blocks(tspan);
    return true;
}

}  // namespace RAPTOR
