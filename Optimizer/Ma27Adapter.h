#ifndef RAPTOR_MA27_ADAPTER_H
#define RAPTOR_MA27_ADAPTER_H

namespace RAPTOR {

/// Puts RAPTOR's KktSolver behind Ipopt's MA27 calling convention: after this call,
/// `linear_solver ma27` in any Ipopt application of this process runs KktSolver (through
/// HSLLoader.h's LSL_setMA27; no HSL library is needed or loaded). Idempotent and thread-safe;
/// the registration is process-wide and stays (the functions are stateless: every solver
/// instance keeps its state in the arrays its own Ipopt interface owns, so concurrent solves
/// are independent). Returns false when this Ipopt has no loader to register with (then
/// only MUMPS is available).
bool register_kkt_solver_with_ipopt();

/// True when Ipopt's MA27 calls reach KktSolver (register_kkt_solver_with_ipopt succeeded).
bool kkt_solver_registered();

/// Process-wide totals over every factorization through the adapter since the start (or the
/// last reset), for benchmarks and reports: how many, the dense blocks' orders and the work.
struct KktSolverCounters {
    long factorizations = 0;
    long solves = 0;
    long dense_size_sum = 0;
    int dense_size_max = 0;
    long deferred_sum = 0;
    double flops = 0.0;
};
KktSolverCounters kkt_solver_counters();
void reset_kkt_solver_counters();

}  // namespace RAPTOR

#endif
