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

/// A block a user writes, without on_grid: one row g = z(0) within [lower, upper], named `name`
/// (what the repair and certification tests see of users' blocks).
class FirstCoefficientRow : public Constraints {
  public:
    FirstCoefficientRow(const std::string& name, int varLength, double lower, double upper)
        : Constraints(name, 1, varLength), lower_(lower), upper_(upper) {
        declare_row(0, {0});
        finish_pattern();
    }

  protected:
    void evaluate(const VecX& z, bool compute_derivatives, bool) override {
        g(0) = z(0);
        if (compute_derivatives) {
            pg_pz(0, 0) = 1.0;
        }
    }
    void fill_bounds() override {
        g_lb(0) = lower_;
        g_ub(0) = upper_;
    }

  private:
    double lower_, upper_;
};

using Index = Ipopt::Index;

/// Dense Jacobian and Lagrangian Hessian assembled through the TNLP interface, against central
/// differences of eval_g and of the Lagrangian gradient, with random multipliers.
void check_assembled_derivatives(Optimizer& nlp, const VecX& z, unsigned seed);

}  // namespace test
}  // namespace RAPTOR

#endif
