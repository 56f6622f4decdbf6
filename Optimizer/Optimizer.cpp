#include "Optimizer.h"

#include "Certify.h"

#include <IpIpoptData.hpp>
#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <optional>

#include "Regrid.h"

namespace RAPTOR {

namespace {

/// Ipopt's default nlp_lower_bound_inf / nlp_upper_bound_inf.
double to_ipopt_bound(double b) {
    if (b == std::numeric_limits<double>::infinity()) {
        return 1e19;
    }
    if (b == -std::numeric_limits<double>::infinity()) {
        return -1e19;
    }
    return b;
}

/// Adds the time since `start` to a callback's entry when it goes out of scope.
class ScopedTimer {
  public:
    explicit ScopedTimer(Optimizer::CallbackTiming& entry)
        : entry_(entry), start_(std::chrono::steady_clock::now()) {}
    ~ScopedTimer() {
        entry_.calls++;
        entry_.seconds +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }

  private:
    Optimizer::CallbackTiming& entry_;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace

void Optimizer::add_constraint(std::shared_ptr<Constraints> block) {
    if (!block) {
        throw RaptorError("Optimizer::add_constraint: block is null");
    }
    constraints.push_back(std::move(block));
    prepared_ = false;
}

void Optimizer::add_cost(std::shared_ptr<Costs> cost, double weight) {
    if (!cost) {
        throw RaptorError("Optimizer::add_cost: cost is null");
    }
    if (!std::isfinite(weight)) {
        throw RaptorError("Optimizer::add_cost: weight of " + cost->name + " is " +
                          to_string(weight));
    }
    costs.push_back({std::move(cost), weight});
    prepared_ = false;
}

int Optimizer::num_constraints() const {
    int m = 0;
    for (const auto& block : constraints) {
        m += block->m;
    }
    return m;
}

void Optimizer::prepare() {
    if (!traj) {
        throw RaptorError("Optimizer: no trajectory (set traj in set_parameters)");
    }
    n_ = traj->varLength;
    for (const auto& block : constraints) {
        if (block->varLength != n_) {
            throw RaptorError("Optimizer: block " + block->name + " has varLength " +
                              std::to_string(block->varLength) + ", the trajectory has " +
                              std::to_string(n_));
        }
    }
    for (const auto& term : costs) {
        if (term.cost->varLength != n_) {
            throw RaptorError("Optimizer: cost " + term.cost->name + " has varLength " +
                              std::to_string(term.cost->varLength) + ", the trajectory has " +
                              std::to_string(n_));
        }
    }
    row_offsets_.clear();
    jacobian_entries_.clear();
    lambda_blocks_.clear();
    m_ = 0;
    for (const auto& block : constraints) {
        row_offsets_.push_back(m_);
        lambda_blocks_.push_back(VecX::Zero(block->m));
        for (const auto& [row, col] : block->jacobian_pattern) {
            jacobian_entries_.emplace_back(m_ + row, col);
        }
        m_ += block->m;
    }
    // The Lagrangian Hessian of an arm problem is dense in the variables that move the arm (the
    // torque of a serial chain couples every joint), so its structure is the full lower triangle.
    hessian_entries_.clear();
    for (int r = 0; r < n_; r++) {
        for (int c = 0; c <= r; c++) {
            hessian_entries_.emplace_back(r, c);
        }
    }
    H_ = MatX::Zero(n_, n_);
    z_ = VecX::Zero(n_);
    jacobian_memory_.clear();
    evaluated_ = costs_evaluated_ = false;
    prepared_ = true;
}

bool Optimizer::get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                             IndexStyleEnum& index_style) {
    prepare();
    n = n_;
    m = m_;
    nnz_jac_g = static_cast<Index>(jacobian_entries_.size());
    nnz_h_lag = static_cast<Index>(hessian_entries_.size());
    index_style = C_STYLE;
    return true;
}

bool Optimizer::get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                                Number* g_u) {
    if (n != n_ || m != m_) {
        return false;
    }
    for (int k = 0; k < n; k++) {
        x_l[k] = z_lower.size() == n ? to_ipopt_bound(z_lower(k)) : -1e19;
        x_u[k] = z_upper.size() == n ? to_ipopt_bound(z_upper(k)) : 1e19;
    }
    for (size_t b = 0; b < constraints.size(); b++) {
        Constraints& block = *constraints[b];
        block.compute_bounds();
        for (int k = 0; k < block.m; k++) {
            g_l[row_offsets_[b] + k] = to_ipopt_bound(block.g_lb(k));
            g_u[row_offsets_[b] + k] = to_ipopt_bound(block.g_ub(k));
        }
    }
    return true;
}

bool Optimizer::get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L_out,
                                   Number* z_U_out, Index m, bool init_lambda, Number* lambda_out) {
    start_ = std::chrono::steady_clock::now();
    restoration_iterations = 0;
    if (!init_x) {
        return false;
    }
    // A warm start (Ipopt's warm_start_init_point): the multipliers given, zeros where none are.
    auto fill = [](const char* what, const VecX& given, Index size, Number* out) {
        if (given.size() != 0 && given.size() != size) {
            std::cerr << "Optimizer: " << what << " has size " << given.size() << ", expected "
                      << size << "\n";
            return false;
        }
        Eigen::Map<VecX>(out, size) = given.size() == 0 ? VecX::Zero(size) : given;
        return true;
    };
    if (init_z && (!fill("initial_z_L", initial_z_L, n, z_L_out) ||
                   !fill("initial_z_U", initial_z_U, n, z_U_out))) {
        return false;
    }
    if (init_lambda && !fill("initial_lambda", initial_lambda, m, lambda_out)) {
        return false;
    }
    if (initial_guess.size() == 0) {
        initial_guess = VecX::Zero(n);
    }
    if (initial_guess.size() != n) {
        std::cerr << "Optimizer: initial_guess has size " << initial_guess.size() << ", expected "
                  << n << "\n";
        return false;
    }
    Eigen::Map<VecX>(x, n) = initial_guess;
    return true;
}

