// RAPTOR's KKT solver alone: solution residual and inertia (against an eigen-decomposition)
// on random KKT matrices shaped like Ipopt's for RAPTOR's problems, on generic sparse
// symmetric indefinite matrices, on dense ones (nothing to eliminate), on singular ones; the
// pivot tolerance; the memory protocol the MA27 adapter relies on.
#include "KktSolver.h"

#include <Eigen/Dense>
#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <limits>
#include <numeric>
#include <random>

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_KktSolver)

using namespace RAPTOR;

namespace {

/// A symmetric matrix as triplets, kept dense too for the reference.
struct Triplets {
    int n = 0;
    std::vector<int> rows, cols;
    std::vector<double> values;
    Eigen::MatrixXd dense;

    explicit Triplets(int n_in) : n(n_in), dense(Eigen::MatrixXd::Zero(n_in, n_in)) {}
    void add(int i, int j, double v, bool upper = false) {
        if (upper && i > j) {
            std::swap(i, j);
        }
        rows.push_back(i);
        cols.push_back(j);
        values.push_back(v);
        dense(i, j) += v;
        if (i != j) {
            dense(j, i) += v;
        }
    }
};

/// An Ipopt-shaped KKT matrix: variables x (W + Sigma_x dense), slacks s (Sigma_s), equality
/// rows c (-delta_c), inequality rows d (J_d x - s, -delta_d). sigma_exponent spreads the
/// slack weights over 10^-e .. 10^e, as near convergence.
Triplets kkt_matrix(int nx, int mc, int md, double sigma_exponent, double delta_c, double delta_d,
                    std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Triplets K(nx + md + mc + md);
    for (int i = 0; i < nx; i++) {
        for (int j = 0; j <= i; j++) {
            K.add(i, j, u(rng) + (i == j ? 1.0 : 0.0), true);
        }
        K.add(i, i, 0.1);  // Sigma_x + delta_x: a second entry on the diagonal (summed)
    }
    for (int k = 0; k < md; k++) {
        K.add(nx + k, nx + k, std::pow(10.0, sigma_exponent * u(rng)));
    }
    for (int k = 0; k < mc; k++) {
        const int row = nx + md + k;
        K.add(row, row, -delta_c);
        K.add(row, k % nx, 1.0 + u(rng));  // every row touches a variable
        for (int j = 0; j < nx; j++) {
            if (u(rng) > 0.0) {
                K.add(row, j, u(rng));
            }
        }
    }
    for (int k = 0; k < md; k++) {
        const int row = nx + md + mc + k;
        K.add(row, nx + k, -1.0);
        K.add(row, row, -delta_d);
        K.add(row, k % nx, 50.0 + 50.0 * u(rng));
        for (int j = 0; j < nx; j++) {
            if (u(rng) > -0.4) {
                K.add(row, j, 100.0 * u(rng));  // t^7 coefficient columns are large
            }
        }
    }
    return K;
}

/// The reference inertia. KKT matrices near convergence have condition numbers near 1e20, where
/// the eigenvalues of K itself have no reliable sign; a symmetric (Ruiz) scaling D K D has the
/// same inertia (Sylvester) and eigenvalues far from zero, so the count comes from it.
int negative_eigenvalues(const Eigen::MatrixXd& K) {
    Eigen::MatrixXd A = K;
    for (int iteration = 0; iteration < 20; iteration++) {
        Eigen::VectorXd scale = A.cwiseAbs().rowwise().maxCoeff();
        for (Eigen::Index i = 0; i < scale.size(); i++) {
            scale(i) = scale(i) > 0.0 ? 1.0 / std::sqrt(scale(i)) : 1.0;
        }
        A = scale.asDiagonal() * A * scale.asDiagonal();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(A);
    BOOST_TEST(eig.eigenvalues().cwiseAbs().minCoeff() > 1e-14, "reference too close to singular");
    return static_cast<int>((eig.eigenvalues().array() < 0.0).count());
}

/// Factorizes, checks the inertia and the residual of two solves; returns the statistics.
KktSolver::Statistics check_solves(const Triplets& K, double pivot_tolerance, unsigned seed,
                                   int index_base = 0) {
    KktSolver solver;
    std::vector<int> rows = K.rows, cols = K.cols;
    for (size_t e = 0; e < rows.size(); e++) {
        rows[e] += index_base;
        cols[e] += index_base;
    }
    solver.analyse(K.n, rows, cols, index_base);
    BOOST_REQUIRE(solver.factorize(K.values.data(), pivot_tolerance) == KktSolver::Status::Success);
    BOOST_TEST(solver.negative_eigenvalues() == negative_eigenvalues(K.dense));
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 2; trial++) {
        Eigen::VectorXd b(K.n);
        for (int i = 0; i < K.n; i++) {
            b(i) = u(rng);
        }
        Eigen::VectorXd x = b;
        solver.solve(x.data());
        // Backward error, as Ipopt's iterative refinement measures it.
        const double residual =
            (K.dense * x - b).cwiseAbs().maxCoeff() /
            (K.dense.cwiseAbs().maxCoeff() * x.cwiseAbs().maxCoeff() + b.cwiseAbs().maxCoeff());
        BOOST_TEST(residual < 1e-13, "residual " << residual);
    }
    return solver.statistics();
}

/// factorize_in on M's values copied into `real` (keep from M's analysis, `integer` as the
/// last factorization left it, as Ipopt's arrays are between calls), its exact inertia
/// checked, then solve_in: returns the backward error of one solve, s the statistics.
double factorize_and_solve_in(const Triplets& M, std::vector<int>& keep, std::vector<double>& real,
                              std::vector<int>& integer, KktSolver::Statistics& s) {
    const int n = M.n, nnz = static_cast<int>(M.rows.size());
    std::copy(M.values.begin(), M.values.end(), real.begin());
    KktSolver::Memory memory{keep.data(), real.data(), static_cast<long>(real.size()),
                             integer.data(), static_cast<long>(integer.size())};
    long needed_real = 0, needed_integer = 0;
    BOOST_REQUIRE(
        (KktSolver::factorize_in(n, nnz, M.rows.data(), M.cols.data(), 0, memory, 1e-8, 0.0, &s,
                                 &needed_real, &needed_integer) == KktSolver::Status::Success));
    BOOST_TEST(s.negative_eigenvalues == negative_eigenvalues(M.dense));
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
    Eigen::VectorXd x = b;
    std::vector<double> work(n);
    KktSolver::solve_in(n, memory, x.data(), work.data());
    return (M.dense * x - b).cwiseAbs().maxCoeff() /
           (M.dense.cwiseAbs().maxCoeff() * x.cwiseAbs().maxCoeff() + 1.0);
}

/// factorize_and_solve_in after an analysis of M, into arrays of their own filled with garbage
/// (NaN, -7), as Ipopt's are.
double factorize_in_fresh_arrays(const Triplets& M, KktSolver::Statistics& s) {
    const int n = M.n, nnz = static_cast<int>(M.rows.size());
    std::vector<int> keep(3 * n), scratch(n + 1 + 2 * nnz), marks(2 * n);
    const KktSolver::Statistics structure = KktSolver::analyse_structure(
        n, nnz, M.rows.data(), M.cols.data(), 0, keep.data(), scratch.data(), marks.data());
    std::vector<double> real(KktSolver::required_real(n, nnz, n),
                             std::numeric_limits<double>::quiet_NaN());
    std::vector<int> integer(KktSolver::required_integer(n, structure.off_diagonal, n), -7);
    return factorize_and_solve_in(M, keep, real, integer, s);
}

}  // namespace

