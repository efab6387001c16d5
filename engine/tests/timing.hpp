#pragma once
// Timing for tests that print (never assert) how long a piece of the world model takes.
#include <sys/resource.h>

#include <chrono>
#include <cmath>

namespace visaccess::test {

// Wall time, and the process's user and system CPU time and minor page faults over a call:
// in a virtual machine whose page faults are dear, user time is the closer figure for the
// code itself (the system share is mostly first touches of freshly allocated memory).
struct Timing {
    double wall_ms = 0, user_ms = 0, sys_ms = 0;
    long faults = 0;
};

template <typename F>
Timing timed(F&& f) {
    rusage r0{}, r1{};
    getrusage(RUSAGE_SELF, &r0);
    const auto t0 = std::chrono::steady_clock::now();
    f();
    const auto t1 = std::chrono::steady_clock::now();
    getrusage(RUSAGE_SELF, &r1);
    const auto ms = [](const timeval& a, const timeval& b) {
        return 1e3 * static_cast<double>(b.tv_sec - a.tv_sec) + 1e-3 * static_cast<double>(b.tv_usec - a.tv_usec);
    };
    return {std::chrono::duration<double, std::milli>(t1 - t0).count(), ms(r0.ru_utime, r1.ru_utime),
            ms(r0.ru_stime, r1.ru_stime), r1.ru_minflt - r0.ru_minflt};
}

// The run with the least wall time of `runs`.
template <typename F>
Timing best_of(int runs, F&& f) {
    Timing best;
    best.wall_ms = INFINITY;
    for (int i = 0; i < runs; ++i) {
        const Timing t = timed(f);
        if (t.wall_ms < best.wall_ms) best = t;
    }
    return best;
}

}  // namespace visaccess::test
