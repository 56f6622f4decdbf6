#include "LinearConstraints.h"

namespace RAPTOR {

namespace {
const MatX& checked(const MatX& A, const VecX& lower, const VecX& upper, const std::string& name) {
    check_size(name, "lower", lower.size(), A.rows());
    check_size(name, "upper", upper.size(), A.rows());
    if (!A.allFinite()) {
        throw RaptorError(name + ": A holds a non-finite entry");
    }
    return A;
}
}  // namespace

LinearConstraints::LinearConstraints(const MatX& A_in, const VecX& lower_in, const VecX& upper_in,
                                     std::string name_in)
    : Constraints(name_in, static_cast<int>(checked(A_in, lower_in, upper_in, name_in).rows()),
                  static_cast<int>(A_in.cols())),
      A(A_in),
      lower(lower_in),
      upper(upper_in) {
    for (int r = 0; r < A.rows(); r++) {
        for (int c = 0; c < A.cols(); c++) {
            if (A(r, c) != 0.0) {
                jacobian_pattern.emplace_back(r, c);
            }
        }
    }
    pg_pz = A;
}

void LinearConstraints::evaluate(const VecX& z, bool compute_derivatives, bool) {
    g.noalias() = A * z;
    if (compute_derivatives) {
        pg_pz = A;  // zeroed by compute() before every call that asks for it
    }
}

void LinearConstraints::weighted_hessian(const VecX&, const VecX& lambda, MatX&) {
    if (lambda.size() != m) {
        check_size(name + "::weighted_hessian", "lambda", lambda.size(), m);
    }
}

void LinearConstraints::fill_bounds() {
    g_lb = lower;
    g_ub = upper;
}

}  // namespace RAPTOR
