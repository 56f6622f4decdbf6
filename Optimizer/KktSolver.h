#ifndef RAPTOR_KKT_SOLVER_H
#define RAPTOR_KKT_SOLVER_H

#include <vector>

namespace RAPTOR {

/// A direct solver for sparse symmetric indefinite systems K x = b shaped like the KKT systems
/// Ipopt builds for RAPTOR's problems: few variables, thousands of inequality rows, each row
/// touching many variables. It factorizes K = L D L^T in two levels:
///
///  1. Structure (analyse, once): an unknown with one neighbour (a slack: its only off-diagonal
///     entry is the -1 coupling it to its inequality row) is a *leaf*; among the rest, an
///     independent set is chosen greedily by ascending degree (inequality rows: no two share
///     an entry); everything else (the variables, usually) is *dense*.
///  2. Values (factorize, each time): leaves are eliminated with 1x1 pivots, then every
///     independent unknown with a 1x1 pivot (or a 2x2 pivot together with a leaf whose own
///     pivot is too small), each update landing in the dense block only; a pivot that fails the
///     threshold test |pivot| >= u * max|column| (MA27's test, u the pivot tolerance Ipopt
///     sets and raises) is deferred to the dense block. The dense block, the condensed system
///     W + Sigma_x + J_d^T D J_d with the equality rows and the deferred rows, is factorized by
///     LAPACK's Bunch-Kaufman LDL^T (dsytrf).
///
/// The inertia is exact (Sylvester): negative 1x1 pivots, 2x2 pivots by their determinant, and
/// the dense block's D. Singular means a zero pivot in the dense block (or one whose size is
/// at most null_pivot_tolerance), the MA27 convention Ipopt's inertia correction expects.
///
/// All state lives in the memory a caller provides (Memory): a structure array `keep` (3n
/// ints) written by analyse, and real and integer arrays that factorize fills and solve reads.
/// The integer array also keeps the adjacency built from the triplets for the factorizations
/// that follow with the same analysis (its header names the analysis by keep[2n]; the triplets
/// must stay those analysed, as MA27 requires); NeedMoreMemory clears it first. The adjacency
/// lists each unknown's dense neighbours first, by dense row, and the diagonal triplets apart:
/// when nothing is deferred (the dense block is the analysis' dense unknowns), a row's column
/// of the dense block is read in place (one triplet per neighbour; repeated triplets take the
/// general gather, which sums them).
/// That is how the MA27 adapter (Ma27Adapter.h) keeps it per Ipopt instance, in the arrays
/// Ipopt owns; KktSolver itself owns its arrays. Nothing is allocated by factorize or solve:
/// when the deferred pivots need a larger dense block than the arrays hold, factorize returns
/// NeedMoreMemory with the sizes required.
///
/// Triplets: (rows[e], cols[e]) with the given index base (1 for Fortran/MA27); either triangle;
/// repeated entries are summed; out-of-range entries are ignored (and counted).
class KktSolver {
  public:
    enum class Status { Success, Singular, NeedMoreMemory };

    /// What analyse and the last factorize found (for reports and benchmarks).
    struct Statistics {
        int n = 0, nnz = 0, off_diagonal = 0, ignored_entries = 0;
        int leaves = 0, independent = 0, dense = 0;  // roles from the structure
        int dense_size = 0;         // order of the dense block at the last factorization
        int deferred = 0;           // unknowns deferred to it there
        int two_by_two_pivots = 0;  // leaf + row pairs eliminated together there
        /// Rows whose updates were summed as Kronecker products there (g (x) b per row: a
        /// trajectory's rows at one instant; KktSolver.cpp, KroneckerGroup).
        int kronecker_rows = 0;
        int negative_eigenvalues = 0;
        double flops = 0.0;  // multiply-adds of the last factorization (approximate)
    };

    /// The caller's arrays. keep: 3n ints (analyse writes it, the others read it);
    /// real: at least required_real(...) doubles, integer: at least required_integer(...).
    struct Memory {
        int* keep = nullptr;
        double* real = nullptr;
        long real_size = 0;
        int* integer = nullptr;
        long integer_size = 0;
    };

    // ---- Owning interface (tests, users) ----

    /// Structure of K (n x n, nnz triplets, index base 0 or 1). Copies it.
    void analyse(int n, const std::vector<int>& rows, const std::vector<int>& cols,
                 int index_base = 0);
    /// values[e] belongs to triplet e. Grows its own arrays when the dense block needs it.
    Status factorize(const double* values, double pivot_tolerance = 1e-8,
                     double null_pivot_tolerance = 0.0);
    /// rhs (dim n) is overwritten with the solution; needs a successful factorize.
    void solve(double* rhs);
    int negative_eigenvalues() const { return statistics_.negative_eigenvalues; }
    const Statistics& statistics() const { return statistics_; }

    // ---- The algorithm on caller memory (the MA27 adapter) ----

    /// Roles into keep (3n ints). scratch: at least n + 1 + 2 nnz ints; marks: 2n ints.
    /// Returns the statistics of the structure; required sizes via required_real/integer.
    static Statistics analyse_structure(int n, int nnz, const int* rows, const int* cols,
                                        int index_base, int* keep, int* scratch, int* marks);
    /// Sizes for a dense block of order dense_size (off_diagonal: the count of off-diagonal
    /// triplets, as analyse_structure counts them: nnz - diagonal - ignored).
    static long required_real(int n, int nnz, int dense_size);
    static long required_integer(int n, int off_diagonal, int dense_size);
    /// The dense order analyse suggests sizing for: the dense unknowns plus room for deferred
    /// ones (the equality rows, whose pivot is zero, and rows near their bounds).
    static int suggested_dense_size(const Statistics& structure);

    /// memory.real[0..nnz) must hold the values (they are kept: solve reads them). On
    /// NeedMoreMemory, *needed_real / *needed_integer are the sizes to provide.
    static Status factorize_in(int n, int nnz, const int* rows, const int* cols, int index_base,
                               const Memory& memory, double pivot_tolerance,
                               double null_pivot_tolerance, Statistics* statistics,
                               long* needed_real, long* needed_integer);
    /// Solves in place with the factorization in memory.real and memory.integer (keep is not
    /// read: MA27's solve is not given it). work: at least the dense block's order doubles.
    static void solve_in(int n, const Memory& memory, double* rhs, double* work);

  private:
    int n_ = 0;
    std::vector<int> rows_, cols_;
    int index_base_ = 0;
    std::vector<int> keep_, integer_;
    std::vector<double> real_, work_;
    Statistics statistics_;
    bool factorized_ = false;
};

}  // namespace RAPTOR

#endif