BOOST_AUTO_TEST_CASE(kkt_matrices_of_raptors_shape) {
    std::mt19937 rng(1);
    int two_by_two = 0, deferred = 0;
    for (int trial = 0; trial < 24; trial++) {
        const int nx = 5 + trial % 9, mc = trial % 4, md = 20 + 3 * trial;
        const double spread = trial % 3 == 0 ? 12.0 : 4.0;
        const double delta_c = trial % 5 == 0 ? 1e-8 : 0.0;
        const double delta_d = trial % 2 == 0 ? 1e-8 : 0.0;
        const Triplets K = kkt_matrix(nx, mc, md, spread, delta_c, delta_d, rng);
        const KktSolver::Statistics s = check_solves(K, 1e-8, trial, trial % 2);
        // The structure is found: slacks are leaves, the rows independent (or leaves, when a
        // row touches one variable only), the variables dense.
        BOOST_TEST(s.leaves >= md);
        BOOST_TEST(s.leaves + s.independent == 2 * md + mc);
        BOOST_TEST(s.dense == nx);
        two_by_two += s.two_by_two_pivots;
        deferred += s.deferred;
    }
    // The spread weights exercise the 2x2 pivots (tiny slack weights) and the deferrals
    // (equality rows with zero pivots, rows near their bounds).
    BOOST_TEST(two_by_two > 0);
    BOOST_TEST(deferred > 0);
}

