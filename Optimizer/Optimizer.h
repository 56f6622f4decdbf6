#ifndef RAPTOR_OPTIMIZER_H
#define RAPTOR_OPTIMIZER_H

#include <IpTNLP.hpp>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "Constraints.h"
#include "Costs.h"
#include "Trajectories.h"

namespace RAPTOR {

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

    /// Per-callback timing, printed by print_timing_table().
    struct CallbackTiming {
        const char* name;
        int calls = 0;
        double seconds = 0.0;
    };
    CallbackTiming timing[5] = {
        {"eval_f"}, {"eval_grad_f"}, {"eval_g"}, {"eval_jac_g"}, {"eval_h"}};

  private:
    bool ensure_evaluated(Index n, const Number* x, bool new_x);
    bool check_finite_block(const Constraints& block, bool derivatives) const;
    void prepare();

    bool prepared_ = false;
    int n_ = 0, m_ = 0;
    std::vector<int> row_offsets_;
    std::vector<std::pair<int, int>> jacobian_entries_;  // (row, column), Ipopt's order
    std::vector<std::pair<int, int>> hessian_entries_;   // lower triangle (row >= column)
    VecX z_;
    bool evaluated_ = false;
    MatX H_;
    std::vector<VecX> lambda_blocks_;  // one per block, sized once: eval_h does not allocate
    std::chrono::steady_clock::time_point start_;
};

}  // namespace RAPTOR

#endif
