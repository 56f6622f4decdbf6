// The body of TrajectoryChecks.h's check, compiled once for every test (tests/CMakeLists.txt:
// raptor_test_checks), not in each test file that uses it.
#include "TrajectoryChecks.h"

#include <algorithm>

namespace RAPTOR {
namespace test {

void check_trajectory(Trajectories& traj, const Eigen::VectorXd& z, double tol) {
    const int n = traj.varLength, N = traj.N, Nact = traj.Nact;
    traj.compute(z, true, true);
    // Copies: the finite differences below recompute the trajectory.
    const auto q = traj.q, q_d = traj.q_d, q_dd = traj.q_dd;
    Eigen::MatrixXd J(3 * N * Nact, n);
    for (int i = 0; i < N; i++) {
        J.middleRows(i * Nact, Nact) = traj.pq_pz(i);
        J.middleRows((N + i) * Nact, Nact) = traj.pq_d_pz(i);
        J.middleRows((2 * N + i) * Nact, Nact) = traj.pq_dd_pz(i);
    }
    Eigen::MatrixXd H(3 * N * Nact * n, n);
    {
        int k = 0;
        for (const auto* Hs : {&traj.pq_pz_pz, &traj.pq_d_pz_pz, &traj.pq_dd_pz_pz}) {
            for (int i = 0; i < N; i++) {
                for (int j = 0; j < Nact; j++) {
                    const Eigen::MatrixXd& Hji = (*Hs)(j, i);
                    BOOST_REQUIRE(Hji.rows() == n && Hji.cols() == n);
                    BOOST_CHECK_SMALL((Hji - Hji.transpose()).cwiseAbs().maxCoeff(), 1e-12);
                    H.middleRows(k, n) = Hji;
                    k += n;
                }
            }
        }
    }

    const Eigen::MatrixXd J_fd = central_difference_jacobian(
        [&](const Eigen::VectorXd& x) { return stacked_values(traj, x); }, z);
    const double jacobian_error = relative_max_error(J, J_fd);
    BOOST_TEST_MESSAGE(traj.name() << ": Jacobian relative error " << jacobian_error);
    BOOST_CHECK_LE(jacobian_error, tol);

    const Eigen::MatrixXd H_fd = central_difference_jacobian(
        [&](const Eigen::VectorXd& x) { return stacked_jacobian_rows(traj, x); }, z);
    const double hessian_error = relative_max_error(H, H_fd);
    BOOST_TEST_MESSAGE(traj.name() << ": Hessian relative error " << hessian_error);
    BOOST_CHECK_LE(hessian_error, tol);
    if (traj.hessian_is_zero()) {
        BOOST_CHECK_EQUAL(H.cwiseAbs().maxCoeff(), 0.0);
        BOOST_CHECK_SMALL(H_fd.cwiseAbs().maxCoeff(), 1e-6);
    }

    // Every nonzero of the Jacobians (analytic and finite-difference) and of the Hessians lies
    // in the declared joint dependencies.
    for (int j = 0; j < Nact; j++) {
        std::vector<bool> declared(n, false);
        for (int k : traj.joint_dependencies(j)) {
            BOOST_REQUIRE(k >= 0 && k < n);
            declared[k] = true;
        }
        for (int r = 0; r < 3 * N; r++) {
            for (int k = 0; k < n; k++) {
                if (!declared[k]) {
                    BOOST_CHECK_EQUAL(J(r * Nact + j, k), 0.0);
                    BOOST_CHECK_SMALL(J_fd(r * Nact + j, k), 1e-9);
                    BOOST_CHECK_EQUAL(
                        H.middleRows((r * Nact + j) * n, n).col(k).cwiseAbs().maxCoeff(), 0.0);
                }
            }
        }
    }

    // The same at each instance for instance_dependencies, a subset of the joint's.
    for (int i = 0; i < N; i++) {
        for (int j = 0; j < Nact; j++) {
            const std::vector<int> deps = traj.instance_dependencies(i, j);
            const std::vector<int> all = traj.joint_dependencies(j);
            BOOST_CHECK(std::is_sorted(deps.begin(), deps.end()));
            BOOST_CHECK(std::includes(all.begin(), all.end(), deps.begin(), deps.end()));
            std::vector<bool> declared(n, false);
            for (int k : deps) {
                declared[k] = true;
            }
            for (int kind = 0; kind < 3; kind++) {
                const int r = (kind * N + i) * Nact + j;
                for (int k = 0; k < n; k++) {
                    if (!declared[k]) {
                        BOOST_CHECK_EQUAL(J(r, k), 0.0);
                        BOOST_CHECK_SMALL(J_fd(r, k), 1e-9);
                        BOOST_CHECK_EQUAL(H.middleRows(r * n, n).col(k).cwiseAbs().maxCoeff(), 0.0);
                    }
                }
            }
        }
    }

    // The block-structured chain rules agree with the dense products.
    traj.compute(z, true, false);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const auto random_matrix = [&](int rows, int cols) {
        return Eigen::MatrixXd(Eigen::MatrixXd::NullaryExpr(rows, cols, [&]() { return u(rng); }));
    };
    for (int i = 0; i < N; i++) {
        const Eigen::MatrixXd dq = random_matrix(4, Nact), dv = random_matrix(4, Nact),
                              da = random_matrix(4, Nact);
        Eigen::MatrixXd out(4, n), out_q(4, n), scratch;
        traj.chain_rule(i, dq, &dv, &da, out);
        traj.chain_rule(i, dq, nullptr, nullptr, out_q);
        const Eigen::MatrixXd dense =
            dq * traj.pq_pz(i) + dv * traj.pq_d_pz(i) + da * traj.pq_dd_pz(i);
        BOOST_CHECK_SMALL((out - dense).cwiseAbs().maxCoeff(), 1e-12 * (1 + dense.norm()));
        BOOST_CHECK_SMALL((out_q - dq * traj.pq_pz(i)).cwiseAbs().maxCoeff(),
                          1e-12 * (1 + dense.norm()));
        // One row added into a matrix that already holds values: only that row changes, by the
        // row's product.
        Eigen::MatrixXd rows = random_matrix(3, n);
        const Eigen::MatrixXd before = rows;
        const Eigen::VectorXd g = dq.row(1).transpose();
        traj.chain_rule_add_row(i, g, rows, 2);
        BOOST_CHECK_EQUAL((rows.topRows(2) - before.topRows(2)).cwiseAbs().maxCoeff(), 0.0);
        BOOST_CHECK_SMALL(
            (rows.row(2) - before.row(2) - g.transpose() * traj.pq_pz(i)).cwiseAbs().maxCoeff(),
            1e-12 * (1 + dense.norm()));
        Eigen::MatrixXd P(3 * Nact, n);
        P << traj.pq_pz(i), traj.pq_d_pz(i), traj.pq_dd_pz(i);
        const Eigen::MatrixXd Ax = random_matrix(3 * Nact, 3 * Nact),
                              Aq = random_matrix(Nact, Nact);
        const Eigen::MatrixXd Hx = Ax + Ax.transpose(), Hq = Aq + Aq.transpose();  // symmetric
        Eigen::MatrixXd Hz(n, n), Hz_q(n, n);
        traj.hessian_chain_rule(i, Hx, Hz, scratch);
        traj.hessian_chain_rule(i, Hq, Hz_q, scratch);
        const Eigen::MatrixXd dense_h = P.transpose() * Hx * P;
        const Eigen::MatrixXd dense_hq = traj.pq_pz(i).transpose() * Hq * traj.pq_pz(i);
        BOOST_CHECK_SMALL((Hz - dense_h).cwiseAbs().maxCoeff(), 1e-12 * (1 + dense_h.norm()));
        BOOST_CHECK_SMALL((Hz_q - dense_hq).cwiseAbs().maxCoeff(), 1e-12 * (1 + dense_hq.norm()));
        // Added into a matrix that holds values: the product joins them, and entries outside
        // the instance's dependencies are not touched at all.
        std::vector<bool> depends(n, false);
        for (int j = 0; j < Nact; j++) {
            for (int c : traj.instance_dependencies(i, j)) {
                depends[c] = true;
            }
        }
        Eigen::MatrixXd added = random_matrix(n, n);
        const Eigen::MatrixXd held = added;
        traj.add_hessian_chain_rule(i, Hx, added, scratch);
        BOOST_CHECK_SMALL((added - held - dense_h).cwiseAbs().maxCoeff(),
                          1e-12 * (1 + dense_h.norm() + held.norm()));
        for (int b = 0; b < n; b++) {
            for (int a = 0; a < n; a++) {
                if (!depends[a] || !depends[b]) {
                    BOOST_CHECK_EQUAL(added(a, b), held(a, b));
                }
            }
        }
    }

    // Consistency in time, and single-time evaluation against the grid.
    Eigen::VectorXd qt, q_dt, q_ddt, qp, q_dp, q_ddp, qm, q_dm, q_ddm;
    const double h = 1e-5;
    for (int i = 0; i < N; i++) {
        const double t = traj.tspan(i);
        // A time repeated where two TrajectoryGroup members meet belongs to both: skip it.
        if ((i > 0 && traj.tspan(i - 1) == t) || (i + 1 < N && traj.tspan(i + 1) == t)) {
            continue;
        }
        traj.compute(z, t, qt, q_dt, q_ddt);
        const double scale = 1.0 + q(i).cwiseAbs().maxCoeff() + q_d(i).cwiseAbs().maxCoeff() +
                             q_dd(i).cwiseAbs().maxCoeff();
        BOOST_CHECK_SMALL((qt - q(i)).cwiseAbs().maxCoeff() / scale, 1e-12);
        BOOST_CHECK_SMALL((q_dt - q_d(i)).cwiseAbs().maxCoeff() / scale, 1e-12);
        BOOST_CHECK_SMALL((q_ddt - q_dd(i)).cwiseAbs().maxCoeff() / scale, 1e-12);
        traj.compute(z, t + h, qp, q_dp, q_ddp);
        traj.compute(z, t - h, qm, q_dm, q_ddm);
        const Eigen::VectorXd q_d_fd = (qp - qm) / (2 * h);
        const Eigen::VectorXd q_dd_fd = (q_dp - q_dm) / (2 * h);
        BOOST_CHECK_SMALL(relative_max_error(q_d_fd, q_d(i)), 1e-6);
        BOOST_CHECK_SMALL(relative_max_error(q_dd_fd, q_dd(i)), 1e-6);
    }
}

}  // namespace test
}  // namespace RAPTOR
