#ifndef RAPTOR_INVERSE_DYNAMICS_H
#define RAPTOR_INVERSE_DYNAMICS_H

#include <memory>

#include "EvaluationCache.h"

#include "ParallelFor.h"
#include "RneaSecondDerivatives.h"
#include "Trajectories.h"

namespace RAPTOR {

/// Inverse dynamics along a trajectory: at each instance i the torque
/// tau(i) = RNEA(q(i), q_d(i), q_dd(i)) (with damping, armature, friction) and its derivatives
/// with respect to z, by the chain rule through the trajectory:
///   ptau_pz(i)       nv x L:  dtau/dq pq_pz + dtau/dv pq_d_pz + dtau/da pq_dd_pz
///   ptau_pz_pz(j, i) L x L:   P^T T_j P + sum_m dtau_j/dx_m d2x_m/dz2, where P stacks the
///                             trajectory Jacobians, T_j is the second-order tensor of tau_j in
///                             x = (q, v, a) (from the weighted RNEA Hessian with lambda = e_j),
///                             and the last sum (the trajectory's own Hessians)
///                             is skipped for trajectories that are linear in z.
/// Both products go through Trajectories::chain_rule / hessian_chain_rule, which touch only
/// each joint's own entries of z.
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

    /// Spreads the per-instance work of compute() and weighted_hessian() over this many
    /// threads (1, the default, runs serially; the pool is created here, once). The results
    /// are identical to the serial ones: each instance is computed alone and contributions are
    /// summed in instance order.
    void set_num_threads(int threads);
    int num_threads() const { return static_cast<int>(workspaces_.size()); }

    std::shared_ptr<const Model> model;
    std::shared_ptr<Trajectories> traj;

    Eigen::Array<VecX, 1, Eigen::Dynamic> tau;
    Eigen::Array<MatX, 1, Eigen::Dynamic> ptau_pz;
    Eigen::Array<MatX, Eigen::Dynamic, Eigen::Dynamic> ptau_pz_pz;

  private:
    /// What one thread needs for one instance.
    struct Workspace {
        Workspace(std::shared_ptr<const Model> model, const Trajectories& traj);
        RneaSecondDerivatives rnea;
        MatX scratch;  // for the block-structured chain rule
        MatX Hx;       // 3 nv x 3 nv: weighted Hessian in (q, v, a)
        VecX unit;     // e_j, for the per-joint Hessians
    };
    void compute_instance(int i, Workspace& ws, bool compute_derivatives, bool compute_hessian);
    /// The Hessian of lambda_i^T tau(t_i) w.r.t. z, into C (L x L): what weighted_hessian sums
    /// over instances, and, with lambda_i = e_j, the per-joint Hessian ptau_pz_pz(j, i).
    void weighted_instance(int i, Workspace& ws, const VecX& lambda_i, MatX& C);

    EvaluationCache cache_;
    std::vector<std::unique_ptr<Workspace>> workspaces_;  // one per thread
    std::unique_ptr<ParallelFor> pool_;
    std::vector<MatX> contributions_;  // N matrices L x L, allocated on the first weighted_hessian
    std::vector<bool> active_;         // instances with nonzero lambda
};

}  // namespace RAPTOR

#endif
