#pragma once
// The project's own timing facility, after pbrt-v4's stats: named stages (steady-clock
// time and occurrences) and counters, each defined where it is measured as a static
// object that registers itself; a snapshot reads them all, and the difference of two
// snapshots is what happened in between. bench/ repeats work (warm-up runs, then N runs,
// interleaved between contenders) and summarises it (min, median, p95, max).
//
//   static Stage environment_stage("analysis.environment");
//   static Counter passes("analysis.environment_passes");
//   { Stage::Scope t(environment_stage); draw(); timing.environment_ms += t.stop(); }
//   passes.add();
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "visaccess/core/stopwatch.hpp"

namespace visaccess {

// Time spent in one named stage of the work, and how often it ran. Thread-safe.
class Stage {
public:
    explicit Stage(std::string name);
    Stage(const Stage&) = delete;
    Stage& operator=(const Stage&) = delete;

    const std::string& name() const { return name_; }
    void add(double ms);

    // Times one occurrence of the stage; stop() (or the destructor) books it once.
    class Scope {
    public:
        explicit Scope(Stage& stage) : stage_(&stage) {}
        Scope(const Scope&) = delete;
        Scope& operator=(const Scope&) = delete;
        ~Scope() { stop(); }
        // Books the time (once) and returns it, for the caller's own records.
        double stop();

    private:
        Stage* stage_;
        Stopwatch clock_;
        double booked_ms_ = 0;
    };

private:
    friend struct StatsSnapshot;
    std::string name_;
    std::atomic<std::int64_t> ns_{0};
    std::atomic<std::uint64_t> calls_{0};
};

// A named count of things done (queries, passes, cells emitted, triangles drawn, rays cast).
class Counter {
public:
    explicit Counter(std::string name);
    Counter(const Counter&) = delete;
    Counter& operator=(const Counter&) = delete;

    const std::string& name() const { return name_; }
    void add(std::uint64_t n = 1) { value_.fetch_add(n, std::memory_order_relaxed); }

private:
    friend struct StatsSnapshot;
    std::string name_;
    std::atomic<std::uint64_t> value_{0};
};

// Every registered stage and counter at one moment.
struct StatsSnapshot {
    std::map<std::string, double> stage_ms;
    std::map<std::string, std::uint64_t> stage_calls;
    std::map<std::string, std::uint64_t> counters;

    static StatsSnapshot now();
    // What happened between `before` and this snapshot.
    StatsSnapshot since(const StatsSnapshot& before) const;
    std::uint64_t counter(const std::string& name) const;  // 0 when not registered
    double ms(const std::string& stage) const;              // 0 when not registered
};

// Repeated timings of one piece of work, in milliseconds.
struct Summary {
    std::size_t runs = 0;
    double min = 0, median = 0, p95 = 0, max = 0;
};
// p95 by nearest rank (the smallest value with at least 95 % of the runs at or below it).
// Throws std::logic_error on no samples.
Summary summarize(std::vector<double> ms);

// One contender's runs: the time of each, and what the registered counters counted in
// its last run (the work is deterministic, so every run counts the same).
struct Measurement {
    std::vector<double> ms;
    StatsSnapshot last_run;
    Summary summary() const { return summarize(ms); }
};

struct RepeatPlan {
    int warmup = 1;   // runs of each contender before any is timed (caches, JIT, BVHs)
    int repeat = 15;  // timed runs of each
};

// Warm-up runs of each contender, then `repeat` rounds of one timed run of each in turn:
// interleaved, so that all of them see the same machine noise.
std::vector<Measurement> measure_interleaved(const RepeatPlan& plan, const std::vector<std::function<void()>>& work);
Measurement measure(const RepeatPlan& plan, const std::function<void()>& work);

}  // namespace visaccess
