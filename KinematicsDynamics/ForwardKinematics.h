#ifndef RAPTOR_FORWARD_KINEMATICS_H
#define RAPTOR_FORWARD_KINEMATICS_H

#include <memory>
#include <vector>

#include "EvaluationCache.h"

#include "FrameKinematics.h"
#include "Trajectories.h"

namespace RAPTOR {

/// Forward kinematics of one frame along a trajectory: at each of the trajectory's N instances,
/// the frame's pose and its derivatives with respect to the decision vector z, by the chain
/// rule through the trajectory's pq_pz and pq_pz_pz.
///
/// Results (filled by compute; L = traj->varLength):
///   position(i)          Vector3d, in the base frame
///   rotation(i)          Matrix3d, frame axes in the base frame
///   pp_pz(i)             3 x L: Jacobian of the position
///   pw_pz(i)             3 x L: Jacobian of the rotation in angular-velocity form
///                        (dR = skew(pw_pz(i) dz) R)
///   pR_pz(i)             9 x L: Jacobian of the entries of R, index r + 3 c
///   pp_pq(i), pw_pq(i)   3 x nv: the frame's joint-space Jacobians at q(i) (position;
///                        angular velocity, i.e. the world joint axes), for chain rules done
///                        in joint space (see add_weighted_position_hessian)
///   pp_pz_pz(r, i)       L x L: Hessian of position coordinate r (3 x N array)
///   pR_pz_pz(e, i)       L x L: Hessian of rotation entry e = r + 3 c (9 x N array)
/// Hessian arrays are allocated on the first call that asks for them, and so are the z-Jacobian
/// arrays (pp_pz, pw_pz, pR_pz) when the object was built without z_jacobians (until then they
/// are empty). With position_only, the rotation's derivatives are not computed.
class ForwardKinematics {
  public:
    ForwardKinematics(std::shared_ptr<const Model> model, std::shared_ptr<Trajectories> traj,
                      const std::string& frame_name, const Transform& offset = Transform(),
                      bool position_only = false, bool z_jacobians = true);
    virtual ~ForwardKinematics() = default;

    /// Computes the trajectory, then the kinematics; same caching rules as Trajectories.
    void compute(const VecX& z, bool compute_derivatives = true, bool compute_hessian = false);
    /// Computes only at these instances (ascending, each in [0, N)) from now on: the results at
    /// the others keep what they held (before any compute: position and derivatives zero,
    /// rotation the identity). Empty, the default: every instance. A collision block whose
    /// sphere has rows at a few instances asks for those. Forgets the cached evaluation;
    /// RaptorError naming the frame for a bad list.
    void set_instances(std::vector<int> instances);
    /// The instances compute() fills (empty: all of them).
    const std::vector<int>& instances() const { return instances_; }

    std::shared_ptr<const Model> model;
    std::shared_ptr<Trajectories> traj;
    FrameKinematics frame;
    /// Only the position and its derivatives (pw_pz, pR_pz, pR_pz_pz stay zero): for points
    /// such as collision-sphere centres, a quarter of the Hessian work.
    bool position_only = false;
    /// compute() with derivatives chains the joint-space Jacobians to z (pp_pz, pw_pz, pR_pz).
    /// False: only pp_pq, pw_pq (and the body-level ones) are filled, for a block that chains
    /// its own rows (Trajectories::chain_rule_add_row); Hessians are chained either way. Built
    /// with false (the constructor's argument), the 15 x L z-Jacobians per instance are not
    /// allocated (a collision block's 59 spheres at 24 instances: 19 MB of zeros per solve).
    bool z_jacobians = true;

    Eigen::Array<Eigen::Vector3d, 1, Eigen::Dynamic> position;
    Eigen::Array<Eigen::Matrix3d, 1, Eigen::Dynamic> rotation;
    Eigen::Array<MatX, 1, Eigen::Dynamic> pp_pz, pw_pz, pR_pz;
    Eigen::Array<MatX, 1, Eigen::Dynamic> pp_pq, pw_pq;
    Eigen::Array<MatX, Eigen::Dynamic, Eigen::Dynamic> pp_pz_pz, pR_pz_pz;

    /// 3 x nb: the body-level joint Jacobians at instance i (FrameKinematics'
    /// body_jacobian_position / rotation, for add_weighted_position_hessian): pp_pq(i) and
    /// pw_pq(i) themselves when the model has no mimic joints.
    const MatX& body_pp_pq(int i) const {
        return body_pp_pq_.size() > 0 ? body_pp_pq_(i) : pp_pq(i);
    }
    const MatX& body_pw_pq(int i) const {
        return body_pw_pq_.size() > 0 ? body_pw_pq_(i) : pw_pq(i);
    }

  private:
    /// The Hessians of the first `count` of (p_x, p_y, p_z, R entries) at instance i.
    void chain_hessians(int i, int count);
    /// pp_pz, pw_pz, pR_pz as zeros (the constructor, or the first call that chains to z).
    void allocate_z_jacobians();

    EvaluationCache cache_;
    std::vector<int> instances_;  // empty: all
    bool cached_chained_ = true;  // the cached evaluation chained its Jacobians to z
    Eigen::Array<MatX, 1, Eigen::Dynamic> body_pp_pq_, body_pw_pq_;  // with mimic joints only
    MatX jacobian_entries_;                                          // 9 x nv
    MatX scratch_;  // for the block-structured chain rule
};

}  // namespace RAPTOR

#endif
