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
    int instances = 128;     // N, uniform over [0, T], where the cost and the limits are taken
    int harmonics = 5;       // per joint
    ExcitationCriterion criterion = ExcitationCriterion::LogDeterminant;
    VecX q_start;  // dim nv: the rest pose it starts (and, periodic, ends) at, with q_d = q_dd = 0
    VecX position_lower, position_upper;  // dim nv each (infinite entries: unlimited)
    VecX velocity_limit, acceleration_limit, torque_limit;  // dim nv each, symmetric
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
/// N-instance grid; the limits are verified on a fine grid and repaired (Optimizer::solve) on
/// denser grids without changing the cost. The initial guess: random coefficients (seeded),
/// velocity amplitudes 0.15 / l rad/s per harmonic l, shifted to start at rest at q_start.
class ExcitingTrajectoryProblem : public Optimizer {
  public:
    ExcitingTrajectoryProblem(std::shared_ptr<const Model> model,
                              std::shared_ptr<const BaseParameters> base,
                              const ExcitationSettings& settings);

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
