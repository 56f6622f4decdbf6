#include "Trajectories.h"

#include <algorithm>
#include <cmath>

namespace RAPTOR {

void check_trajectory_joints(const std::string& who, const Trajectories* traj, int nv,
                             const std::string& model_name) {
    if (traj == nullptr) {
        throw RaptorError(who + ": trajectory is null");
    }
    if (traj->Nact != nv) {
        throw RaptorError(who + ": the trajectory has Nact = " + std::to_string(traj->Nact) +
                          " joints, model '" + model_name + "' has nv = " + std::to_string(nv));
    }
}

void check_degree(const std::string& who, int degree) {
    if (degree < 0 || degree >= kMaxBasisSize) {
        throw RaptorError(who + ": degree = " + std::to_string(degree) +
                          ", expected 0 <= degree <= " + std::to_string(kMaxBasisSize - 1));
    }
}

Eigen::VectorXd make_time_grid(double T, int N, TimeDiscretization discretization) {
    if (!(T > 0.0) || !std::isfinite(T)) {
        throw RaptorError("time grid: T = " + to_string(T) + ", expected a finite T > 0");
    }
    if (N < 1) {
        throw RaptorError("time grid: N = " + std::to_string(N) + ", expected N >= 1");
    }
    Eigen::VectorXd tspan(N);
    if (discretization == Uniform) {
        for (int i = 0; i < N; i++) {
            tspan(i) = N == 1 ? 0.0 : T * i / (N - 1);
        }
        if (N > 1) {
            tspan(N - 1) = T;  // T (N-1)/(N-1) can round above T (0.4 * 3 / 3)
        }
        return tspan;
    }
    if (discretization != Chebyshev) {
        throw RaptorError("time grid: unknown discretization " + std::to_string(discretization));
    }
    if (N < 2) {
        throw RaptorError("time grid: Chebyshev needs N >= 2, got N = " + std::to_string(N));
    }
    tspan(0) = 0.0;
    tspan(N - 1) = T;
    for (int i = 1; i < N - 1; i++) {
        tspan(i) = T / 2.0 * (1.0 + std::cos(M_PI * (2.0 * (N - i) - 3.0) / (2.0 * (N - 2))));
    }
    return tspan;
}

Trajectories::Trajectories(int varLength_in, const VecX& tspan_in, int Nact_in)
    : Trajectories(varLength_in, tspan_in, Nact_in, false) {}

Trajectories::Trajectories(int varLength_in, const VecX& tspan_in, int Nact_in,
                           bool allow_repeated_times) {
    if (tspan_in.size() < 1) {
        throw RaptorError("Trajectories: tspan is empty, expected at least one time");
    }
    check_finite("Trajectories", "tspan", tspan_in);
    for (Eigen::Index i = 1; i < tspan_in.size(); i++) {
        const bool ordered =
            allow_repeated_times ? tspan_in(i) >= tspan_in(i - 1) : tspan_in(i) > tspan_in(i - 1);
        if (!ordered) {
            throw RaptorError("Trajectories: tspan is not increasing: tspan(" +
                              std::to_string(i - 1) + ") = " + to_string(tspan_in(i - 1)) +
                              ", tspan(" + std::to_string(i) + ") = " + to_string(tspan_in(i)));
        }
    }
    tspan = tspan_in;
    N = static_cast<int>(tspan.size());
    T = tspan(N - 1);
    allocate(varLength_in, Nact_in);
}

Trajectories::Trajectories(int varLength_in, double T_in, int N_in, int Nact_in,
                           TimeDiscretization discretization) {
    tspan = make_time_grid(T_in, N_in, discretization);
    T = T_in;
    N = N_in;
    allocate(varLength_in, Nact_in);
}

void Trajectories::allocate(int varLength_in, int Nact_in) {
    if (Nact_in < 1) {
        throw RaptorError("Trajectories: Nact = " + std::to_string(Nact_in) +
                          ", expected at least one joint");
    }
    if (varLength_in < 1) {
        throw RaptorError("Trajectories: varLength = " + std::to_string(varLength_in) +
                          ", expected at least one decision variable");
    }
    varLength = varLength_in;
    Nact = Nact_in;
    q.resize(N);
    q_d.resize(N);
    q_dd.resize(N);
    pq_pz.resize(N);
    pq_d_pz.resize(N);
    pq_dd_pz.resize(N);
    for (int i = 0; i < N; i++) {
        q(i) = VecX::Zero(Nact);
        q_d(i) = VecX::Zero(Nact);
        q_dd(i) = VecX::Zero(Nact);
        pq_pz(i) = MatX::Zero(Nact, varLength);
        pq_d_pz(i) = MatX::Zero(Nact, varLength);
        pq_dd_pz(i) = MatX::Zero(Nact, varLength);
    }
}

void Trajectories::allocate_hessians() {
    pq_pz_pz.resize(Nact, N);
    pq_d_pz_pz.resize(Nact, N);
    pq_dd_pz_pz.resize(Nact, N);
    for (int i = 0; i < N; i++) {
        for (int j = 0; j < Nact; j++) {
            pq_pz_pz(j, i) = MatX::Zero(varLength, varLength);
            pq_d_pz_pz(j, i) = MatX::Zero(varLength, varLength);
            pq_dd_pz_pz(j, i) = MatX::Zero(varLength, varLength);
        }
    }
    hessians_allocated_ = true;
}

std::shared_ptr<Trajectories> Trajectories::on_grid(const VecX&) const {
    return nullptr;
}

void Trajectories::set_grid(const VecX& tspan_in) {
    if (tspan_in.size() < 1) {
        throw RaptorError(name() + "::on_grid: tspan is empty, expected at least one time");
    }
    check_finite(name() + "::on_grid", "tspan", tspan_in);
    // The span's rounding: a grid built as T * s or as linspace(0, T) may end an ulp past T.
    const double slack = 1e-12 * std::max(1.0, std::abs(T));
    for (Eigen::Index i = 0; i < tspan_in.size(); i++) {
        if (tspan_in(i) < -slack || tspan_in(i) > T + slack ||
            (i > 0 && !(tspan_in(i) > tspan_in(i - 1)))) {
            throw RaptorError(name() + "::on_grid: tspan(" + std::to_string(i) +
                              ") = " + to_string(tspan_in(i)) +
                              (i > 0 && !(tspan_in(i) > tspan_in(i - 1))
                                   ? " is not after tspan(" + std::to_string(i - 1) + ")"
                                   : " is outside the span [0, " + to_string(T) + "]"));
        }
    }
    tspan = tspan_in.cwiseMax(0.0).cwiseMin(T);
    N = static_cast<int>(tspan.size());
    allocate(varLength, Nact);
    pq_pz_pz.resize(0, 0);
    pq_d_pz_pz.resize(0, 0);
    pq_dd_pz_pz.resize(0, 0);
    hessians_allocated_ = false;
    cache_ = EvaluationCache();
    instance_dependencies_.clear();
    instance_offsets_.clear();
}

std::vector<int> Trajectories::joint_dependencies(int) const {
    std::vector<int> all(varLength);
    for (int k = 0; k < varLength; k++) {
        all[k] = k;
    }
    return all;
}

std::vector<int> Trajectories::instance_dependencies(int, int j) const {
    return joint_dependencies(j);
}

/// The contiguous range [first, first + count) of z.
std::vector<int> z_range(int first, int count) {
    std::vector<int> out(count);
    for (int k = 0; k < count; k++) {
        out[k] = first + k;
    }
    return out;
}

void Trajectories::check_decision_vector(const VecX& z, const char* caller) const {
    // name() is virtual and builds a string: only on failure, this runs on every compute.
    if (z.size() != varLength || !z.allFinite()) {
        RAPTOR::check_decision_vector(name(), caller, z, varLength);
    }
}

void Trajectories::compute(const VecX& z, bool compute_derivatives, bool compute_hessian) {
    check_decision_vector(z, "compute");
    compute_derivatives = compute_derivatives || compute_hessian;
    const int level = EvaluationCache::order(compute_derivatives, compute_hessian);
    if (cache_.up_to_date(z, level)) {
        return;
    }
    if (compute_hessian && !hessians_allocated_) {
        allocate_hessians();
    }
    if (dependencies_.empty()) {
        dependency_offsets_.assign(1, 0);
        for (int j = 0; j < Nact; j++) {
            dependencies_.push_back(joint_dependencies(j));
            const int count = static_cast<int>(dependencies_.back().size());
            dependency_offsets_.push_back(dependency_offsets_.back() + count);
            max_dependencies_ = std::max(max_dependencies_, count);
        }
    }
    if (instance_dependencies_.empty()) {
        instance_offsets_.clear();
        for (int i = 0; i < N; i++) {
            instance_offsets_.push_back(0);
            for (int j = 0; j < Nact; j++) {
                instance_dependencies_.push_back(instance_dependencies(i, j));
                const std::vector<int>& deps = instance_dependencies_.back();
                if (deps.size() > dependencies_[j].size()) {
                    throw RaptorError(name() + "::instance_dependencies(" + std::to_string(i) +
                                      ", " + std::to_string(j) + ") lists " +
                                      std::to_string(deps.size()) + " entries, more than the " +
                                      std::to_string(dependencies_[j].size()) +
                                      " of joint_dependencies");
                }
                instance_offsets_.push_back(instance_offsets_.back() +
                                            static_cast<int>(deps.size()));
            }
        }
    }
    compute_grid(z, compute_derivatives, compute_hessian);
    cache_.store(z, level);
}

void Trajectories::chain_rule(int i, const MatX& dy_dq, const MatX* dy_dv, const MatX* dy_da,
                              MatX& out) const {
    if (instance_dependencies_.empty()) {
        throw RaptorError(name() + "::chain_rule: call compute() with derivatives first");
    }
    out.setZero();
    const MatX &Jq = pq_pz(i), &Jv = pq_d_pz(i), &Ja = pq_dd_pz(i);
    // Raw columns: a few rows (3 for a position) where Eigen's dynamic-size expressions cost
    // more than the arithmetic. The same operations in the same order as out.col(c) += ....
    const Eigen::Index rows = out.rows();
    double* o = out.data();
    auto add = [rows](double* column, double w, const double* y) {
        for (Eigen::Index r = 0; r < rows; r++) {
            column[r] += w * y[r];
        }
    };
    for (int m = 0; m < Nact; m++) {
        const double* yq = dy_dq.data() + m * dy_dq.rows();
        const double* yv = dy_dv != nullptr ? dy_dv->data() + m * dy_dv->rows() : nullptr;
        const double* ya = dy_da != nullptr ? dy_da->data() + m * dy_da->rows() : nullptr;
        for (const int c : instance_dependencies_[static_cast<size_t>(i) * Nact + m]) {
            double* column = o + c * rows;
            add(column, Jq(m, c), yq);
            if (yv != nullptr) {
                add(column, Jv(m, c), yv);
            }
            if (ya != nullptr) {
                add(column, Ja(m, c), ya);
            }
        }
    }
}

void Trajectories::chain_rule_add_row(int i, const VecX& dy_dq, MatX& out, int row) const {
    if (instance_dependencies_.empty()) {
        throw RaptorError(name() + "::chain_rule_add_row: call compute() with derivatives first");
    }
    const MatX& Jq = pq_pz(i);
    for (int m = 0; m < Nact; m++) {
        const double w = dy_dq(m);
        if (w == 0.0) {
            continue;
        }
        for (const int c : instance_dependencies_[static_cast<size_t>(i) * Nact + m]) {
            out(row, c) += w * Jq(m, c);
        }
    }
}

Trajectories::MatX Trajectories::hessian_chain_rule_scratch() const {
    int total = 0, largest = 0;
    for (int j = 0; j < Nact; j++) {
        const int count = static_cast<int>(joint_dependencies(j).size());
        total += count;
        largest = std::max(largest, count);
    }
    return MatX::Zero(3, total + largest);
}

void Trajectories::hessian_chain_rule(int i, const MatX& Hx, MatX& out, MatX& scratch) const {
    if (instance_dependencies_.empty()) {
        throw RaptorError(name() + "::hessian_chain_rule: call compute() with derivatives first");
    }
    out.setZero();
    add_hessian_chain_rule(i, Hx, out, scratch);
}

void Trajectories::add_hessian_chain_rule(int i, const MatX& Hx, MatX& out, MatX& scratch) const {
    if (instance_dependencies_.empty()) {
        throw RaptorError(name() +
                          "::add_hessian_chain_rule: call compute() with derivatives first");
    }
    const int kinds = static_cast<int>(Hx.rows()) / Nact;  // 1: q only; 3: q, q_d, q_dd
    const MatX* P[3] = {&pq_pz(i), &pq_d_pz(i), &pq_dd_pz(i)};
    // Gather each joint's Jacobian entries: G(kind, offset_m + t) = P_kind(m, deps_m[t]), and
    // keep room for one 3 x max_m |deps_m| product after them.
    // (The instance's lists are subsets of the joints': the joints' sizes always suffice.)
    scratch.resize(3, dependency_offsets_[Nact] + max_dependencies_);
    const std::vector<int>* dependencies = &instance_dependencies_[static_cast<size_t>(i) * Nact];
    const int* offsets = &instance_offsets_[static_cast<size_t>(i) * (Nact + 1)];
    for (int m = 0; m < Nact; m++) {
        const std::vector<int>& deps = dependencies[m];
        for (size_t t = 0; t < deps.size(); t++) {
            for (int kind = 0; kind < 3; kind++) {
                // Rows past `kinds` are zeros: the products below always read three.
                scratch(kind, offsets[m] + t) = kind < kinds ? (*P[kind])(m, deps[t]) : 0.0;
            }
        }
    }
    const double* G = scratch.data();
    double* u = scratch.data() + 3 * offsets[Nact];
    // Block (m1, m2) of P^T Hx P lives on deps_m1 x deps_m2:
    //   sum_k1 G_k1,m1^T u_k1 with u_k1 = sum_k2 Hx(k1 nq + m1, k2 nq + m2) G_k2,m2.
    // Hx is symmetric, so block (m2, m1) is the transpose of block (m1, m2): m1 <= m2 only.
    double* data = out.data();
    const Eigen::Index ld = out.rows();
    for (int m2 = 0; m2 < Nact; m2++) {
        const std::vector<int>& deps2 = dependencies[m2];
        const int d2 = static_cast<int>(deps2.size()), o2 = offsets[m2];
        for (int m1 = 0; m1 <= m2; m1++) {
            double h[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
            bool any = false;
            for (int k1 = 0; k1 < kinds; k1++) {
                for (int k2 = 0; k2 < kinds; k2++) {
                    h[k1][k2] = Hx(k1 * Nact + m1, k2 * Nact + m2);
                    any = any || h[k1][k2] != 0.0;
                }
            }
            if (!any) {
                continue;
            }
            for (int t = 0; t < d2; t++) {
                const double* g = G + 3 * (o2 + t);
                for (int k1 = 0; k1 < 3; k1++) {
                    u[3 * t + k1] = h[k1][0] * g[0] + h[k1][1] * g[1] + h[k1][2] * g[2];
                }
            }
            const std::vector<int>& deps1 = dependencies[m1];
            const int d1 = static_cast<int>(deps1.size()), o1 = offsets[m1];
            for (int t = 0; t < d2; t++) {
                const int c2 = deps2[t];
                const double* ut = u + 3 * t;
                for (int s = 0; s < d1; s++) {
                    const double* g = G + 3 * (o1 + s);
                    const double value = g[0] * ut[0] + g[1] * ut[1] + g[2] * ut[2];
                    const int c1 = deps1[s];
                    data[c1 + ld * c2] += value;
                    if (m1 != m2) {
                        data[c2 + ld * c1] += value;
                    }
                }
            }
        }
    }
}

void Trajectories::compute_grid(const VecX& z, bool compute_derivatives, bool compute_hessian) {
    // Linear classes leave their zero Hessians untouched.
    const bool hessian = compute_hessian && !hessian_is_zero();
    for (int i = 0; i < N; i++) {
        evaluate(z, tspan(i), q(i), q_d(i), q_dd(i), compute_derivatives ? &pq_pz(i) : nullptr,
                 compute_derivatives ? &pq_d_pz(i) : nullptr,
                 compute_derivatives ? &pq_dd_pz(i) : nullptr, hessian ? &pq_pz_pz(0, i) : nullptr,
                 hessian ? &pq_d_pz_pz(0, i) : nullptr, hessian ? &pq_dd_pz_pz(0, i) : nullptr);
    }
}

void Trajectories::compute(const VecX& z, double t, VecX& q_out, VecX& q_d_out,
                           VecX& q_dd_out) const {
    check_decision_vector(z, "compute");
    if (!std::isfinite(t)) {
        throw RaptorError(name() + "::compute: t = " + to_string(t) + ", expected a finite time");
    }
    q_out.resize(Nact);
    q_d_out.resize(Nact);
    q_dd_out.resize(Nact);
    evaluate(z, t, q_out, q_d_out, q_dd_out, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr);
}

}  // namespace RAPTOR
