#include "Constraints.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>

namespace RAPTOR {

std::shared_ptr<Constraints> Constraints::on_grid(Regrid&) const {
    return nullptr;
}

Constraints::Constraints(std::string name_in, int m_in, int varLength_in)
    : name(std::move(name_in)), m(m_in), varLength(varLength_in) {
    if (m < 0 || varLength < 1) {
        throw RaptorError(name + ": m = " + std::to_string(m) + ", varLength = " +
                          std::to_string(varLength) + ", expected m >= 0 and varLength >= 1");
    }
    g = VecX::Zero(m);
    g_lb = VecX::Zero(m);
    g_ub = VecX::Zero(m);
    pg_pz = MatX::Zero(m, varLength);
}

void Constraints::compute(const VecX& z, bool compute_derivatives, bool compute_hessian) {
    check_decision_vector(name, "compute", z, varLength);
    compute_derivatives = compute_derivatives || compute_hessian;
    const int level = EvaluationCache::order(compute_derivatives, compute_hessian);
    if (cache_.up_to_date(z, level)) {
        return;
    }
    // The contract of evaluate(): what it is asked for is zeroed beforehand, so that a block
    // may add into pg_pz and pg_pz_pz (a user block summing terms does), at every call.
    if (compute_derivatives) {
        pg_pz.setZero();
    }
    if (compute_hessian) {
        if (pg_pz_pz.size() != m) {
            pg_pz_pz.resize(m);
        }
        for (int k = 0; k < m; k++) {
            if (pg_pz_pz(k).rows() != varLength || pg_pz_pz(k).cols() != varLength) {
                pg_pz_pz(k) = MatX::Zero(varLength, varLength);
            } else {
                pg_pz_pz(k).setZero();
            }
        }
    }
    evaluate(z, compute_derivatives, compute_hessian);
    cache_.store(z, level);
}

void Constraints::compute_bounds() {
    fill_bounds();
    check_size(name + "::compute_bounds", "g_lb", g_lb.size(), m);
    check_size(name + "::compute_bounds", "g_ub", g_ub.size(), m);
    if (repair_margin != 0.0) {
        for (int k = 0; k < m; k++) {
            if (row_instance(k) < 0) {
                continue;
            }
            const double lower = std::isfinite(g_lb(k)) ? g_lb(k) + repair_margin : g_lb(k);
            const double upper = std::isfinite(g_ub(k)) ? g_ub(k) - repair_margin : g_ub(k);
            const double middle = 0.5 * (g_lb(k) + g_ub(k));
            g_lb(k) = lower <= upper ? lower : middle;
            g_ub(k) = lower <= upper ? upper : middle;
        }
    }
    for (int k = 0; k < m; k++) {
        if (std::isnan(g_lb(k)) || std::isnan(g_ub(k))) {
            throw RaptorError(name + ": bound of row " + std::to_string(k) + " (" +
                              row_description(k) + ") is NaN");
        }
        if (g_lb(k) > g_ub(k)) {
            throw RaptorError(name + ": row " + std::to_string(k) + " (" + row_description(k) +
                              ") has lower bound " + to_string(g_lb(k)) + " above upper bound " +
                              to_string(g_ub(k)));
        }
    }
}

void Constraints::weighted_hessian(const VecX& z, const VecX& lambda, MatX& H) {
    if (lambda.size() != m) {
        check_size(name + "::weighted_hessian", "lambda", lambda.size(), m);
    }
    compute(z, true, true);
    for (int k = 0; k < m; k++) {
        if (lambda(k) != 0.0) {
            H += lambda(k) * pg_pz_pz(k);
        }
    }
}

double Constraints::violation(int k) const {
    return std::max({g_lb(k) - g(k), g(k) - g_ub(k), 0.0});
}

double Constraints::max_violation(int* row) const {
    double worst = 0.0;
    int where = m > 0 ? 0 : -1;
    for (int k = 0; k < m; k++) {
        if (violation(k) > worst) {
            worst = violation(k);
            where = k;
        }
    }
    if (row != nullptr) {
        *row = where;
    }
    return worst;
}

std::string Constraints::row_description(int k) const {
    return "row " + std::to_string(k);
}

int Constraints::row_instance(int) const {
    return -1;
}

double Constraints::fine_grid_allowance(int) const {
    return 0.0;
}

int Constraints::print_violation_information(double tol) const {
    int count = 0;
    for (int k = 0; k < m; k++) {
        const double v = violation(k);
        if (v <= tol) {
            continue;
        }
        const bool below = g(k) < g_lb(k);
        std::cout << "  " << name << " [" << k << "] " << row_description(k) << ": value "
                  << std::setprecision(6) << g(k)
                  << (below ? " below lower bound " : " above upper bound ")
                  << (below ? g_lb(k) : g_ub(k)) << " by " << v << "\n";
        count++;
    }
    return count;
}

void Constraints::declare_row(int row, const std::vector<int>& columns) {
    for (int c : columns) {
        jacobian_pattern.emplace_back(row, c);
    }
}

void Constraints::finish_pattern() {
    std::sort(jacobian_pattern.begin(), jacobian_pattern.end());
    jacobian_pattern.erase(std::unique(jacobian_pattern.begin(), jacobian_pattern.end()),
                           jacobian_pattern.end());
}

}  // namespace RAPTOR