namespace {

/// Every entry finite: 0 x is 0 for a finite x and NaN for NaN and infinities, so the sum of
/// 0 x is 0 exactly when all are finite. Eigen vectorizes the sum (its allFinite took about 16
/// instructions an entry on a collision block's Jacobian).
bool all_finite(const double* x, Eigen::Index size) {
    return (Eigen::Map<const Eigen::ArrayXd>(x, size) * 0.0).sum() == 0.0;
}

}  // namespace

bool Optimizer::check_finite_block(const Constraints& block, bool derivatives) const {
    // The whole arrays first (contiguous); the row is looked for only when one is not finite.
    if (all_finite(block.g.data(), block.g.size()) &&
        (!derivatives || all_finite(block.pg_pz.data(), block.pg_pz.size()))) {
        return true;
    }
    for (int k = 0; k < block.m; k++) {
        if (!std::isfinite(block.g(k)) || (derivatives && !block.pg_pz.row(k).allFinite())) {
            std::cerr << "Optimizer: block " << block.name << " row " << k << " ("
                      << block.row_description(k) << ") is not finite"
                      << (std::isfinite(block.g(k)) ? " in its Jacobian" : "") << "\n";
            return false;
        }
    }
    return true;
}

bool Optimizer::evaluate_constraints(const VecX& z, bool compute_derivatives) {
    try {
        for (const auto& block : constraints) {
            block->compute(z, compute_derivatives, false);
            if (!check_finite_block(*block, compute_derivatives)) {
                return false;
            }
        }
    } catch (const std::exception& e) {
        std::cerr << "Optimizer: " << e.what() << "\n";
        return false;
    }
    return true;
}

bool Optimizer::evaluate_costs(const VecX& z, bool compute_derivatives) {
    try {
        for (const auto& term : costs) {
            term.cost->compute(z, compute_derivatives, false);
            if (!std::isfinite(term.cost->f) ||
                (compute_derivatives && !term.cost->grad_f.allFinite())) {
                std::cerr << "Optimizer: cost " << term.cost->name << " is not finite\n";
                return false;
            }
        }
    } catch (const std::exception& e) {
        std::cerr << "Optimizer: " << e.what() << "\n";
        return false;
    }
    return true;
}

bool Optimizer::evaluate_all(const VecX& z, bool compute_derivatives) {
    return evaluate_constraints(z, compute_derivatives) && evaluate_costs(z, compute_derivatives);
}

bool Optimizer::ensure_evaluated(Index n, const Number* x, bool new_x, bool costs_needed) {
    const Eigen::Map<const VecX> z(x, n);
    if (new_x || !evaluated_ || z != z_) {
        z_ = z;
        evaluated_ = costs_evaluated_ = false;
        if (!evaluate_constraints(z_, true)) {
            return false;
        }
        evaluated_ = true;
    }
    // The costs only when f or its gradient is asked for: Ipopt's derivative checker evaluates
    // the constraints' Jacobians at n x m points where the costs are not needed.
    if (costs_needed && !costs_evaluated_) {
        if (!evaluate_costs(z_, true)) {
            return false;
        }
        costs_evaluated_ = true;
    }
    return true;
}

