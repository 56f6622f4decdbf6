#ifndef RAPTOR_TARGET_POSE_H
#define RAPTOR_TARGET_POSE_H

#include <memory>
#include <optional>

#include "Costs.h"
#include "ForwardKinematics.h"
#include "Regrid.h"

namespace RAPTOR {

/// Reaching a pose with a frame at chosen instances:
///   f = sum_i w_p |p(t_i) - p_des|^2 + w_R |R(t_i) - R_des|_F^2,
/// the squared Frobenius distance of rotations (= 4 (1 - cos theta) for an error angle theta),
/// smooth everywhere, unlike the logarithm used by KinematicsConstraints. Either target may be
/// left out.
class TargetPose : public Costs {
  public:
    TargetPose(std::shared_ptr<const Model> model, std::shared_ptr<Trajectories> traj,
               const std::string& frame, const std::vector<int>& instances,
               std::optional<Eigen::Vector3d> p_des, std::optional<Eigen::Matrix3d> R_des,
               double position_weight = 1.0, double rotation_weight = 1.0,
               const Transform& offset = Transform());
    /// At the same times (nullptr when the new grid does not hold them all).
    std::shared_ptr<Costs> on_grid(Regrid& grid) const override;

    std::string frame;

    ForwardKinematics fk;
    std::vector<int> instances;
    std::optional<Eigen::Vector3d> p_des;
    std::optional<Eigen::Matrix3d> R_des;
    double position_weight, rotation_weight;

  protected:
    void evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) override;
};

}  // namespace RAPTOR

#endif
