#include "visaccess/core/timers.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>

namespace visaccess {
namespace {

// Stages and counters are statics of many translation units: the registry is built on
// first use, whatever their initialisation order.
struct Registry {
    std::mutex mutex;
    std::vector<Stage*> stages;
    std::vector<Counter*> counters;
};

Registry& registry() {
    static Registry r;
    return r;
}

}  // namespace

Stage::Stage(std::string name) : name_(std::move(name)) {
    Registry& r = registry();
    const std::lock_guard lock(r.mutex);
    r.stages.push_back(this);
}

void Stage::add(double ms) {
    ns_.fetch_add(static_cast<std::int64_t>(std::llround(ms * 1e6)), std::memory_order_relaxed);
    calls_.fetch_add(1, std::memory_order_relaxed);
}

double Stage::Scope::stop() {
    if (stage_) {
        booked_ms_ = clock_.elapsed_ms();
        stage_->add(booked_ms_);
        stage_ = nullptr;
    }
    return booked_ms_;
}

Counter::Counter(std::string name) : name_(std::move(name)) {
    Registry& r = registry();
    const std::lock_guard lock(r.mutex);
    r.counters.push_back(this);
}

StatsSnapshot StatsSnapshot::now() {
    Registry& r = registry();
    const std::lock_guard lock(r.mutex);
    StatsSnapshot s;
    // Two statics of one name (the same stage in two places) add up.
    for (const Stage* st : r.stages) {
        s.stage_ms[st->name_] += 1e-6 * static_cast<double>(st->ns_.load(std::memory_order_relaxed));
        s.stage_calls[st->name_] += st->calls_.load(std::memory_order_relaxed);
    }
    for (const Counter* c : r.counters) s.counters[c->name_] += c->value_.load(std::memory_order_relaxed);
    return s;
}

StatsSnapshot StatsSnapshot::since(const StatsSnapshot& before) const {
    StatsSnapshot d = *this;
    for (auto& [name, ms] : d.stage_ms) ms -= before.ms(name);
    for (auto& [name, n] : d.stage_calls) {
        const auto it = before.stage_calls.find(name);
        n -= it == before.stage_calls.end() ? 0 : it->second;
    }
    for (auto& [name, n] : d.counters) n -= before.counter(name);
    return d;
}

std::uint64_t StatsSnapshot::counter(const std::string& name) const {
    const auto it = counters.find(name);
    return it == counters.end() ? 0 : it->second;
}

double StatsSnapshot::ms(const std::string& stage) const {
    const auto it = stage_ms.find(stage);
    return it == stage_ms.end() ? 0.0 : it->second;
}

Summary summarize(std::vector<double> ms) {
    if (ms.empty()) throw std::logic_error("a summary of no timings");
    std::sort(ms.begin(), ms.end());
    const std::size_t n = ms.size();
    Summary s;
    s.runs = n;
    s.min = ms.front();
    s.max = ms.back();
    s.median = n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
    const auto rank = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(n)));
    s.p95 = ms[std::max<std::size_t>(rank, 1) - 1];
    return s;
}

std::vector<Measurement> measure_interleaved(const RepeatPlan& plan, const std::vector<std::function<void()>>& work) {
    if (plan.warmup < 0 || plan.repeat < 1) throw std::logic_error("a repeat plan needs at least one timed run");
    for (int i = 0; i < plan.warmup; ++i)
        for (const auto& w : work) w();
    std::vector<Measurement> m(work.size());
    for (int run = 0; run < plan.repeat; ++run)
        for (std::size_t k = 0; k < work.size(); ++k) {
            const StatsSnapshot before = StatsSnapshot::now();
            const Stopwatch t;
            work[k]();
            m[k].ms.push_back(t.elapsed_ms());
            m[k].last_run = StatsSnapshot::now().since(before);
        }
    return m;
}

Measurement measure(const RepeatPlan& plan, const std::function<void()>& work) {
    return measure_interleaved(plan, {work}).front();
}

}  // namespace visaccess
