#ifndef RAPTOR_OPTIMIZER_H
#define RAPTOR_OPTIMIZER_H

#include <IpTNLP.hpp>
#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "CertifyLimits.h"
#include "Constraints.h"
#include "Costs.h"
#include "IpoptSetup.h"
#include "Trajectories.h"

namespace RAPTOR {

/// How Optimizer::solve verifies a solution between the optimization's instances and repairs it.
struct RepairSettings {
    bool enabled = true;
    int max_rounds = 4;  // re-solves at most
    int samples = 1000;  // the fine grid: uniform over [tspan(0), tspan(N-1)]
    double tolerance =
        1e-6;  // a row fails when outside its bounds by more than its allowance + this
    int max_added_per_round = 32;  // instances added per round (the worst of each violated stretch)
    /// Print a warning (std::cerr) after solve() when something was left unverified between the
    /// instances: blocks that cannot be rebuilt on the fine grid, or a problem that cannot be
    /// (the Python module turns it off and raises a RuntimeWarning instead).
    bool warn_unverified = true;
    /// After the fine-grid repair, certify the returned solution for every t (Certification/
    /// README.md) and, where a family is violated, add the violation's time to the grid and
    /// tighten that block's margin by 1.5 x its rigorous excess; where one is undecided after
    /// the subdivision (its enclosures straddled a bound: a limit touched within rounding, a
    /// budget spent), add the undecided interval's midpoint and tighten by
    /// max(1.5 x the enclosure's possible excess, certify_undecided_margin). Then re-solve: at
    /// most certify_rounds times, keeping a re-solve only when Ipopt succeeds and the fine grid
    /// stays clean. Families undecided for want of a method (end conditions, a user's block)
    /// are left as they are. The last report is in Optimizer::certification.
    bool certify = false;
    int certify_rounds = 3;
    /// The least tightening of an undecided family's block (its units: rad, rad/s, m, N m):
    /// above Ipopt's bound relaxation (bound_relax_factor 1e-8) so the re-solve moves off.
    double certify_undecided_margin = 1e-7;
    /// The certification's own settings (depth, budget, tolerances).
    CertifySettings certification;
};

struct CertificationReport;

/// What the fine-grid verification found (Optimizer::fine_grid after solve()).
struct FineGridVerdict {
    bool checked = false;     // false: see not_checked
    std::string not_checked;  // why it was not checked
    /// Constraint blocks left out of the check (checked is still true for the others): blocks
    /// that could not be rebuilt on the fine grid (Constraints::on_grid returned nullptr: a
    /// user block without the hook, a Python block without on_grid). Their rows hold at the
    /// optimization's instances (Ipopt's own check) but nobody looked between them.
    std::vector<std::string> unverified;
    bool ok = false;  // checked and every row within its bounds (plus allowance)
    int samples = 0;
    int failing_rows = 0;
    double worst = 0.0;  // the largest violation beyond the allowance (0 when ok)
    std::string worst_block, worst_where;
    double worst_time = 0.0;
    /// The worst time of each stretch of consecutive failing samples, worst first.
    std::vector<double> violation_times;
    /// The largest violation of each block (by position in Optimizer::constraints); 0 if none.
    std::vector<double> block_worst;
};

/// The adapter between RAPTOR's blocks and Ipopt. A problem derives from it and, in its own
/// set_parameters(...), sets `traj`, adds constraint blocks (add_constraint) and weighted cost
/// terms (add_cost), and may set `initial_guess`, `z_lower`, `z_upper`.
///
/// Ipopt sees: n = traj->varLength variables; the blocks' rows stacked in the order added;
/// f = sum_c w_c f_c; a sparse Jacobian whose structure is the union of the blocks' declared
/// patterns (placed by row offset, computed once); the exact Lagrangian Hessian
/// obj_factor * sum_c w_c hess_f_c + sum_b sum_k lambda_bk d2g_bk/dz2 from the blocks'
/// weighted_hessian, passed as its lower triangle. Ipopt's new_x is honoured: the first callback
/// at a new point evaluates every block with its Jacobian once; f, g, grad f and the Jacobian
/// are then served from the blocks. Any NaN or infinity makes the callback return false after
/// logging the block, row and what the row is.
class Optimizer : public Ipopt::TNLP {
  public:
    using Index = Ipopt::Index;
    using Number = Ipopt::Number;

    struct WeightedCost {
        std::shared_ptr<Costs> cost;
        double weight;
    };

    Optimizer() = default;
    ~Optimizer() override = default;

    void add_constraint(std::shared_ptr<Constraints> block);
    void add_cost(std::shared_ptr<Costs> cost, double weight = 1.0);

