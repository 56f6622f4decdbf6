#ifndef RAPTOR_INVERSE_DYNAMICS_H
#define RAPTOR_INVERSE_DYNAMICS_H

#include <memory>

#include "EvaluationCache.h"

#include "RneaSecondDerivatives.h"
#include "Trajectories.h"

namespace RAPTOR {

/// Inverse dynamics along a trajectory: at each instance i the torque
/// tau(i) = RNEA(q(i), q_d(i), q_dd(i)) (with damping, armature, friction) and its derivatives
/// with respect to z, by the chain rule through the trajectory:
///   ptau_pz(i)       nv x L:  dtau/dq pq_pz + dtau/dv pq_d_pz + dtau/da pq_dd_pz
///   ptau_pz_pz(j, i) L x L:   P^T T_j P + sum_m dtau_j/dx_m d2x_m/dz2, where P stacks the
///                             trajectory Jacobians, T_j is the second-order tensor of tau_j in
///                             x = (q, v, a), and the last sum (the trajectory's own Hessians)
///                             is skipped for trajectories that are linear in z.
/// L = traj->varLength; ptau_pz_pz is an nv x N array, allocated on the first Hessian request.
class InverseDynamics {
  public:
    InverseDynamics(std::shared_ptr<const Model> model, std::shared_ptr<Trajectories> traj);
    virtual ~InverseDynamics() = default;

    void compute(const VecX& z, bool compute_derivatives = true, bool compute_hessian = false);

    /// H += sum_i lambda(i)^T d2 tau(t_i) / dz2, the Hessian of sum_i lambda(i)^T tau(i)
    /// (lambda: N vectors of dim nv; H: L x L, both triangles). Uses the weighted RNEA Hessian
    /// at each instance instead of per-joint tensors: what an optimizer's eval_h needs.
    void weighted_hessian(const VecX& z, const Eigen::Array<VecX, 1, Eigen::Dynamic>& lambda,
                          MatX& H);

    std::shared_ptr<const Model> model;
    std::shared_ptr<Trajectories> traj;
    RneaSecondDerivatives rnea;

    Eigen::Array<VecX, 1, Eigen::Dynamic> tau;
    Eigen::Array<MatX, 1, Eigen::Dynamic> ptau_pz;
    Eigen::Array<MatX, Eigen::Dynamic, Eigen::Dynamic> ptau_pz_pz;

  private:
    EvaluationCache cache_;
    MatX P_;             // 3 nv x L: stacked trajectory Jacobians at one instance
    MatX T_;             // 3 nv x 3 nv: tensor slice of one joint
    MatX TP_;            // 3 nv x L
    MatX Hx_;            // 3 nv x 3 nv: weighted Hessian in (q, v, a) at one instance
    VecX gq_, gv_, ga_;  // gradient of lambda^T tau in q, v, a at one instance
};

}  // namespace RAPTOR

#endif
