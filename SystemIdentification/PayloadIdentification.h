#ifndef RAPTOR_PAYLOAD_IDENTIFICATION_H
#define RAPTOR_PAYLOAD_IDENTIFICATION_H

#include <memory>
#include <string>

#include "Costs.h"
#include "IpoptSetup.h"
#include "LeastSquares.h"
#include "Optimizer.h"

namespace RAPTOR {

/// f(z) = 1/2 |C u - r|^2 with u = [pi(theta); phi], z = [theta; phi]: a least-squares fit (the
/// rows already weighted and scaled) with pi(theta) the log-Cholesky map (LogCholesky.h) of the
/// payload and phi the joint-space parameters, which enter linearly. f and its gradient are
/// computed from the residual e = C u - r (through the normal equations they would cancel
/// digits: 1/2 u^T H u and g^T u nearly cancel at a good fit); H = C^T C is formed once. Exact
/// gradient and Hessian, with d = C^T e:
///   df/dtheta = J^T d_pi, df/dphi = d_phi;
///   d2f/dtheta2 = J^T H_pp J + sum_k d_pi,k hess(pi_k), d2f/dtheta dphi = J^T H_pphi,
///   d2f/dphi2 = H_phiphi.
class LogCholeskyLeastSquares : public Costs {
  public:
    LogCholeskyLeastSquares(const MatX& C, const VecX& r);

  protected:
    void evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) override;

  private:
    MatX C_, H_;
    VecX r_;
    MatX jacobian_;
    std::vector<MatX> hessians_;
};

/// The payload problem for Ipopt: z = [theta (10); phi (dim 4 nv)], no constraints (every theta
/// is a consistent body), one LogCholeskyLeastSquares cost on a Plain "trajectory" that carries z.
class PayloadProblem : public Optimizer {
  public:
    PayloadProblem(const MatX& C, const VecX& r, const VecX& initial);
};

struct PayloadSettings {
    bool weighted = true;  // per-joint weights from an unweighted fit first (least_squares)
    SolverSettings solver;
    PayloadSettings() { solver.quiet = true; }
};

/// The payload (or end-effector) inertia and the joint-space parameters, physically consistent.
///   inertia             the payload in the frame of `body` (the body it is fixed to)
///   parameters          dim 10, body_parameters(inertia)
///   joint_parameters    dim 4 nv: Coulomb, viscous, armature, offset of each DOF
///   standard_error      dim 10 + 4 nv, of (parameters, joint_parameters), from the weighted
///                       linear fit's covariance (the linearization at an inactive consistency
///                       bound: the same estimate; see linear_is_consistent)
///   com_standard_error  dim 3, by the delta method from the covariance of (m, h)
///   linear              the same columns fitted linearly, without the consistency guarantee
struct PayloadEstimate {
    RigidBodyInertia inertia;
    VecX parameters;
    VecX joint_parameters;
    VecX standard_error;
    Eigen::Vector3d com_standard_error = Eigen::Vector3d::Zero();
    LinearFit linear;
    bool linear_is_consistent = false;
    Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
    int iterations = 0;
    double solve_time = 0.0;  // seconds in Ipopt
    double objective = 0.0;
};

/// Identifies a payload fixed to `body` (a body index of model, which has the robot's known
/// inertias and no payload) and every DOF's Coulomb and viscous friction, armature and offset,
/// from observation rows (dynamics_rows or momentum_rows on the same model): b - A pi_robot =
/// A_body pi_payload + A_joint phi, where pi_robot is the model's inertial parameters (its joint
/// terms are the unknowns phi). Solved with Ipopt through the log-Cholesky parameterization,
/// started at the linear fit when it is consistent, else at a point mass of its mass (at least
/// 0.1) at its centre of mass. RaptorError when Ipopt does not converge.
PayloadEstimate identify_payload(std::shared_ptr<const Model> model, int body,
                                 const ObservationRows& rows,
                                 const PayloadSettings& settings = PayloadSettings());

}  // namespace RAPTOR

#endif
