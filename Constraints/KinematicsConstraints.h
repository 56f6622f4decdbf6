#ifndef RAPTOR_KINEMATICS_CONSTRAINTS_H
#define RAPTOR_KINEMATICS_CONSTRAINTS_H

#include <memory>
#include <optional>

#include "Constraints.h"
#include "ForwardKinematics.h"
#include "Regrid.h"
#include "RotationLog.h"

namespace RAPTOR {

/// A frame's position and/or orientation at chosen time instances, equal to a target or within a
/// tolerance of it. Per instance (in the order given): 3 position rows
/// g = p(t_i) - p_target in [-position_tolerance, position_tolerance], then 3 orientation rows
/// g = log(R_target^T R(t_i)) (rotation vector, rad) in [-rotation_tolerance, rotation_tolerance].
/// The rotation error must stay below pi (where log is undefined), which any start within a
/// half-turn of the target satisfies in practice.
class KinematicsConstraints : public Constraints {
  public:
    KinematicsConstraints(std::shared_ptr<const Model> model, std::shared_ptr<Trajectories> traj,
                          const std::string& frame_name, const std::vector<int>& time_indices,
                          std::optional<Eigen::Vector3d> target_position,
                          std::optional<Eigen::Matrix3d> target_rotation,
                          double position_tolerance = 0.0, double rotation_tolerance = 0.0,
                          const Transform& offset = Transform());

    std::string row_description(int k) const override;
    /// At the same times: the new grid's instances when it holds them all, else a trajectory of
    /// its own on exactly those times (the rows stay pinned to their instants).
    std::shared_ptr<Constraints> on_grid(Regrid& grid) const override;

    std::string frame_name;
    ForwardKinematics fk;
    std::vector<int> time_indices;
    std::optional<Eigen::Vector3d> target_position;
    std::optional<Eigen::Matrix3d> target_rotation;
    double position_tolerance, rotation_tolerance;

  protected:
    void evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) override;
    void fill_bounds() override;

  private:
    int rows_per_instance() const;
    RotationLog log_;
    Eigen::Matrix<double, 9, 9> left_multiply_;  // vec(R_target^T R) = left_multiply_ vec(R)
    MatX pRe_pz_;                                // 9 x L
    MatX scratch_;                               // 9 x L
};

}  // namespace RAPTOR

#endif