bool Optimizer::eval_f(Index n, const Number* x, bool new_x, Number& obj) {
    ScopedTimer timer(timing[0]);
    if (!ensure_evaluated(n, x, new_x, true)) {
        return false;
    }
    obj = 0.0;
    for (const auto& term : costs) {
        obj += term.weight * term.cost->f;
    }
    return true;
}

bool Optimizer::eval_grad_f(Index n, const Number* x, bool new_x, Number* grad_f) {
    ScopedTimer timer(timing[1]);
    if (!ensure_evaluated(n, x, new_x, true)) {
        return false;
    }
    Eigen::Map<VecX> grad(grad_f, n);
    grad.setZero();
    for (const auto& term : costs) {
        grad += term.weight * term.cost->grad_f;
    }
    return true;
}

bool Optimizer::eval_g(Index n, const Number* x, bool new_x, Index m, Number* g) {
    ScopedTimer timer(timing[2]);
    if (m != m_ || !ensure_evaluated(n, x, new_x)) {
        return false;
    }
    for (size_t b = 0; b < constraints.size(); b++) {
        Eigen::Map<VecX>(g + row_offsets_[b], constraints[b]->m) = constraints[b]->g;
    }
    return true;
}

bool Optimizer::eval_jac_g(Index n, const Number* x, bool new_x, Index, Index nele_jac, Index* iRow,
                           Index* jCol, Number* values) {
    ScopedTimer timer(timing[3]);
    if (nele_jac != static_cast<Index>(jacobian_entries_.size())) {
        return false;
    }
    if (values == nullptr) {
        for (size_t e = 0; e < jacobian_entries_.size(); e++) {
            iRow[e] = jacobian_entries_[e].first;
            jCol[e] = jacobian_entries_[e].second;
        }
        return true;
    }
    const Eigen::Map<const VecX> z(x, n);
    for (const auto& [point, stored] : jacobian_memory_) {
        if (point == z) {
            std::copy(stored.begin(), stored.end(), values);
            return true;
        }
    }
    if (!ensure_evaluated(n, x, new_x)) {
        return false;
    }
    size_t e = 0;
    for (const auto& block : constraints) {
        for (const auto& [row, col] : block->jacobian_pattern) {
            values[e++] = block->pg_pz(row, col);
        }
    }
    if (jacobian_memory > 0) {
        if (static_cast<int>(jacobian_memory_.size()) >= jacobian_memory) {
            jacobian_memory_.erase(jacobian_memory_.begin());
        }
        jacobian_memory_.emplace_back(z, std::vector<double>(values, values + nele_jac));
    }
    return true;
}

bool Optimizer::eval_h(Index n, const Number* x, bool new_x, Number obj_factor, Index,
                       const Number* lambda, bool, Index nele_hess, Index* iRow, Index* jCol,
                       Number* values) {
    ScopedTimer timer(timing[4]);
    if (nele_hess != static_cast<Index>(hessian_entries_.size())) {
        return false;
    }
    if (values == nullptr) {
        for (size_t e = 0; e < hessian_entries_.size(); e++) {
            iRow[e] = hessian_entries_[e].first;
            jCol[e] = hessian_entries_[e].second;
        }
        return true;
    }
    if (!ensure_evaluated(n, x, new_x)) {
        return false;
    }
    try {
        H_.setZero();
        // Ipopt's derivative checker asks for each constraint's Hessian alone (obj_factor = 0,
        // one lambda = 1): the costs' Hessians are then not needed.
        if (obj_factor != 0.0) {
            for (const auto& term : costs) {
                term.cost->compute(z_, true, true);
                H_ += (obj_factor * term.weight) * term.cost->hess_f;
            }
        }
        for (size_t b = 0; b < constraints.size(); b++) {
            Constraints& block = *constraints[b];
            lambda_blocks_[b] = Eigen::Map<const VecX>(lambda + row_offsets_[b], block.m);
            block.weighted_hessian(z_, lambda_blocks_[b], H_);
        }
    } catch (const std::exception& e) {
        std::cerr << "Optimizer::eval_h: " << e.what() << "\n";
        return false;
    }
    if (!H_.allFinite()) {
        std::cerr << "Optimizer::eval_h: the Lagrangian Hessian is not finite\n";
        return false;
    }
    for (size_t e = 0; e < hessian_entries_.size(); e++) {
        values[e] = H_(hessian_entries_[e].first, hessian_entries_[e].second);
    }
    return true;
}

