#ifndef RAPTOR_OPTIMIZER_H
#define RAPTOR_OPTIMIZER_H

#include <IpTNLP.hpp>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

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
};

/// What the fine-grid verification found (Optimizer::fine_grid after solve()).
struct FineGridVerdict {
    bool checked = false;     // false: see not_checked
    std::string not_checked;  // why it was not checked
    bool ok = false;          // checked and every row within its bounds (plus allowance)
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
    /// any instants), as set_parameters does on its own grid; the lists are empty when it is
    /// called. Return false, before changing anything, when the problem cannot take that grid.
    /// The default returns false: a problem that overrides it gets its solutions verified on a
    /// fine grid and repaired by solve(). Keep initial_guess as it is (solve() sets it).
    virtual bool build_on_grid(const VecX& tspan);

    /// Solves with Ipopt (make_ipopt(settings)); then, with repair.enabled, verifies the solution
    /// on a fine grid (verify_on_fine_grid) and, while some row fails between the instances,
    /// adds the instances where it fails worst to the grid (or, when build_on_grid refuses that
    /// grid, tightens the failing blocks' repair_margin by the violation) and re-solves,
    /// warm-started from the last solution, at most repair.max_rounds times. Afterwards:
    /// repair_rounds, fine_grid (the final verdict), and the problem on its last grid with
    /// every block evaluated at the solution. The problem must be held by an Ipopt::SmartPtr
    /// (Ipopt's OptimizeTNLP takes one). Throws RaptorError when Ipopt cannot be set up.
    Ipopt::ApplicationReturnStatus solve(const SolverSettings& settings = SolverSettings(),
                                         const RepairSettings& repair = RepairSettings());
    /// Builds the problem on a uniform grid of repair.samples instants, evaluates every block
    /// there at z (values only) against its bounds plus its fine_grid_allowance, and rebuilds
    /// the problem on its own grid. checked = false when build_on_grid refuses.
    FineGridVerdict verify_on_fine_grid(const VecX& z, const RepairSettings& repair);
    /// "fine grid (1000 samples): inside every bound, after 1 repair round (grid 8 -> 9)".
    void print_fine_grid_verdict() const;
    /// Total number of constraint rows.
    int num_constraints() const;

    // The problem.
    std::shared_ptr<Trajectories> traj;
    std::vector<std::shared_ptr<Constraints>> constraints;
    std::vector<WeightedCost> costs;
    VecX initial_guess;     // default: zeros
    VecX z_lower, z_upper;  // default: unbounded

    // After a solve.
    VecX solution;
    double obj_value = 0.0;
    Ipopt::SolverReturn status = Ipopt::UNASSIGNED;
    int iterations = 0;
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
    int initial_grid_size = 0, final_grid_size = 0;
    int iterations_all_rounds = 0;     // Ipopt iterations summed over the solve and re-solves
    double solve_time_all_rounds = 0;  // seconds, the same
    FineGridVerdict fine_grid;

    /// Per-callback timing, printed by print_timing_table().
    struct CallbackTiming {
        const char* name;
        int calls = 0;
        double seconds = 0.0;
    };
    CallbackTiming timing[5] = {
        {"eval_f"}, {"eval_grad_f"}, {"eval_g"}, {"eval_jac_g"}, {"eval_h"}};

  private:
    /// Empties the lists and calls build_on_grid; restores them when it refuses. Applies the
    /// repair margins to the new blocks.
    bool rebuild(const VecX& tspan);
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
};

}  // namespace RAPTOR

#endif