BOOST_AUTO_TEST_CASE(repeated_triplets_give_the_same_factorization) {
    // A row's dense neighbours are read in place, one triplet each, and the diagonal from a list
    // of at most 2n diagonal triplets (KktSolver.cpp, the adjacency). The same KKT matrices
    // with entries split into several triplets (a row's entry of a variable in two, every
    // diagonal in three: more than 2n of them), in random order, must solve as well, with the
    // same inertia.
    std::mt19937 rng(12);
    std::uniform_real_distribution<double> part(0.2, 0.8);
    for (int trial = 0; trial < 8; trial++) {
        const Triplets K = kkt_matrix(6 + trial, trial % 3, 30 + 5 * trial, 4.0, 0.0, 1e-8, rng);
        Triplets split(K.n);
        for (size_t e = 0; e < K.rows.size(); e++) {
            const int i = K.rows[e], j = K.cols[e];
            const double v = K.values[e], f = part(rng);
            if (i == j) {
                split.add(i, j, f * v);
                split.add(i, j, 0.5 * (1.0 - f) * v);
                split.add(i, j, 0.5 * (1.0 - f) * v);
            } else if (e % 5 == 0) {
                split.add(i, j, f * v);
                split.add(j, i, (1.0 - f) * v);  // the other triangle: still one entry
            } else {
                split.add(i, j, v);
            }
        }
        // In random order, too: the adjacency orders a row's dense neighbours itself.
        std::vector<int> order(split.rows.size());
        std::iota(order.begin(), order.end(), 0);
        std::shuffle(order.begin(), order.end(), rng);
        Triplets shuffled = split;
        for (size_t e = 0; e < order.size(); e++) {
            shuffled.rows[e] = split.rows[order[e]];
            shuffled.cols[e] = split.cols[order[e]];
            shuffled.values[e] = split.values[order[e]];
        }
        split = shuffled;
        BOOST_TEST((split.dense - K.dense).cwiseAbs().maxCoeff() < 1e-12 * K.dense.norm());
        const KktSolver::Statistics one = check_solves(K, 1e-8, 200 + trial);
        const KktSolver::Statistics several = check_solves(split, 1e-8, 200 + trial);
        BOOST_TEST(several.dense == one.dense);
        BOOST_TEST(several.negative_eigenvalues == one.negative_eigenvalues);
    }
}