bool Optimizer::intermediate_callback(Ipopt::AlgorithmMode mode, Index, Number, Number, Number,
                                      Number, Number, Number, Number, Number, Index,
                                      const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
    if (mode == Ipopt::RestorationPhaseMode) {
        restoration_iterations++;
    }
    return stop_request == nullptr || !stop_request->load();
}

void Optimizer::finalize_solution(Ipopt::SolverReturn status_in, Index n, const Number* x,
                                  const Number* z_L_in, const Number* z_U_in, Index m,
                                  const Number*, const Number* lambda_in, Number obj,
                                  const Ipopt::IpoptData* ip_data,
                                  Ipopt::IpoptCalculatedQuantities*) {
    solve_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    status = status_in;
    solution = Eigen::Map<const VecX>(x, n);
    z_L = z_L_in != nullptr ? VecX(Eigen::Map<const VecX>(z_L_in, n)) : VecX();
    z_U = z_U_in != nullptr ? VecX(Eigen::Map<const VecX>(z_U_in, n)) : VecX();
    lambda = lambda_in != nullptr ? VecX(Eigen::Map<const VecX>(lambda_in, m)) : VecX();
    obj_value = obj;
    iterations = ip_data != nullptr ? static_cast<int>(ip_data->iter_count()) : 0;
    max_violation = 0.0;
    max_violation_block.clear();
    max_violation_where.clear();
    if (!evaluate_all(solution, false)) {
        ifFeasible = false;
        max_violation = std::numeric_limits<double>::infinity();
        return;
    }
    for (const auto& block : constraints) {
        int row = -1;
        const double v = block->max_violation(&row);
        if (v > max_violation) {
            max_violation = v;
            max_violation_block = block->name;
            max_violation_where = block->row_description(row);
        }
    }
    ifFeasible = max_violation <= feasibility_tolerance;
}

void Optimizer::summarize_constraints() const {
    std::cout << std::left << std::setw(46) << "constraint block" << std::setw(8) << "rows"
              << std::setw(14) << "worst viol."
              << "where\n";
    for (const auto& block : constraints) {
        int row = -1;
        const double v = block->max_violation(&row);
        std::cout << std::left << std::setw(46) << block->name << std::setw(8) << block->m
                  << std::setw(14) << std::setprecision(3) << std::scientific << v
                  << std::defaultfloat << (v > 0.0 && row >= 0 ? block->row_description(row) : "-")
                  << "\n";
    }
    int violated = 0;
    for (const auto& block : constraints) {
        violated += block->print_violation_information(feasibility_tolerance);
    }
    std::cout << (violated == 0 ? "no constraint violated by more than "
                                : "constraint rows violated by more than ")
              << feasibility_tolerance << (violated == 0 ? "" : ": " + std::to_string(violated))
              << "\n";
}

void Optimizer::print_timing_table() const {
    std::cout << std::left << std::setw(14) << "callback" << std::setw(10) << "calls"
              << std::setw(12) << "total (s)"
              << "per call (ms)\n";
    double total = 0.0;
    for (const auto& entry : timing) {
        std::cout << std::left << std::setw(14) << entry.name << std::setw(10) << entry.calls
                  << std::setw(12) << std::setprecision(4) << entry.seconds
                  << (entry.calls > 0 ? 1e3 * entry.seconds / entry.calls : 0.0) << "\n";
        total += entry.seconds;
    }
    std::cout << std::left << std::setw(24) << "all callbacks" << std::setprecision(4) << total
              << " s\n";
}

}  // namespace RAPTOR

