#pragma once
// The engine's one timer: steady-clock milliseconds since construction (or restart()).
#include <chrono>

namespace visaccess {

class Stopwatch {
public:
    using Clock = std::chrono::steady_clock;
    Stopwatch() : start_(Clock::now()) {}
    void restart() { start_ = Clock::now(); }
    double elapsed_ms() const { return std::chrono::duration<double, std::milli>(Clock::now() - start_).count(); }

private:
    Clock::time_point start_;
};

}  // namespace visaccess