BOOST_AUTO_TEST_CASE(rows_of_one_instant_are_summed_as_kronecker_products) {
    // Trajectory rows: x holds `joints` runs of `points` control points; a row at instant i
    // touches the `width` control points active there on a prefix of the joints (a sphere on
    // link m), with values g_r b_c (b the instant's basis). Rows of one instant are summed as
    // G (x) b b^T (KroneckerGroup); a row off that form by 1e-9 and a row on one joint are added
    // alone, and rows of instants taken in turn start new groups. The factorization must solve
    // as accurately as adding every row alone.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 12; trial++) {
        const int joints = 3 + trial % 5, points = 9 + trial % 3, width = 2 + trial % 5;
        const int nx = joints * points, instants = 6 + trial;
        struct Row {
            std::vector<int> columns;
            std::vector<double> values;
        };
        std::vector<Row> rows;
        int expected = 0;
        auto add_instant_rows = [&](int first, const std::vector<double>& b, int count,
                                    bool perturb) {
            for (int k = 0; k < count; k++) {
                // Mostly a prefix of the joints (a sphere on link m); every third row a subset
                // (a gradient without some joints), so that the group gains runs in between.
                const int m = 1 + static_cast<int>(std::floor((0.5 + 0.5 * u(rng)) * joints));
                const bool subset = k % 3 == 2;
                Row row;
                int runs = 0;
                std::vector<bool> on(joints, false);
                for (int r = 0; r < joints; r++) {
                    on[r] = subset ? u(rng) > -0.3 : r < m;
                }
                on[subset ? joints - 1 : 0] = true;
                for (int r = 0; r < joints; r++) {
                    if (!on[r]) {
                        continue;
                    }
                    runs++;
                    const double g = u(rng);
                    for (int c = 0; c < width; c++) {
                        row.columns.push_back(r * points + first + c);
                        row.values.push_back(g * b[c]);
                    }
                }
                const bool off = perturb && k == count / 2;
                if (off) {
                    row.values[1] *= 1.0 + 1e-9;
                }
                expected += !off && runs >= 2;
                rows.push_back(row);
            }
        };
        for (int i = 0; i < instants; i++) {
            const int first = i * (points - width) / (instants - 1);
            std::vector<double> b(width);
            for (double& v : b) {
                v = 0.1 + 0.9 * (0.5 + 0.5 * u(rng));
            }
            add_instant_rows(first, b, 4 + i % 7, i % 3 == 1);
            if (i % 4 == 3) {
                // The next instant's rows, then this one's again: three groups.
                std::vector<double> other(width);
                for (double& v : other) {
                    v = 0.1 + 0.9 * (0.5 + 0.5 * u(rng));
                }
                add_instant_rows(std::min(first + 1, points - width), other, 3, false);
                add_instant_rows(first, b, 3, false);
            }
        }
        const int md = static_cast<int>(rows.size());
        Triplets K(nx + 2 * md);
        for (int i = 0; i < nx; i++) {
            for (int j = 0; j <= i; j++) {
                K.add(i, j, 0.1 * u(rng) + (i == j ? 2.0 : 0.0), true);
            }
        }
        for (int k = 0; k < md; k++) {
            K.add(nx + k, nx + k, std::pow(10.0, 4.0 * u(rng)));  // the slack's weight
            const int row = nx + md + k;
            K.add(row, nx + k, -1.0);
            K.add(row, row, trial % 2 == 0 ? -1e-8 : 0.0);
            for (size_t e = 0; e < rows[k].columns.size(); e++) {
                K.add(row, rows[k].columns[e], rows[k].values[e], trial % 3 == 0);
            }
        }
        const KktSolver::Statistics s = check_solves(K, 1e-8, 100 + trial);
        BOOST_TEST_MESSAGE("trial " << trial << ": " << s.kronecker_rows << " of " << md
                                    << " rows as Kronecker products (" << expected
                                    << " of that form), " << s.deferred << " deferred");
        BOOST_TEST(s.kronecker_rows <= expected);
        BOOST_TEST(s.kronecker_rows + s.deferred >= expected);
        BOOST_TEST(s.kronecker_rows > 0);
    }
}