namespace RAPTOR {

bool Optimizer::build_on_grid(const VecX& tspan) {
    Regrid grid(tspan);
    std::shared_ptr<Trajectories> moved = grid.trajectory(previous_traj_);
    if (!moved) {
        rebuild_refusal_ =
            "the trajectory (" + (previous_traj_ ? previous_traj_->name() : std::string("none")) +
            ") cannot move to another grid: its class does not override Trajectories::on_grid, "
            "and the problem does not override Optimizer::build_on_grid";
        return false;
    }
    traj = moved;
    kept_as_is_.clear();
    for (const auto& block : previous_constraints_) {
        std::shared_ptr<Constraints> counterpart = block->on_grid(grid);
        kept_as_is_.push_back(!counterpart);
        constraints.push_back(counterpart ? counterpart : block);
    }
    // The fine-grid check evaluates constraints only; a repair needs the costs (a cost without
    // the hook is a function of z on its own grid: kept).
    if (!for_check_) {
        for (const auto& term : previous_costs_) {
            std::shared_ptr<Costs> counterpart = term.cost->on_grid(grid);
            costs.push_back({counterpart ? counterpart : term.cost, term.weight});
        }
    }
    library_rebuild_ = true;
    return true;
}

bool Optimizer::rebuild(const VecX& tspan, bool for_check) {
    previous_traj_ = traj;
    previous_constraints_ = std::move(constraints);
    previous_costs_ = std::move(costs);
    const VecX saved_guess = initial_guess;
    constraints.clear();
    costs.clear();
    prepared_ = false;
    evaluated_ = costs_evaluated_ = false;
    library_rebuild_ = false;
    kept_as_is_.clear();
    rebuild_refusal_.clear();
    for_check_ = for_check;
    bool built = false;
    try {
        built = build_on_grid(tspan);
    } catch (...) {
        for_check_ = false;
        restore_previous();
        throw;
    }
    for_check_ = false;
    if (!built) {
        restore_previous();
        initial_guess = saved_guess;
        return false;
    }
    initial_guess = saved_guess;
    if (!traj || traj->tspan.size() != tspan.size()) {
        throw RaptorError("Optimizer::build_on_grid: the trajectory it built has " +
                          std::to_string(traj ? traj->tspan.size() : 0) +
                          " instances, the grid asked for " + std::to_string(tspan.size()));
    }
    kept_as_is_.resize(constraints.size(), false);
    for (size_t b = 0; b < constraints.size() && b < repair_margins_.size(); b++) {
        constraints[b]->repair_margin = repair_margins_[b];
    }
    // The new blocks' bounds, so that their violations (the constraint table after solve) are
    // measured against them and not against zeros.
    for (const auto& block : constraints) {
        block->compute_bounds();
    }
    // The old problem is needed only to return to it after the library's fine-grid check; kept
    // otherwise, it would hold a 1000-instance problem's blocks alive after the solve.
    if (!(for_check && library_rebuild_)) {
        previous_traj_.reset();
        previous_constraints_.clear();
        previous_costs_.clear();
    }
    return true;
}

void Optimizer::restore_previous() {
    traj = previous_traj_;
    constraints = std::move(previous_constraints_);
    costs = std::move(previous_costs_);
    previous_constraints_.clear();
    previous_costs_.clear();
    prepared_ = false;
    evaluated_ = costs_evaluated_ = false;
    kept_as_is_.assign(constraints.size(), false);
}

FineGridVerdict Optimizer::verify_on_fine_grid(const VecX& z, const RepairSettings& repair) {
    FineGridVerdict verdict;
    if (!traj || traj->tspan.size() < 2 || repair.samples < 2) {
        verdict.not_checked = "a single instant: nothing lies between instances";
        return verdict;
    }
    const VecX grid = traj->tspan;
    const VecX fine = VecX::LinSpaced(repair.samples, grid(0), grid(grid.size() - 1));
    const std::vector<double> margins = std::move(repair_margins_);
    repair_margins_.clear();  // the verdict is against the true bounds
    bool built = false;
    try {
        built = rebuild(fine, true);
    } catch (...) {
        repair_margins_ = margins;
        throw;
    }
    repair_margins_ = margins;
    if (!built) {
        verdict.not_checked = rebuild_refusal_.empty()
                                  ? "the problem's build_on_grid refused the fine grid"
                                  : rebuild_refusal_;
        return verdict;
    }
    const bool library = library_rebuild_;
    verdict.checked = true;
    verdict.samples = repair.samples;
    verdict.block_worst.assign(constraints.size(), 0.0);
    std::vector<double> at_instance(repair.samples, 0.0);
    for (size_t b = 0; b < constraints.size(); b++) {
        Constraints& block = *constraints[b];
        if (kept_as_is_[b]) {
            verdict.unverified.push_back(block.name);
            continue;
        }
        block.compute(z, false, false);
        block.compute_bounds();
        for (int k = 0; k < block.m; k++) {
            const double excess = std::isfinite(block.g(k))
                                      ? block.violation(k) - block.fine_grid_allowance(k)
                                      : std::numeric_limits<double>::infinity();
            if (excess <= repair.tolerance) {
                continue;
            }
            verdict.failing_rows++;
            verdict.block_worst[b] = std::max(verdict.block_worst[b], excess);
            const int i = block.row_instance(k);
            if (i >= 0 && i < repair.samples) {
                at_instance[i] = std::max(at_instance[i], excess);
            }
            if (excess > verdict.worst) {
                verdict.worst = excess;
                verdict.worst_block = block.name;
                verdict.worst_where = block.row_description(k);
                verdict.worst_time = i >= 0 && i < repair.samples ? fine(i) : grid(grid.size() - 1);
            }
        }
    }
    verdict.ok = verdict.failing_rows == 0;
    // The worst sample of each stretch of consecutive failing samples.
    std::vector<std::pair<double, double>> stretches;  // (excess, time)
    for (int i = 0; i < repair.samples;) {
        if (at_instance[i] <= 0.0) {
            i++;
            continue;
        }
        int worst = i;
        for (; i < repair.samples && at_instance[i] > 0.0; i++) {
            worst = at_instance[i] > at_instance[worst] ? i : worst;
        }
        stretches.emplace_back(at_instance[worst], fine(worst));
    }
    std::sort(stretches.begin(), stretches.end(), std::greater<>());
    for (const auto& [excess, time] : stretches) {
        verdict.violation_times.push_back(time);
    }
    if (library) {
        // Built from the problem's own blocks: put those back (a user's handles stay valid).
        restore_previous();
    } else if (!rebuild(grid)) {
        throw RaptorError(
            "Optimizer::verify_on_fine_grid: build_on_grid took the fine grid but "
            "refused the problem's own grid");
    }
    evaluate_all(z, false);
    return verdict;
}

namespace {

bool converged(Ipopt::ApplicationReturnStatus status) {
    return status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
}

}  // namespace

/// One round's solution, as solve() may return it.
struct Optimizer::Candidate {
    int round = 0;
    VecX z, grid;
    std::vector<double> margins;
    Ipopt::ApplicationReturnStatus app_status = Ipopt::Internal_Error;
    Ipopt::SolverReturn status = Ipopt::UNASSIGNED;
    double obj_value = 0.0, solve_time = 0.0, max_violation = 0.0;
    int iterations = 0, restoration_iterations = 0;
    std::string max_violation_block, max_violation_where;
    bool feasible = false;
    FineGridVerdict verdict;

