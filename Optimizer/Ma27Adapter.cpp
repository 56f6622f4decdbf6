// The MA27 calling convention (ma27id, ma27ad, ma27bd, ma27cd) on KktSolver: a thin layer.
// What Ipopt's Ma27TSolverInterface (3.11) relies on, and how it is met:
//  - ma27ad: IKEEP (3n ints) is kept until the next analysis: KktSolver's structure lives
//    there. INFO(5), INFO(6) are the real and integer sizes Ipopt allocates (times its
//    ma27_la_init_factor / ma27_liw_init_factor) for A and IW; NSTEPS sizes a workspace.
//  - ma27bd: A(1..NZ) holds the values; A and IW are ours until the next factorization.
//    CNTL(1) is the pivot tolerance (Ipopt raises it when it wants more accuracy); IFLAG -3 /
//    -4 with the size needed in IERROR makes Ipopt reallocate IW / A and factorize again;
//    IFLAG -5 reports a singular matrix; INFO(15) is the number of negative eigenvalues;
//    MAXFRT sizes the real workspace of ma27cd.
//  - ma27cd: solves in place with A and IW.
// No exception may cross into Ipopt: one becomes IFLAG -1 (Ipopt stops with an error).
#include "Ma27Adapter.h"

#include <algorithm>
#include <atomic>
#include <climits>
#include <iostream>
#include <limits>
#include <mutex>

#include "KktSolver.h"

#ifdef RAPTOR_HAVE_HSL_LOADER
#include <HSLLoader.h>
#endif

