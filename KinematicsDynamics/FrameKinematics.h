#ifndef RAPTOR_FRAME_KINEMATICS_H
#define RAPTOR_FRAME_KINEMATICS_H

#include <array>
#include <memory>
#include <vector>

#include "Model.h"

namespace RAPTOR {

/// Forward kinematics of one frame at one configuration q, with exact first and second
/// derivatives. The frame is a model frame (any URDF link, merged ones included) followed by
/// an optional extra offset: pose = pose(frame) * offset.
///
/// With o_k the origin and w_k the world axis of joint k, and p the frame position:
///   revolute k:  dp/dq_k = w_k x (p - o_k),  dR/dq_k = skew(w_k) R,  angular Jacobian w_k;
///   prismatic k: dp/dq_k = w_k,              dR/dq_k = 0.
/// For joints k before m on the frame's chain (k = m included), everything past k turns with
/// it: d2p/dq_k dq_m = w_k x dp/dq_m and d2R/dq_k dq_m = skew(w_k) skew(w_m) R when k is
/// revolute, 0 when prismatic. Joints off the chain give zero columns. With mimic joints these
/// are body-level columns (one per moving body, the joints above), mapped to the DOFs by
/// J = J_body G and H = G^T H_body G (Model, JointTransforms.h).
class FrameKinematics {
  public:
    FrameKinematics(std::shared_ptr<const Model> model, const std::string& frame_name,
                    const Transform& offset = Transform());

    /// Fills position and rotation; with compute_derivatives the Jacobians; with compute_hessian
    /// (implies derivatives) the Hessians. q has dim nv.
    void compute(const VecX& q, bool compute_derivatives = true, bool compute_hessian = false);

    /// Roll-pitch-yaw of the rotation (URDF convention) and its Jacobian
    /// d(rpy)/dq = E(rpy)^-1 * jacobian_rotation (3 x nv), from the last compute() with
    /// derivatives. Throws RaptorError at |pitch| = pi/2, where roll and yaw are not defined.
    void compute_rpy();

    std::shared_ptr<const Model> model;
    int frame_id = -1;
    Transform offset;
    /// Bodies on the path from the base to the frame's body, in tree order (their joints move
    /// the frame).
    std::vector<int> chain;
    /// The DOFs that move the frame (those of the chain's bodies), in increasing order: the
    /// nonzero columns of the Jacobians.
    std::vector<int> dofs;

    Eigen::Vector3d position = Eigen::Vector3d::Zero();      // in the base frame
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // frame axes in the base frame
    MatX jacobian_position;                                  // 3 x nv
    MatX jacobian_rotation;  // 3 x nv, angular velocity (base frame)
    /// d2 p_r / dq dq for r = x, y, z: nv x nv each.
    std::array<MatX, 3> hessian_position;
    /// d2 R(r, c) / dq dq, index r + 3 c (column-major entries of R): nv x nv each.
    std::array<MatX, 9> hessian_rotation;
    Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
    MatX jacobian_rpy;  // 3 x nv

    /// 3 x nb: the Jacobians' body-level columns (column b: the motion of body b's joint), what
    /// add_weighted_position_hessian takes; the same matrices as jacobian_position and
    /// jacobian_rotation when the model has no mimic joints.
    const MatX& body_jacobian_position() const {
        return mimic_ ? body_jacobian_position_ : jacobian_position;
    }
    const MatX& body_jacobian_rotation() const {
        return mimic_ ? body_jacobian_rotation_ : jacobian_rotation;
    }

  private:
    /// The Hessians of the chain pairs (body level) from the Jacobians' body-level columns.
    void chain_hessians();

    bool mimic_ = false;
    VecX q_body_;              // with mimic joints: the bodies' joint values
    int frame_joint_ = -1;     // the body carrying the frame
    Transform frame_in_body_;  // frame placement times offset, composed once
    std::vector<Transform> X_world_;
    std::vector<Eigen::Vector3d> axis_world_;
    // With mimic joints only: body-level Jacobians (3 x nb) and Hessians (nb x nb).
    MatX body_jacobian_position_, body_jacobian_rotation_;
    std::array<MatX, 3> body_hessian_position_;
    std::array<MatX, 9> body_hessian_rotation_;
};

/// H += sum_r gamma_r d2 p_r / dq dq (nv x nv) for a frame on `chain` (bodies), from its
/// body-level Jacobians (3 x nb each: FrameKinematics::body_jacobian_position() and
/// body_jacobian_rotation(), which are the joint-space Jacobians without mimic joints),
/// without forming the three Hessians: body entry (k, m), k before m on the chain or k = m, is
/// gamma . (w_k x dp/dq_m) for revolute k and 0 for prismatic k; it is added at the bodies'
/// DOFs times their multipliers.
void add_weighted_position_hessian(const Model& model, const std::vector<int>& chain,
                                   const MatX& jacobian_position, const MatX& jacobian_rotation,
                                   const Eigen::Vector3d& gamma, MatX& H);

}  // namespace RAPTOR

#endif
