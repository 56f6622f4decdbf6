#ifndef RAPTOR_IPOPT_CLOCK_H
#define RAPTOR_IPOPT_CLOCK_H

namespace RAPTOR {

/// The clock behind Ipopt's timers. Ipopt 3.11 (Debian 12's) times every task it runs (each
/// evaluation, factorization, back-solve, line search, ...) with Ipopt::CpuTime() and
/// Ipopt::SysTime(), each a getrusage(RUSAGE_SELF) system call: about 350 calls per iteration
/// on the motion planner's problems, 1.3-1.7 us each on this project's virtual machine (8 % of a
/// solve's time in `perf`, more with two threads solving: the process's CPU time adds up every
/// thread's). RAPTOR's library defines both functions (libipopt calls them through its PLT, so
/// the definitions linked with RAPTOR take their place for every Ipopt solve of the process):
///
///  - Wall (the default): CpuTime() is a monotonic wall clock in seconds (a vDSO read, about
///    25 ns) and SysTime() is 0. Ipopt's max_cpu_time is then a limit on the solve's wall
///    time (Ipopt 3.11 has no max_wall_time; a planner's deadline is wall time, and with
///    several threads the process's CPU time runs faster than the wall clock), and the
///    "CPU secs" of Ipopt's statistics are wall seconds.
///  - Process: Ipopt's own definitions, getrusage(RUSAGE_SELF) user and system time.
///
/// Process-wide, like the KKT solver's registration; thread-safe to set and read.
enum class IpoptClock { Wall, Process };

void set_ipopt_clock(IpoptClock clock);
IpoptClock ipopt_clock();

}  // namespace RAPTOR

#endif