namespace RAPTOR {

#ifdef RAPTOR_HAVE_HSL_LOADER

namespace {

static_assert(sizeof(ipfint) == sizeof(int), "Ipopt's Fortran integer must be int");

std::atomic<bool> registered{false};
std::mutex registration_mutex;

// Statistics only (benchmarks): atomics, so that concurrent solves never contend on a lock.
std::atomic<long> factorizations{0}, solves{0}, dense_size_sum{0}, deferred_sum{0};
std::atomic<int> dense_size_max{0};
std::atomic<long long> kiloflops{0};

void count_factorization(const KktSolver::Statistics& s) {
    factorizations++;
    dense_size_sum += s.dense_size;
    deferred_sum += s.deferred;
    kiloflops += static_cast<long long>(s.flops / 1000.0);
    int seen = dense_size_max.load();
    while (s.dense_size > seen && !dense_size_max.compare_exchange_weak(seen, s.dense_size)) {
    }
}

int clamp_to_int(long value) {
    return static_cast<int>(std::min<long>(value, INT_MAX));
}

extern "C" void raptor_ma27id(ipfint* icntl, double* cntl) {
    std::fill(icntl, icntl + 30, 0);
    std::fill(cntl, cntl + 5, 0.0);
    icntl[0] = 6;  // message units, as MA27 (unused: KktSolver prints nothing)
    icntl[1] = 6;
    cntl[0] = 0.1;  // pivot tolerance u (Ipopt sets its own ma27_pivtol)
    cntl[1] = 1.0;
    cntl[2] = 0.0;  // null pivot tolerance: only zero pivots are singular
}

extern "C" void raptor_ma27ad(ipfint* N, ipfint* NZ, const ipfint* IRN, const ipfint* ICN,
                              ipfint* IW, ipfint* LIW, ipfint* IKEEP, ipfint* IW1, ipfint* NSTEPS,
                              ipfint* IFLAG, ipfint*, double*, ipfint* INFO, double* OPS) {
    std::fill(INFO, INFO + 20, 0);
    *NSTEPS = 1;
    *OPS = 0.0;
    const int n = *N, nnz = *NZ;
    if (n < 1 || nnz < 0) {
        INFO[0] = -1;
        return;
    }
    if (static_cast<long>(*LIW) < n + 1 + 2L * nnz) {
        INFO[0] = -3;
        INFO[1] = clamp_to_int(n + 1 + 2L * nnz);
        return;
    }
    try {
        const KktSolver::Statistics s =
            KktSolver::analyse_structure(n, nnz, IRN, ICN, 1, IKEEP, IW, IW1);
        const int dense = KktSolver::suggested_dense_size(s);
        INFO[0] = s.ignored_entries > 0 ? 1 : 0;  // MA27: out-of-range entries ignored
        INFO[1] = s.ignored_entries;
        INFO[4] = clamp_to_int(KktSolver::required_real(n, nnz, dense));
        INFO[5] = clamp_to_int(KktSolver::required_integer(n, s.off_diagonal, dense));
        *OPS = static_cast<double>(s.dense) * s.dense * s.dense / 3.0;
    } catch (const std::exception& e) {
        std::cerr << "RAPTOR KktSolver (analysis): " << e.what() << "\n";
        INFO[0] = -1;
    }
    *IFLAG = INFO[0];
}

extern "C" void raptor_ma27bd(ipfint* N, ipfint* NZ, const ipfint* IRN, const ipfint* ICN,
                              double* A, ipfint* LA, ipfint* IW, ipfint* LIW, ipfint* IKEEP,
                              ipfint*, ipfint* MAXFRT, ipfint*, ipfint*, double* CNTL,
                              ipfint* INFO) {
    std::fill(INFO, INFO + 20, 0);
    const KktSolver::Memory memory{IKEEP, A, static_cast<long>(*LA), IW, static_cast<long>(*LIW)};
    try {
        KktSolver::Statistics statistics;
        long needed_real = 0, needed_integer = 0;
        const KktSolver::Status status =
            KktSolver::factorize_in(*N, *NZ, IRN, ICN, 1, memory, CNTL[0], CNTL[2], &statistics,
                                    &needed_real, &needed_integer);
        *MAXFRT = std::max(1, statistics.dense_size);
        switch (status) {
            case KktSolver::Status::Success:
                INFO[14] = statistics.negative_eigenvalues;
                count_factorization(statistics);
                break;
            case KktSolver::Status::Singular:
                INFO[0] = -5;
                count_factorization(statistics);
                break;
            case KktSolver::Status::NeedMoreMemory:
                if (needed_integer > *LIW) {
                    INFO[0] = -3;
                    INFO[1] = clamp_to_int(needed_integer);
                } else {
                    INFO[0] = -4;
                    INFO[1] = clamp_to_int(needed_real);
                }
                break;
        }
    } catch (const std::exception& e) {
        std::cerr << "RAPTOR KktSolver (factorization): " << e.what() << "\n";
        INFO[0] = -1;
    }
}

extern "C" void raptor_ma27cd(ipfint* N, double* A, ipfint* LA, ipfint* IW, ipfint* LIW, double* W,
                              ipfint*, double* RHS, ipfint*, ipfint*, ipfint*, double*) {
    const KktSolver::Memory memory{nullptr, A, static_cast<long>(*LA), IW, static_cast<long>(*LIW)};
    try {
        solves++;
        KktSolver::solve_in(*N, memory, RHS, W);
    } catch (const std::exception& e) {
        // MA27CD has no error flag: a NaN solution makes Ipopt reject the step.
        std::cerr << "RAPTOR KktSolver (solve): " << e.what() << "\n";
        std::fill(RHS, RHS + *N, std::numeric_limits<double>::quiet_NaN());
    }
}

}  // namespace

bool register_kkt_solver_with_ipopt() {
    std::lock_guard<std::mutex> lock(registration_mutex);
    if (!registered) {
        LSL_setMA27(raptor_ma27ad, raptor_ma27bd, raptor_ma27cd, raptor_ma27id);
        registered = true;
    }
    return true;
}

bool kkt_solver_registered() {
    return registered;
}

KktSolverCounters kkt_solver_counters() {
    KktSolverCounters c;
    c.factorizations = factorizations;
    c.solves = solves;
    c.dense_size_sum = dense_size_sum;
    c.dense_size_max = dense_size_max;
    c.deferred_sum = deferred_sum;
    c.flops = 1000.0 * static_cast<double>(kiloflops.load());
    return c;
}

void reset_kkt_solver_counters() {
    factorizations = 0;
    solves = 0;
    dense_size_sum = 0;
    dense_size_max = 0;
    deferred_sum = 0;
    kiloflops = 0;
}

#else  // an Ipopt without the linear solver loader (HSLLoader.h): MUMPS only

bool register_kkt_solver_with_ipopt() {
    return false;
}

bool kkt_solver_registered() {
    return false;
}

KktSolverCounters kkt_solver_counters() {
    return {};
}

void reset_kkt_solver_counters() {}

#endif

}  // namespace RAPTOR
