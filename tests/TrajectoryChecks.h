// One derivative test for every trajectory class (crocoddyl's numdiff pattern): the same checks
// run on whatever Trajectories object a test builds.
#ifndef RAPTOR_TESTS_TRAJECTORY_CHECKS_H
#define RAPTOR_TESTS_TRAJECTORY_CHECKS_H

#include <boost/test/unit_test.hpp>
#include <random>

#include "FiniteDifference.h"
#include "Trajectories.h"

namespace RAPTOR {
namespace test {

inline Eigen::VectorXd random_vector(int n, unsigned seed, double lo = -1.0, double hi = 1.0) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(lo, hi);
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; i++) {
        v(i) = u(rng);
    }
    return v;
}

/// q, q_d, q_dd at every instance, stacked: [q(0); ...; q(N-1); q_d(0); ...; q_dd(N-1)].
inline Eigen::VectorXd stacked_values(Trajectories& traj, const Eigen::VectorXd& z) {
    traj.compute(z, false, false);
    Eigen::VectorXd out(3 * traj.N * traj.Nact);
    for (int i = 0; i < traj.N; i++) {
        out.segment(i * traj.Nact, traj.Nact) = traj.q(i);
        out.segment((traj.N + i) * traj.Nact, traj.Nact) = traj.q_d(i);
        out.segment((2 * traj.N + i) * traj.Nact, traj.Nact) = traj.q_dd(i);
    }
    return out;
}

/// Every Jacobian row, stacked: row j of pq_pz(i), then of pq_d_pz(i), then of pq_dd_pz(i).
inline Eigen::VectorXd stacked_jacobian_rows(Trajectories& traj, const Eigen::VectorXd& z) {
    traj.compute(z, true, false);
    const int n = traj.varLength;
    Eigen::VectorXd out(3 * traj.N * traj.Nact * n);
    int k = 0;
    for (const auto* J : {&traj.pq_pz, &traj.pq_d_pz, &traj.pq_dd_pz}) {
        for (int i = 0; i < traj.N; i++) {
            for (int j = 0; j < traj.Nact; j++) {
                out.segment(k, n) = (*J)(i).row(j).transpose();
                k += n;
            }
        }
    }
    return out;
}

/// Checks, at z:
///  - the Jacobians against central differences of q, q_d, q_dd (relative error <= tol);
///  - each Hessian against central differences of the analytic Jacobian rows;
///  - Hessians symmetric, and zero when the class says hessian_is_zero();
///  - q_d against the time derivative of q and q_dd against that of q_d (single-time
///    evaluation, central differences in t);
///  - single-time evaluation against the grid to 1e-12 (times where group members meet skipped).
void check_trajectory(Trajectories& traj, const Eigen::VectorXd& z, double tol = 1e-6);

}  // namespace test
}  // namespace RAPTOR

#endif
