#ifndef RAPTOR_EXCITING_TRAJECTORY_H
#define RAPTOR_EXCITING_TRAJECTORY_H

#include <memory>
#include <vector>

#include "CollisionAvoidance.h"
#include "ExcitationCost.h"
#include "FourierCurves.h"
#include "InverseDynamics.h"
#include "Optimizer.h"

namespace RAPTOR {

/// The experiment to design. Limits left empty come from the model (position, velocity, effort
/// limits; no acceleration limit).
struct ExcitationSettings {
    double duration = 10.0;  // T (s); base frequency w = 2 pi / T, so the motion is periodic
    int instances = 128;     // N, uniform over [0, T], where the cost is taken
    /// The limits and collision avoidance on a uniform grid of this many instances (0: the
    /// cost's N). A denser grid keeps a motion pressed against its limits within them between
    /// the instances, which the fine-grid check verifies.
    int constraint_instances = 0;
    int harmonics = 5;  // per joint
    ExcitationCriterion criterion = ExcitationCriterion::LogDeterminant;
    VecX q_start;  // dim nv: the rest pose it starts (and, periodic, ends) at, with q_d = q_dd = 0
    VecX position_lower, position_upper;  // dim nv each (infinite entries: unlimited)
    VecX velocity_limit, acceleration_limit, torque_limit;  // dim nv each, symmetric
    /// Margins at the instances (Constraints::repair_margin, absolute, on each side): the limits
    /// are tightened by these on the optimization's grid only, so that a motion pressed against
    /// them stays within the limits themselves between the instances, which is what the
    /// fine-grid check verifies (rad, rad/s, rad/s^2, N m; 0: none).
    double position_margin = 0.0, velocity_margin = 0.0, acceleration_margin = 0.0,
           torque_margin = 0.0;
    std::vector<CollisionSphere> spheres;  // the arm's spheres, for collision avoidance
    std::vector<BoxObstacle> boxes;        // obstacles (the table, walls)
    bool self_collision = false;
    double safety_margin = 0.0;
    unsigned seed = 1;  // the initial guess's random coefficients
};

/// An exciting trajectory for identification (Swevers et al., "Optimal robot excitation and
/// identification", IEEE T-RA 13(5), 1997): FixedFrequencyFourierCurves coefficients z that
/// minimize ExcitationCost (-log det of the base information matrix, or the log condition
/// number) subject to the joint, velocity, acceleration and torque limits and collision
/// avoidance at the N instances, starting at rest at q_start. The cost keeps its own uniform
/// N-instance grid; the limits are verified on a fine grid and repaired (Optimizer::solve) by
/// tightening their margins at the instances. The initial guess: random coefficients (seeded),
/// velocity amplitudes 0.15 / l rad/s per harmonic l, shifted to start at rest at q_start.
class ExcitingTrajectoryProblem : public Optimizer {
  public:
    ExcitingTrajectoryProblem(std::shared_ptr<const Model> model,
                              std::shared_ptr<const BaseParameters> base,
                              const ExcitationSettings& settings);

    /// Uniform grids over [0, T] only: the fine-grid check builds one; a repair's non-uniform
    /// grid is refused, so Optimizer::solve tightens the failing limits' margins instead.
    bool build_on_grid(const VecX& tspan) override;

    std::shared_ptr<const Model> model;
    std::shared_ptr<const BaseParameters> base;
    ExcitationSettings settings;
    std::shared_ptr<FixedFrequencyFourierCurves> cost_trajectory;  // the cost's N-instance grid
    std::shared_ptr<ExcitationCost> excitation;
    std::shared_ptr<InverseDynamics> dynamics;

    /// The trajectory z describes, on any grid (to sample or simulate it).
    std::shared_ptr<FixedFrequencyFourierCurves> make_trajectory(const VecX& tspan) const;

  private:
    void add_blocks(const VecX& tspan);
};

}  // namespace RAPTOR

#endif