BOOST_AUTO_TEST_CASE(generic_sparse_symmetric_indefinite_matrices) {
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 20; trial++) {
        const int n = 10 + 7 * trial;
        Triplets K(n);
        const double density = 3.0 / n;
        for (int i = 0; i < n; i++) {
            K.add(i, i, 2.0 * u(rng));
            for (int j = 0; j < i; j++) {
                if (0.5 * (u(rng) + 1.0) < density) {
                    K.add(i, j, u(rng), trial % 2 == 1);
                }
            }
        }
        if (trial % 3 == 0) {  // repeated entries are summed
            K.add(n - 1, 0, 0.25);
            K.add(n - 1, 0, 0.25);
        }
        check_solves(K, trial % 4 == 0 ? 0.1 : 1e-8, 100 + trial);
    }
}

BOOST_AUTO_TEST_CASE(dense_matrices_where_nothing_can_be_eliminated_early) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int n : {1, 2, 3, 17, 60}) {
        Triplets K(n);
        for (int i = 0; i < n; i++) {
            for (int j = 0; j <= i; j++) {
                K.add(i, j, u(rng));
            }
        }
        const KktSolver::Statistics s = check_solves(K, 1e-8, n);
        BOOST_TEST(s.dense + s.independent + s.leaves == n);
        if (n >= 3) {
            BOOST_TEST(s.dense_size >= n - 1);  // one unknown at most goes before the dense block
        }
    }
    // A zero diagonal everywhere (a pure saddle point): every pivot is deferred.
    Triplets K(4);
    K.add(1, 0, 1.0);
    K.add(3, 2, 2.0);
    K.add(2, 1, 0.5);
    K.add(3, 0, -1.0);
    check_solves(K, 1e-8, 5);
}

BOOST_AUTO_TEST_CASE(singular_matrices_are_reported) {
    auto status_of = [](const Triplets& K) {
        KktSolver solver;
        solver.analyse(K.n, K.rows, K.cols);
        return solver.factorize(K.values.data());
    };
    {  // [[1, 1], [1, 1]]: the Schur complement is exactly zero
        Triplets K(2);
        K.add(0, 0, 1.0);
        K.add(1, 0, 1.0);
        K.add(1, 1, 1.0);
        BOOST_TEST((status_of(K) == KktSolver::Status::Singular));
    }
    {  // a KKT matrix with an equality row that is all zero (delta_c = 0)
        std::mt19937 rng(4);
        Triplets K = kkt_matrix(6, 2, 10, 3.0, 0.0, 0.0, rng);
        Triplets Z(K.n + 1);
        for (size_t e = 0; e < K.rows.size(); e++) {
            Z.add(K.rows[e], K.cols[e], K.values[e]);
        }
        Z.add(K.n, K.n, 0.0);
        BOOST_TEST((status_of(Z) == KktSolver::Status::Singular));
    }
    {  // two identical equality rows (rank-deficient J_c), in exact arithmetic
        Triplets K(5);
        for (int i = 0; i < 3; i++) {
            K.add(i, i, 1.0);
        }
        for (int row : {3, 4}) {
            K.add(row, row, 0.0);
            K.add(row, 0, 1.0);
            K.add(row, 2, 2.0);
        }
        BOOST_TEST((status_of(K) == KktSolver::Status::Singular));
        // The perturbation Ipopt then applies (-delta_c on those rows) makes it regular.
        K.add(3, 3, -1e-8);
        K.add(4, 4, -1e-8);
        BOOST_TEST((status_of(K) == KktSolver::Status::Success));
    }
}

