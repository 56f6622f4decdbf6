#ifndef RAPTOR_EXCITATION_COST_H
#define RAPTOR_EXCITATION_COST_H

#include <memory>

#include "BaseParameters.h"
#include "Costs.h"
#include "RneaSecondDerivatives.h"
#include "Trajectories.h"

namespace RAPTOR {

/// How well a trajectory excites the base parameters, from the base regressor stacked over the
/// trajectory's instances, W(z) = [Y_base(x_0); ...; Y_base(x_N-1)] (N nv x p, x_i = (q, q_d,
/// q_dd) at instance i):
///   LogDeterminant: f = -log det(W^T W / (N nv)) / p, D-optimal design (divided by the number
///     of base parameters p: minus the log of the information matrix's geometric-mean
///     eigenvalue, of order 1, which keeps Ipopt's absolute tolerances meaningful). Smooth
///     wherever W has full column rank; a change of parameter units (W -> W D) only adds a
///     constant, so the optimum does not depend on them. Exact gradient and Hessian.
///   LogCondition: f = log(sigma_max(W) / sigma_min(W)), the condition number of the peer
///     RAPTOR library (as its log). Exact gradient wherever the extreme singular values are
///     simple; it is not differentiable where they cross, and the optimum depends on the
///     parameters' units. No Hessian: solve it with Ipopt's hessian_approximation =
///     limited-memory (asking compute() for a Hessian is a RaptorError).
enum class ExcitationCriterion { LogDeterminant, LogCondition };

/// The exciting-trajectory cost on any trajectory class (FixedFrequencyFourierCurves for the
/// classic periodic excitation). Derivatives: dW/dx by forward-mode dual numbers through the
/// regressor's pass (3 nv directions at once); the log-determinant's Hessian needs
/// d2/dx2 <B_i, Y_base(x)> with B_i = W_i M^-1, which is sum_r d2/dx2 tau_r(x; pi_r) for the
/// parameters pi_r = row r of B_i: RneaSecondDerivatives::compute_weighted with those body
/// parameters (Rnea::set_body_parameters) and weights e_r, nv calls per instance. With
/// M = W^T W = L L^T, What_i = W_i L^-T and dW_i/dz_k = W_ik:
///   p df/dz_k      = -2 sum_i <B_i, W_ik>
///   p d2f/dz_k dz_l = <G_k, G_l> - 2 sum_i <What_ik, What_il> - 2 sum_i <B_i, W_ikl>,
///   G_k = sum_i (What_ik^T What_i + What_i^T What_ik).
/// At most 12 DOFs (the dual numbers' derivative vectors live on the stack).
class ExcitationCost : public Costs {
  public:
    ExcitationCost(std::shared_ptr<Trajectories> traj, std::shared_ptr<const BaseParameters> base,
                   ExcitationCriterion criterion = ExcitationCriterion::LogDeterminant,
                   double coulomb_smoothing = 0.05);

    /// The excitation is measured on the cost's own instants, whatever the problem's grid: the
    /// counterpart is the same cost on the same trajectory (not moved).
    std::shared_ptr<Costs> on_grid(Regrid&) const override {
        return std::make_shared<ExcitationCost>(traj, base, criterion, coulomb_smoothing);
    }

    std::shared_ptr<Trajectories> traj;
    std::shared_ptr<const BaseParameters> base;
    ExcitationCriterion criterion;
    /// The Coulomb columns are tanh(v / coulomb_smoothing) here (rad/s or m/s; 0: sign(v) as in
    /// identification): sign(v) jumps whenever a velocity crosses zero at an instance, which makes
    /// f discontinuous in z and stalls Ipopt's line search; tanh agrees with it once |v| exceeds a
    /// few times the smoothing.
    double coulomb_smoothing;

    // After compute(): the stacked base regressor and its conditioning.
    MatX W;                         // N nv x p
    double condition_number = 0.0;  // sigma_max / sigma_min of W
    double log_determinant = 0.0;   // log det(W^T W / (N nv))

    /// sigma_max / sigma_min of W(z) and log det(W^T W / (N nv)) (values only).
    void conditioning(const VecX& z, double& condition, double& log_det);

  protected:
    void evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) override;

  private:
    void fill_regressors(bool derivatives);
    void log_determinant_derivatives(bool hessian);
    void log_condition_derivatives();

    int nv_ = 0, p_ = 0;
    std::vector<MatX> W_i_;               // per instance: nv x p
    std::vector<std::vector<MatX>> D_i_;  // per instance, per x direction d (3 nv): dW_i/dx_d
    MatX hessian_scratch_;
    std::shared_ptr<RneaSecondDerivatives> second_derivatives_;
};

}  // namespace RAPTOR

#endif
