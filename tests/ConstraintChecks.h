// One derivative test for every constraint block (the crocoddyl test-factory pattern).
#ifndef RAPTOR_TESTS_CONSTRAINT_CHECKS_H
#define RAPTOR_TESTS_CONSTRAINT_CHECKS_H

#include <boost/test/unit_test.hpp>
#include <random>
#include <set>

#include "Constraints.h"
#include "FiniteDifference.h"

namespace RAPTOR {
namespace test {

/// Checks a constraint block at z:
///  - pg_pz against central differences of g, and each row's Hessian against central
///    differences of the analytic Jacobian row (relative error <= tol);
///  - every analytic and every finite-difference nonzero of the Jacobian and the Hessians lies
///    inside the declared jacobian_pattern;
///  - weighted_hessian with random multipliers equals the sum of the per-row Hessians;
///  - compute_bounds() succeeds and gives m bounds.
void check_constraint(Constraints& c, const Eigen::VectorXd& z, double tol = 1e-6,
                      unsigned seed = 1);

}  // namespace test
}  // namespace RAPTOR

#endif
