#ifndef RAPTOR_TESTS_COST_CHECKS_H
#define RAPTOR_TESTS_COST_CHECKS_H

#include <boost/test/unit_test.hpp>

#include "Costs.h"
#include "FiniteDifference.h"

namespace RAPTOR {
namespace test {

/// grad_f against central differences of f, hess_f against central differences of grad_f,
/// hess_f symmetric.
void check_cost(Costs& cost, const Eigen::VectorXd& z, double tol = 1e-6);

}  // namespace test
}  // namespace RAPTOR

#endif