BOOST_AUTO_TEST_CASE(the_pivot_tolerance_decides_between_1x1_and_2x2_pivots) {
    // Three coupled variables (0, 1, 2), a slack (3) of weight 1e-6 and its row (4): the slack
    // is a 1x1 pivot at u = 1e-8, paired with its row at u = 1e-4 (Ipopt raises u when it asks
    // for more accuracy). The 1x1 pivot grows the factors by 1e6, which the solution's
    // backward error shows (Ipopt's iterative refinement removes it); the 2x2 pivot does not.
    Triplets K(5);
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j <= i; j++) {
            K.add(i, j, i == j ? 4.0 : 1.0);
        }
    }
    K.add(3, 3, 1e-6);
    K.add(4, 3, -1.0);
    K.add(4, 0, 3.0);
    K.add(4, 4, 0.0);
    KktSolver solver;
    solver.analyse(K.n, K.rows, K.cols);
    BOOST_TEST(solver.statistics().leaves == 1);
    for (double u : {1e-8, 1e-4}) {
        BOOST_REQUIRE((solver.factorize(K.values.data(), u) == KktSolver::Status::Success));
        BOOST_TEST(solver.negative_eigenvalues() == negative_eigenvalues(K.dense));
        BOOST_TEST(solver.statistics().two_by_two_pivots == (u > 1e-6 ? 1 : 0));
        const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(5, 1.0, 2.0);
        Eigen::VectorXd x = b;
        solver.solve(x.data());
        const double residual = (K.dense * x - b).cwiseAbs().maxCoeff();
        BOOST_TEST_MESSAGE("u = " << u << ": residual " << residual);
        BOOST_TEST(residual < (u > 1e-6 ? 1e-14 : 1e-8));
    }
}

BOOST_AUTO_TEST_CASE(memory_protocol_of_the_adapter) {
    // factorize_in on arrays too small for the dense block asks for the sizes it needs and
    // allocates nothing itself; with those sizes it succeeds.
    std::mt19937 rng(5);
    const Triplets K = kkt_matrix(8, 3, 30, 10.0, 0.0, 0.0, rng);
    const int n = K.n, nnz = static_cast<int>(K.rows.size());
    std::vector<int> keep(3 * n), scratch(n + 1 + 2 * nnz), marks(2 * n);
    const KktSolver::Statistics structure = KktSolver::analyse_structure(
        n, nnz, K.rows.data(), K.cols.data(), 0, keep.data(), scratch.data(), marks.data());
    std::vector<double> real(KktSolver::required_real(n, nnz, structure.dense));
    std::vector<int> integer(KktSolver::required_integer(n, structure.off_diagonal, 0));
    std::copy(K.values.begin(), K.values.end(), real.begin());
    long needed_real = 0, needed_integer = 0;
    KktSolver::Statistics s;
    KktSolver::Memory memory{keep.data(), real.data(), static_cast<long>(real.size()),
                             integer.data(), static_cast<long>(integer.size())};
    BOOST_TEST((KktSolver::factorize_in(n, nnz, K.rows.data(), K.cols.data(), 0, memory, 1e-8, 0.0,
                                        &s, &needed_real,
                                        &needed_integer) == KktSolver::Status::NeedMoreMemory));
    BOOST_TEST(needed_integer > static_cast<long>(integer.size()));
    real.resize(needed_real);
    integer.resize(needed_integer);
    std::copy(K.values.begin(), K.values.end(), real.begin());
    memory = {keep.data(), real.data(), static_cast<long>(real.size()), integer.data(),
              static_cast<long>(integer.size())};
    BOOST_TEST(
        (KktSolver::factorize_in(n, nnz, K.rows.data(), K.cols.data(), 0, memory, 1e-8, 0.0, &s,
                                 &needed_real, &needed_integer) == KktSolver::Status::Success));
    BOOST_TEST(s.negative_eigenvalues == negative_eigenvalues(K.dense));
    Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0), x = b;
    std::vector<double> work(n);
    memory.keep = nullptr;  // the solve does not need it (MA27's solve is not given it)
    KktSolver::solve_in(n, memory, x.data(), work.data());
    BOOST_TEST((K.dense * x - b).norm() < 1e-9 * (1.0 + x.norm()));
    // A solve without a factorization is an error, not garbage.
    std::vector<int> empty(integer.size(), 0);
    memory.integer = empty.data();
    BOOST_CHECK_THROW(KktSolver::solve_in(n, memory, x.data(), work.data()), std::exception);
}

