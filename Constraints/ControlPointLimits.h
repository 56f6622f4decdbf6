#ifndef RAPTOR_CONTROL_POINT_LIMITS_H
#define RAPTOR_CONTROL_POINT_LIMITS_H

#include <memory>

#include "BSplineCurves.h"
#include "Constraints.h"
#include "Regrid.h"
#include "TimeScaled.h"

namespace RAPTOR {

/// A velocity or acceleration limit that holds for every t in [0, T], not at instances: the
/// order-th derivative of a B-spline is a B-spline whose control points D are linear in z
/// (BSplineCurves::derivative_control_points), and the curve lies in their convex hull, so
/// |D_ji| <= L_j for every control point i of joint j bounds |d^k q_j / dt^k| everywhere.
///
/// traj is a BSplineCurves (fixed T): one row per bounded joint j and derivative control point
/// i, g = D_ji(z) in [-L_j, L_j]; or a TimeScaled around a BSplineCurves on [0, 1] (the
/// duration free, z = (z_path, T)): D scales by 1 / T^k, and two rows per point keep the block
/// polynomial (linear for k = 1):
///   upper: D_ji(z_path) - L_j T^k <= 0,   lower: D_ji(z_path) + L_j T^k >= 0.
/// Joints with an infinite limit get no rows. Rows are not tied to an instance
/// (row_instance = -1), so the fine-grid verification has nothing to add for them.
class ControlPointLimits : public Constraints {
  public:
    /// order: 1 (velocity) or 2 (acceleration), at most the B-spline's degree; limit: dim Nact,
    /// each > 0 (+inf: no rows for that joint). RaptorError otherwise, or when traj is neither
    /// of the two kinds.
    ControlPointLimits(std::shared_ptr<Trajectories> traj, int order, const VecX& limit,
                       std::vector<std::string> joint_names = {});

    std::string row_description(int k) const override;
    void weighted_hessian(const VecX& z, const VecX& lambda, MatX& H) override;
    std::shared_ptr<Constraints> on_grid(Regrid& grid) const override;

    std::shared_ptr<Trajectories> traj;
    int order = 1;
    VecX limit;
    std::vector<std::string> joint_names;

    /// Per row: joint, derivative control point, and side (+1 upper, -1 lower, 0 both: the
    /// fixed-duration rows).
    struct Row {
        int joint = 0, point = 0, side = 0;
    };
    std::vector<Row> rows;

  protected:
    /// The rows of any linear map of each joint's control points: D of one joint = M * its
    /// control points (M: rows x control_points), for SampledDerivativeLimits.
    ControlPointLimits(std::string name, std::shared_ptr<Trajectories> traj, int order,
                       const VecX& limit, std::vector<std::string> joint_names, MatX M);
    void evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) override;
    void fill_bounds() override;

  private:
    const BSplineCurves* spline_ = nullptr;  // traj itself or the TimeScaled's path
    int duration_index_ = -1;                // -1 for a fixed duration
    int control_points_ = 0;
    /// (control_points - order) x control_points: D of one joint = M * its control points.
    MatX M_;
};

/// ControlPointLimits' rows at given instants instead of at the control points: |d^k q_j / dt^k|
/// <= L_j at the parameters `instants` of the B-spline (times of its own span; for a TimeScaled,
/// of its path on [0, 1], so t = s T), each row the order-th derivative of the B-spline's basis
/// there times joint j's control points, scaled by 1 / T^k the same way. Unlike the hull rows
/// these hold at the instants only: between them the derivative may exceed the limit (a cheap
/// surrogate of the true extreme where a later rule makes the limits hold for every t, as the
/// motion planner's exact duration rule does). order: 1 or 2. RaptorError for an instant outside
/// the span or a trajectory ControlPointLimits refuses.
class SampledDerivativeLimits : public ControlPointLimits {
  public:
    SampledDerivativeLimits(std::shared_ptr<Trajectories> traj, int order, const VecX& limit,
                            const VecX& instants, std::vector<std::string> joint_names = {});

    std::string row_description(int k) const override;
    std::shared_ptr<Constraints> on_grid(Regrid& grid) const override;

    VecX instants;
};

}  // namespace RAPTOR

#endif
