#include "IpoptClock.h"

#include <sys/resource.h>

#include <IpUtils.hpp>
#include <atomic>
#include <chrono>

namespace RAPTOR {

namespace {

std::atomic<IpoptClock> chosen_clock{IpoptClock::Wall};

double wall_seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

/// Ipopt's own definitions: the process's user (or system) time from getrusage.
double process_seconds(bool user) {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const timeval& t = user ? usage.ru_utime : usage.ru_stime;
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
}

}  // namespace

void set_ipopt_clock(IpoptClock clock) {
    chosen_clock.store(clock);
}

IpoptClock ipopt_clock() {
    return chosen_clock.load();
}

}  // namespace RAPTOR

// Ipopt's timer functions (IpUtils.hpp), defined here so that libipopt's calls reach them.
namespace Ipopt {

Number CpuTime() {
    if (RAPTOR::chosen_clock.load(std::memory_order_relaxed) == RAPTOR::IpoptClock::Wall) {
        return RAPTOR::wall_seconds();
    }
    return RAPTOR::process_seconds(true);
}

Number SysTime() {
    if (RAPTOR::chosen_clock.load(std::memory_order_relaxed) == RAPTOR::IpoptClock::Wall) {
        return 0.0;
    }
    return RAPTOR::process_seconds(false);
}

}  // namespace Ipopt