BOOST_AUTO_TEST_CASE(the_adjacency_is_kept_for_the_factorizations_of_one_analysis) {
    // factorize_in keeps the adjacency it builds from the triplets in the integer array and
    // reuses it while the array and the analysis stay the same (Ipopt's IW between
    // factorizations). New values on the same structure must factorize as from scratch; a new
    // analysis into the same arrays, with the same n and nnz but another pattern (a symmetric
    // permutation), must not reuse the old adjacency.
    std::mt19937 rng(11);
    const Triplets K = kkt_matrix(8, 2, 40, 6.0, 1e-8, 1e-8, rng);
    const int n = K.n, nnz = static_cast<int>(K.rows.size());
    std::vector<int> keep(3 * n), scratch(n + 1 + 2 * nnz), marks(2 * n);
    const auto analyse = [&](const Triplets& M) {
        return KktSolver::analyse_structure(n, nnz, M.rows.data(), M.cols.data(), 0, keep.data(),
                                            scratch.data(), marks.data());
    };
    const KktSolver::Statistics structure = analyse(K);
    // The arrays hold garbage, as Ipopt's do: factorize_in must not read what it did not write.
    std::vector<double> real(KktSolver::required_real(n, nnz, n),
                             std::numeric_limits<double>::quiet_NaN());
    std::vector<int> integer(KktSolver::required_integer(n, structure.off_diagonal, n), -7);
    const auto factorize_and_solve = [&](const Triplets& M) {
        KktSolver::Statistics s;
        return factorize_and_solve_in(M, keep, real, integer, s);
    };
    BOOST_TEST(factorize_and_solve(K) < 1e-13);
    // Same structure, other values (as at Ipopt's next iteration): the kept adjacency serves.
    Triplets K2 = K;
    std::uniform_real_distribution<double> u(0.5, 1.5);
    K2.dense.setZero();
    for (int e = 0; e < nnz; e++) {
        K2.values[e] *= u(rng);
        K2.dense(K2.rows[e], K2.cols[e]) += K2.values[e];
        if (K2.rows[e] != K2.cols[e]) {
            K2.dense(K2.cols[e], K2.rows[e]) += K2.values[e];
        }
    }
    BOOST_TEST(factorize_and_solve(K2) < 1e-13);
    // A permuted matrix: same n and nnz, another pattern, analysed into the same arrays.
    std::vector<int> permutation(n);
    std::iota(permutation.begin(), permutation.end(), 0);
    std::shuffle(permutation.begin(), permutation.end(), rng);
    Triplets P(n);
    for (int e = 0; e < nnz; e++) {
        P.add(permutation[K.rows[e]], permutation[K.cols[e]], K.values[e]);
    }
    analyse(P);
    BOOST_TEST(factorize_and_solve(P) < 1e-13);
    // Equality rows without regularization: zero pivots, deferred to the dense block (the
    // general gather, whose scratch must start at zero whatever the array held).
    // One triplet per entry (kkt_matrix may repeat a row's entry), so that the rows' columns
    // are read in place and only the deferred ones gathered.
    const Triplets repeated = kkt_matrix(8, 3, 37, 6.0, 0.0, 1e-8, rng);
    Triplets Q(repeated.n);
    for (int j = 0; j < Q.n; j++) {
        for (int i = j; i < Q.n; i++) {
            if (repeated.dense(i, j) != 0.0) {
                Q.add(i, j, repeated.dense(i, j));
            }
        }
    }
    KktSolver::Statistics q_stats;
    BOOST_TEST(factorize_in_fresh_arrays(Q, q_stats) < 1e-13);
    BOOST_TEST(q_stats.deferred > 0);
}

BOOST_AUTO_TEST_SUITE_END()
