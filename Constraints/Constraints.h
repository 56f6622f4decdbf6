#ifndef RAPTOR_CONSTRAINTS_H
#define RAPTOR_CONSTRAINTS_H

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "EvaluationCache.h"
#include "Utils.h"

namespace RAPTOR {

/// A named block of m constraints g_lb <= g(z) <= g_ub on a decision vector of varLength.
///
/// Results (filled by compute(z, compute_derivatives, compute_hessian)):
///   g         dim m
///   pg_pz     m x varLength, Jacobian; entries outside jacobian_pattern are always zero
///   pg_pz_pz  m matrices varLength x varLength, the Hessian of each row (allocated on the
///             first call that asks for Hessians)
/// Bounds (filled by compute_bounds()): g_lb, g_ub, dim m; -inf / +inf for one-sided rows.
///
/// The optimizer uses weighted_hessian(), which adds sum_k lambda_k d2g_k/dz2 without forming
/// the per-row Hessians; classes override it when that is cheaper (torque, collision).
class Regrid;

class Constraints {
  public:
    Constraints(std::string name, int m, int varLength);
    virtual ~Constraints() = default;

    /// Evaluates at z. A second call at the same z that asks for no more does no work; asking
    /// for Hessians after a call that did not compute them computes them.
    void compute(const VecX& z, bool compute_derivatives = true, bool compute_hessian = false);

    /// Fills g_lb and g_ub, then checks them (sizes, NaN, lower > upper): RaptorError naming
    /// the block and the row.
    void compute_bounds();

    /// H += sum_k lambda_k d2 g_k / dz2 (H is varLength x varLength, both triangles filled).
    virtual void weighted_hessian(const VecX& z, const VecX& lambda, MatX& H);

    /// Prints each row outside its bounds by more than tol: which block, what the row is (time
    /// instance, joint, sphere, obstacle), value, bound and by how much. Returns the count.
    int print_violation_information(double tol = 1e-6) const;

    /// How far row k lies outside [g_lb(k), g_ub(k)] (0 inside), from the last compute().
    double violation(int k) const;
    /// The largest violation and its row (-1 when m == 0).
    double max_violation(int* row = nullptr) const;

    /// What row k is, in words ("time instance 3, joint_2").
    virtual std::string row_description(int k) const;

    /// The time instance (index into the trajectory's tspan) that row k samples, or -1 for a
    /// row not tied to a sampled instant (terminal, pose at a given instance, linear rows).
    /// The fine-grid verification places violations in time with it (Optimizer::solve).
    virtual int row_instance(int k) const;
    /// How far row k may lie outside its bounds between the optimization's instances and still
    /// pass the fine-grid verification: 0, but CollisionAvoidance's safety margin (the spheres
    /// may come closer than the margin between instances, but never touch an obstacle).
    virtual double fine_grid_allowance(int k) const;

    /// This block's counterpart on another time grid of the same span (the same model,
    /// obstacles, limits and options; shared kinematics and dynamics through `grid`), for
    /// Optimizer::solve's fine-grid verification and repairs. nullptr (the default) when the
    /// block cannot be rebuilt: Optimizer::solve then keeps it as it is in a repair and reports
    /// it by name as not verified between the instances. Every library block overrides it; a
    /// user block joins the verification by overriding it too (tests/UserBlocks.cpp has one).
    virtual std::shared_ptr<Constraints> on_grid(Regrid& grid) const;

    /// Tightens the bounds of every row with an instance (row_instance >= 0) by this much on
    /// each finite side: the repair for a problem that cannot be refined in time
    /// (Optimizer::solve). Applied by compute_bounds(); 0 by default.
    double repair_margin = 0.0;

    std::string name;
    int m = 0;
    int varLength = 0;
    VecX g, g_lb, g_ub;
    MatX pg_pz;
    Eigen::Array<MatX, 1, Eigen::Dynamic> pg_pz_pz;
    /// Structural nonzeros of pg_pz as (row, column), declared by the class from structure
    /// (trajectory dependencies, kinematic chains) at construction; sorted, without repeats.
    std::vector<std::pair<int, int>> jacobian_pattern;

  protected:
    /// Fill g, and pg_pz when compute_derivatives, and pg_pz_pz when compute_hessian. Both are
    /// allocated and set to zero before every call that asks for them, so a block may either
    /// assign rows or add into them (+=); g must be assigned.
    virtual void evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) = 0;
    /// Fill g_lb and g_ub.
    virtual void fill_bounds() = 0;

    /// Declares row `row` to depend on the given columns.
    void declare_row(int row, const std::vector<int>& columns);
    /// Sorts the pattern and removes repeats: call at the end of the constructor.
    void finish_pattern();

  private:
    EvaluationCache cache_;
};

}  // namespace RAPTOR

#endif