    // Ipopt::TNLP
    bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                      IndexStyleEnum& index_style) override;
    bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                         Number* g_u) override;
    bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U,
                            Index m, bool init_lambda, Number* lambda) override;
    bool eval_f(Index n, const Number* x, bool new_x, Number& obj_value) override;
    bool eval_grad_f(Index n, const Number* x, bool new_x, Number* grad_f) override;
    bool eval_g(Index n, const Number* x, bool new_x, Index m, Number* g) override;
    bool eval_jac_g(Index n, const Number* x, bool new_x, Index m, Index nele_jac, Index* iRow,
                    Index* jCol, Number* values) override;
    bool eval_h(Index n, const Number* x, bool new_x, Number obj_factor, Index m,
                const Number* lambda, bool new_lambda, Index nele_hess, Index* iRow, Index* jCol,
                Number* values) override;
    /// Stops Ipopt (User_Requested_Stop) when stop_request is set and true.
    bool intermediate_callback(Ipopt::AlgorithmMode mode, Index iter, Number obj_value,
                               Number inf_pr, Number inf_du, Number mu, Number d_norm,
                               Number regularization_size, Number alpha_du, Number alpha_pr,
                               Index ls_trials, const Ipopt::IpoptData* ip_data,
                               Ipopt::IpoptCalculatedQuantities* ip_cq) override;
    void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number* z_L,
                           const Number* z_U, Index m, const Number* g, const Number* lambda,
                           Number obj_value, const Ipopt::IpoptData* ip_data,
                           Ipopt::IpoptCalculatedQuantities* ip_cq) override;

    /// One table: each block, its rows, its worst violation and where; then the violated rows.
    void summarize_constraints() const;
    /// Time spent in each callback and how often it ran.
    void print_timing_table() const;

    /// Evaluates every block at z (values, and Jacobians when asked); false on NaN / infinity.
    bool evaluate_all(const VecX& z, bool compute_derivatives);

    /// Builds traj, every constraint block and every cost on the time grid tspan (same span,
    /// any instants); the lists are empty when it is called. The default rebuilds the problem's
    /// own trajectory and blocks through their on_grid hooks (Trajectories, Constraints, Costs:
    /// every library class has one; kinematics and dynamics shared between blocks stay shared
    /// through one Regrid): a block without the hook is kept as it is (in the fine-grid check it
    /// is skipped and named in FineGridVerdict::unverified); it returns false only when the
    /// trajectory cannot move (its class has no on_grid). Override it to take over (a problem
    /// whose blocks depend on the grid in its own way, or that takes only some grids): build as
    /// set_parameters does on its own grid, or return false, before changing anything, when the
    /// problem cannot take that grid (solve() then tightens margins instead). Keep
    /// initial_guess as it is (solve() sets it).
    virtual bool build_on_grid(const VecX& tspan);

    /// Solves with Ipopt (make_ipopt(settings)); then, with repair.enabled, verifies the solution
    /// on a fine grid (verify_on_fine_grid) and, while some row fails between the instances,
    /// adds the instances where it fails worst to the grid (or, when build_on_grid refuses that
    /// grid, tightens the failing blocks' repair_margin by the violation) and re-solves,
    /// warm-started from the last solution, at most repair.max_rounds times. It returns the best
    /// solution seen, not the last: verified (clean on the fine grid, feasible at its instances,
    /// Ipopt converged) first; then converged and feasible at its instances, with the smallest
    /// fine-grid violation; then the smallest violation (a re-solve that fails must not replace
    /// a better earlier one). Afterwards: repair_rounds, best_round (where the returned solution
    /// comes from), fine_grid (its verdict), solve_status and the solve's figures of that
    /// round, and the problem on that round's grid with every block evaluated at the solution.
    /// The problem must be held by an Ipopt::SmartPtr (Ipopt's OptimizeTNLP takes one). Throws
    /// RaptorError when Ipopt cannot be set up.
    Ipopt::ApplicationReturnStatus solve(const SolverSettings& settings = SolverSettings(),
                                         const RepairSettings& repair = RepairSettings());
    /// Builds the problem on a uniform grid of repair.samples instants, evaluates every block
    /// there at z (values only) against its bounds plus its fine_grid_allowance, and returns the
    /// problem to its own grid (the same block objects, unless build_on_grid is overridden:
    /// then it is rebuilt there). checked = false when the problem cannot be rebuilt;
    /// unverified names the blocks that could not be.
    FineGridVerdict verify_on_fine_grid(const VecX& z, const RepairSettings& repair);
    /// "fine grid (1000 samples): inside every bound, after 1 repair round (grid 8 -> 9)", and
    /// the blocks left unverified, if any.
    void print_fine_grid_verdict() const;
    /// What was left unverified between the instances after solve(), in one sentence ("" when
    /// nothing: every block checked, a single instant, or the repair turned off).
    std::string unverified_summary() const;
    /// Total number of constraint rows.
    int num_constraints() const;

    // The problem.
    std::shared_ptr<Trajectories> traj;
    std::vector<std::shared_ptr<Constraints>> constraints;
    std::vector<WeightedCost> costs;
    VecX initial_guess;     // default: zeros
    VecX z_lower, z_upper;  // default: unbounded
    /// A warm start's multipliers, read only when Ipopt asks for them (its option
    /// warm_start_init_point yes): the constraints' (dim num_constraints(), in row order) and the
    /// bounds' (dim n each); empty: zeros. A previous solve's lambda, z_L and z_U fit here.
    VecX initial_lambda, initial_z_L, initial_z_U;

    // After a solve.
    VecX solution;
    /// Ipopt's final multipliers: lambda by constraint row (dim num_constraints()), z_L and z_U
    /// by variable (dim n; zero for unbounded sides).
    VecX lambda, z_L, z_U;
    double obj_value = 0.0;
    Ipopt::SolverReturn status = Ipopt::UNASSIGNED;
    int iterations = 0;
    /// Of them, the iterations of Ipopt's restoration phase (counted by intermediate_callback).
    int restoration_iterations = 0;
    double solve_time = 0.0;  // seconds, from get_starting_point to finalize_solution
    double max_violation = 0.0;
    std::string max_violation_block;
    std::string max_violation_where;
    /// ifFeasible: max_violation <= feasibility_tolerance.
    double feasibility_tolerance = 1e-6;
    bool ifFeasible = false;
    /// After solve(): Ipopt's return status of the last solve, the re-solves made, the grid
    /// sizes before and after, and the final fine-grid verdict.
    Ipopt::ApplicationReturnStatus solve_status = Ipopt::Internal_Error;
    int repair_rounds = 0;
    /// The round whose solution was returned (0: the first solve; repair_rounds: the last).
    int best_round = 0;
    int initial_grid_size = 0, final_grid_size = 0;
    int iterations_all_rounds = 0;     // Ipopt iterations summed over the solve and re-solves
    double solve_time_all_rounds = 0;  // seconds, the same
    FineGridVerdict fine_grid;
    /// After solve() with RepairSettings::certify: the returned solution's certification for
    /// every t (Certify.h); null otherwise.
    std::shared_ptr<const CertificationReport> certification;
    /// Re-solves made for certification (included in repair_rounds).
    int certify_rounds = 0;

    /// eval_jac_g keeps the Jacobians of this many recent points and serves a point it has seen
    /// from them (0, the default: it does not; memory grows in the callback while it fills).
    /// solve() sets it for Ipopt's second-order derivative checker, which asks for the Jacobian
    /// at the same n perturbed points once per constraint row.
    int jacobian_memory = 0;

    /// When set: Ipopt stops at its next iteration once *stop_request is true (another thread
    /// found what it needed: MotionPlanner's parallel seeds), and solve() starts no repair
    /// round. The flag is only read.
    const std::atomic<bool>* stop_request = nullptr;

    /// Per-callback timing, printed by print_timing_table().
    struct CallbackTiming {
        const char* name;
        int calls = 0;
        double seconds = 0.0;
    };
    CallbackTiming timing[5] = {
        {"eval_f"}, {"eval_grad_f"}, {"eval_g"}, {"eval_jac_g"}, {"eval_h"}};

  private:
    struct Candidate;
    /// The current round's solution and figures.
    Candidate candidate(int round) const;
    /// Back to a candidate of an earlier round: its grid, margins, solution and figures.
    void return_to(const Candidate& c);
    /// RepairSettings::certify: certify the solution, re-solve where a family is violated.
    void certify_and_repair(Ipopt::IpoptApplication& app, const RepairSettings& repair);
    /// Empties the lists (kept in previous_*) and calls build_on_grid; restores them when it
    /// refuses. Applies the repair margins to the new blocks. for_check: the fine-grid check,
    /// which needs no costs (the default build_on_grid leaves them out then).
    bool rebuild(const VecX& tspan, bool for_check = false);
    /// Puts the lists of before the last rebuild back (the default build_on_grid's case).
    void restore_previous();
    bool ensure_evaluated(Index n, const Number* x, bool new_x, bool costs_needed = false);
    bool evaluate_constraints(const VecX& z, bool compute_derivatives);
    bool evaluate_costs(const VecX& z, bool compute_derivatives);
    bool check_finite_block(const Constraints& block, bool derivatives) const;
    void prepare();

    bool prepared_ = false;
    int n_ = 0, m_ = 0;
    std::vector<int> row_offsets_;
    std::vector<std::pair<int, int>> jacobian_entries_;  // (row, column), Ipopt's order
    std::vector<std::pair<int, int>> hessian_entries_;   // lower triangle (row >= column)
    VecX z_;
    bool evaluated_ = false;
    bool costs_evaluated_ = false;  // the costs at z_ too (ensure_evaluated)
    MatX H_;
    std::vector<VecX> lambda_blocks_;  // one per block, sized once: eval_h does not allocate
    std::chrono::steady_clock::time_point start_;
    std::vector<double> repair_margins_;  // by block position, kept across rebuilds
    std::vector<std::pair<VecX, std::vector<double>>> jacobian_memory_;  // (point, values)
    // The problem before the last rebuild (what the default build_on_grid rebuilds from).
    std::shared_ptr<Trajectories> previous_traj_;
    std::vector<std::shared_ptr<Constraints>> previous_constraints_;
    std::vector<WeightedCost> previous_costs_;
    bool for_check_ = false;        // the rebuild in progress is the fine-grid check's
    bool library_rebuild_ = false;  // the last rebuild was the default build_on_grid's
    std::vector<bool> kept_as_is_;  // by block position: the default could not rebuild it
    std::string rebuild_refusal_;   // why the default build_on_grid refused
};

}  // namespace RAPTOR

#endif