    /// 0: verified; 1: converged and feasible at its instances; 2: the rest.
    int rank() const {
        const bool solved = converged(app_status) && feasible;
        return solved && verdict.checked && verdict.ok ? 0 : (solved ? 1 : 2);
    }
    double violation() const {
        return std::max(verdict.checked ? verdict.worst : 0.0, max_violation);
    }
    /// Later rounds win ties: they were solved on more instances.
    bool at_least_as_good_as(const Candidate& other) const {
        if (rank() != other.rank()) {
            return rank() < other.rank();
        }
        return rank() == 0 || violation() <= other.violation();
    }
};

Optimizer::Candidate Optimizer::candidate(int round) const {
    Candidate c;
    c.round = round;
    c.z = solution;
    c.grid = traj ? traj->tspan : VecX();
    c.margins = repair_margins_;
    c.app_status = solve_status;
    c.status = status;
    c.obj_value = obj_value;
    c.solve_time = solve_time;
    c.iterations = iterations;
    c.restoration_iterations = restoration_iterations;
    c.max_violation = max_violation;
    c.max_violation_block = max_violation_block;
    c.max_violation_where = max_violation_where;
    c.feasible = ifFeasible;
    c.verdict = fine_grid;
    return c;
}

void Optimizer::return_to(const Candidate& c) {
    const std::vector<double> margins_now = repair_margins_;
    repair_margins_ = c.margins;
    if (!rebuild(c.grid)) {
        repair_margins_ = margins_now;  // the problem refused a grid it took before: stay
        return;
    }
    solution = c.z;
    solve_status = c.app_status;
    status = c.status;
    obj_value = c.obj_value;
    solve_time = c.solve_time;
    iterations = c.iterations;
    restoration_iterations = c.restoration_iterations;
    max_violation = c.max_violation;
    max_violation_block = c.max_violation_block;
    max_violation_where = c.max_violation_where;
    ifFeasible = c.feasible;
    fine_grid = c.verdict;
    evaluate_all(solution, false);
}

Ipopt::ApplicationReturnStatus Optimizer::solve(const SolverSettings& settings,
                                                const RepairSettings& repair) {
    if (ReferenceCount() < 1) {
        throw RaptorError(
            "Optimizer::solve: the problem must be held by an Ipopt::SmartPtr (Ipopt's "
            "OptimizeTNLP takes one and would delete a problem that is not)");
    }
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = make_ipopt(settings);
    // Ipopt's second-order derivative checker asks for the Jacobian at the same n perturbed
    // points once per constraint row: n m evaluations (56,000 on the exciting-trajectory
    // problem) where n + 1 suffice.
    const int memory_before = jacobian_memory;
    if (settings.derivative_test && traj) {
        jacobian_memory = std::max(jacobian_memory, traj->varLength + 2);
    }
    repair_rounds = 0;
    best_round = 0;
    repair_margins_.clear();
    fine_grid = FineGridVerdict();
    fine_grid.not_checked = "repair off";
    initial_grid_size = traj ? static_cast<int>(traj->tspan.size()) : 0;
    solve_status = app->OptimizeTNLP(this);
    iterations_all_rounds = iterations;
    solve_time_all_rounds = solve_time;
    std::optional<Candidate> best;
    while (repair.enabled && !is_setup_failure(solve_status) && solution.size() > 0) {
        fine_grid = verify_on_fine_grid(solution, repair);
        Candidate now = candidate(repair_rounds);
        if (!best || now.at_least_as_good_as(*best)) {
            best = std::move(now);
        }
        if (!fine_grid.checked || fine_grid.ok || repair_rounds >= repair.max_rounds ||
            (stop_request != nullptr && stop_request->load())) {
            break;
        }
        // Refine: the worst instants of the failing stretches join the grid.
        const VecX grid = traj->tspan;
        std::vector<double> times(grid.data(), grid.data() + grid.size());
        const double span = grid(grid.size() - 1) - grid(0);
        int added = 0;
        for (double t : fine_grid.violation_times) {
            if (added >= repair.max_added_per_round) {
                break;
            }
            bool present = false;
            for (double s : times) {
                present = present || std::abs(s - t) <= 1e-9 * std::max(1.0, span);
            }
            if (!present) {
                times.push_back(t);
                added++;
            }
        }
        std::sort(times.begin(), times.end());
        bool repaired = added > 0 && rebuild(Eigen::Map<const VecX>(
                                         times.data(), static_cast<Eigen::Index>(times.size())));
        if (!repaired) {
            // The grid cannot grow there: tighten the failing blocks instead.
            repair_margins_.resize(constraints.size(), 0.0);
            for (size_t b = 0; b < constraints.size() && b < fine_grid.block_worst.size(); b++) {
                if (fine_grid.block_worst[b] > 0.0) {
                    repair_margins_[b] += 1.5 * fine_grid.block_worst[b] + repair.tolerance;
                    repaired = true;
                }
            }
            if (!repaired || !rebuild(grid)) {
                break;
            }
        }
        initial_guess = solution;
        repair_rounds++;
        solve_status = app->OptimizeTNLP(this);
        iterations_all_rounds += iterations;
        solve_time_all_rounds += solve_time;
        if (is_setup_failure(solve_status) || solution.size() == 0) {
            break;
        }
    }
    if (best && best->round != repair_rounds) {
        return_to(*best);
    }
    best_round = best ? best->round : repair_rounds;
    certification.reset();
    certify_rounds = 0;
    if (repair.enabled && repair.certify && traj && solution.size() > 0 &&
        !is_setup_failure(solve_status)) {
        certify_and_repair(*app, repair);
    }
    final_grid_size = traj ? static_cast<int>(traj->tspan.size()) : 0;
    jacobian_memory = memory_before;
    jacobian_memory_.clear();
    if (repair.warn_unverified && repair.enabled && !is_setup_failure(solve_status)) {
        const std::string gap = unverified_summary();
        if (!gap.empty()) {
            std::cerr << "RAPTOR: " << gap << "\n";
        }
    }
    return solve_status;
}

void Optimizer::certify_and_repair(Ipopt::IpoptApplication& app, const RepairSettings& repair) {
    for (;;) {
        auto report =
            std::make_shared<CertificationReport>(certify(*this, solution, repair.certification));
        certification = report;
        // Undecided after the subdivision (not for want of a method): repairable too.
        auto repairable = [](const FamilyCertificate& f) {
            return f.verdict == Verdict::Violated ||
                   (f.verdict == Verdict::Undecided && f.reason.empty() &&
                    f.worst.to > f.worst.from);
        };
        const bool any = std::any_of(report->families.begin(), report->families.end(), repairable);
        if (!any || certify_rounds >= repair.certify_rounds ||
            (stop_request != nullptr && stop_request->load())) {
            return;
        }
        // Each violated family: its time joins the grid, its block's margin grows by 1.5 x
        // the rigorous excess (the whole family's when known, else the found point's). Each
        // undecided one: the undecided interval's midpoint, 1.5 x its possible excess (at least
        // certify_undecided_margin).
        const Candidate before = candidate(best_round);
        const VecX grid = traj->tspan;
        std::vector<double> times(grid.data(), grid.data() + grid.size());
        const double span = grid(grid.size() - 1) - grid(0);
        repair_margins_.resize(constraints.size(), 0.0);
        for (size_t b = 0; b < report->families.size() && b < constraints.size(); b++) {
            const FamilyCertificate& f = report->families[b];
            if (!repairable(f)) {
                continue;
            }
            double time = f.worst.time;
            if (f.verdict == Verdict::Violated) {
                const double at_point = f.worst.value.lo > f.worst.bound
                                            ? f.worst.value.hi - f.worst.bound
                                            : f.worst.bound - f.worst.value.lo;
                const double excess =
                    std::max(at_point, f.worst.margin < 0.0 ? -f.worst.margin : 0.0);
                repair_margins_[b] += 1.5 * excess + 1e-9;
            } else {
                repair_margins_[b] +=
                    std::max(1.5 * f.worst.shortfall, repair.certify_undecided_margin);
                time = 0.5 * (f.worst.from + f.worst.to);
            }
            bool present = false;
            for (double s : times) {
                present = present || std::abs(s - time) <= 1e-9 * std::max(1.0, span);
            }
            if (!present) {
                times.push_back(time);
            }
        }
        std::sort(times.begin(), times.end());
        const bool grown =
            times.size() > static_cast<size_t>(grid.size()) &&
            rebuild(Eigen::Map<const VecX>(times.data(), static_cast<Eigen::Index>(times.size())));
        if (!grown && !rebuild(grid)) {
            return;
        }
        initial_guess = solution;
        repair_rounds++;
        certify_rounds++;
        solve_status = app.OptimizeTNLP(this);
        iterations_all_rounds += iterations;
        solve_time_all_rounds += solve_time;
        if (is_setup_failure(solve_status) || solution.size() == 0) {
            return_to(before);
            return;
        }
        fine_grid = verify_on_fine_grid(solution, repair);
        const bool kept = (solve_status == Ipopt::Solve_Succeeded ||
                           solve_status == Ipopt::Solved_To_Acceptable_Level) &&
                          (!fine_grid.checked || fine_grid.ok);
        if (!kept) {
            return_to(before);
            certification = report;
            return;
        }
        best_round = repair_rounds;
    }
}

std::string Optimizer::unverified_summary() const {
    if (!fine_grid.checked) {
        if (fine_grid.not_checked == "repair off" ||
            fine_grid.not_checked.rfind("a single instant", 0) == 0) {
            return "";
        }
        return "the solution was NOT verified between the instances: " + fine_grid.not_checked;
    }
    if (fine_grid.unverified.empty()) {
        return "";
    }
    std::string names;
    for (const std::string& name : fine_grid.unverified) {
        names += (names.empty() ? "" : ", ") + name;
    }
    return "not verified between the instances (no on_grid hook; checked at the instances only): " +
           names;
}

void Optimizer::print_fine_grid_verdict() const {
    if (!fine_grid.checked) {
        std::cout << "fine grid: not checked (" << fine_grid.not_checked << ")\n";
        return;
    }
    std::cout << "fine grid (" << fine_grid.samples << " samples): ";
    if (fine_grid.ok) {
        std::cout << (fine_grid.unverified.empty() ? "every row within its bounds"
                                                   : "every checked row within its bounds");
    } else {
        std::cout << "VIOLATED in " << fine_grid.failing_rows << " rows, worst by "
                  << fine_grid.worst << " in " << fine_grid.worst_block << " ("
                  << fine_grid.worst_where << ")";
    }
    std::cout << "; " << repair_rounds << " repair round" << (repair_rounds == 1 ? "" : "s")
              << " (grid " << initial_grid_size << " -> " << final_grid_size << " instances, "
              << iterations_all_rounds << " iterations and " << solve_time_all_rounds
              << " s in all)";
    if (best_round != repair_rounds) {
        std::cout << "; returned the solution of round " << best_round
                  << (best_round == 0 ? " (the first solve)" : "")
                  << ", the best seen (the later rounds were worse)";
    }
    std::cout << "\n";
    if (!fine_grid.unverified.empty()) {
        std::cout << "  " << unverified_summary() << "\n";
    }
}

}  // namespace RAPTOR
