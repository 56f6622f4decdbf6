// The assembled Jacobian and Lagrangian Hessian of any Optimizer against finite differences.
#ifndef RAPTOR_TESTS_OPTIMIZER_CHECKS_H
#define RAPTOR_TESTS_OPTIMIZER_CHECKS_H

#include <boost/test/unit_test.hpp>
#include <random>
#include <set>

#include "DynamicsFixtures.h"
#include "FiniteDifference.h"
#include "Optimizer.h"

namespace RAPTOR {
namespace test {

/// Ipopt's settings for the tests' solves: the library's, printing nothing.
inline SolverSettings quiet() {
    SolverSettings settings;
    settings.quiet = true;
    return settings;
}

using Index = Ipopt::Index;

/// Dense Jacobian and Lagrangian Hessian assembled through the TNLP interface, against central
/// differences of eval_g and of the Lagrangian gradient, with random multipliers.
void check_assembled_derivatives(Optimizer& nlp, const VecX& z, unsigned seed);

}  // namespace test
}  // namespace RAPTOR

#endif
