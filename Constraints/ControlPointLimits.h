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
    void evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) override;
    void fill_bounds() override;

  private:
    const BSplineCurves* spline_ = nullptr;  // traj itself or the TimeScaled's path
    int duration_index_ = -1;                // -1 for a fixed duration
    int control_points_ = 0;
    /// (control_points - order) x control_points: D of one joint = M * its control points.
    MatX M_;
};

}  // namespace RAPTOR

#endif
