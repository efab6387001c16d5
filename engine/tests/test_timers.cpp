// The timing facility: summaries by hand-computed ranks, stages and counters seen through
// snapshots, warm-up and interleaving order of repeated measurement.
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "check.hpp"
#include "visaccess/core/timers.hpp"

using namespace visaccess;

TEST_CASE(summary_of_odd_and_even_counts) {
    const Summary s = summarize({5, 1, 4, 2, 3});
    CHECK_EQ(s.runs, 5u);
    CHECK_EQ(s.min, 1.0);
    CHECK_EQ(s.median, 3.0);
    CHECK_EQ(s.max, 5.0);
    CHECK_EQ(s.p95, 5.0);  // nearest rank ceil(0.95 * 5) = 5
    CHECK_EQ(summarize({4, 1, 3, 2}).median, 2.5);
    CHECK_EQ(summarize({7}).p95, 7.0);
}

TEST_CASE(p95_is_the_nearest_rank) {
    std::vector<double> v;
    for (int i = 1; i <= 100; ++i) v.push_back(i);  // 95 % of the runs are <= 95
    CHECK_EQ(summarize(v).p95, 95.0);
    v.push_back(101);  // 101 runs: rank ceil(95.95) = 96
    CHECK_EQ(summarize(v).p95, 96.0);
}

TEST_CASE(no_samples_is_a_logic_error) {
    CHECK_THROWS(std::logic_error, summarize({}));
}

static Stage test_stage("test.stage");
static Counter test_counter("test.counter");
static Counter test_counter_twin("test.counter");  // a second static of the same name adds up

TEST_CASE(snapshots_see_stages_and_counters) {
    const StatsSnapshot before = StatsSnapshot::now();
    test_counter.add(3);
    test_counter_twin.add(4);
    double booked = 0;
    {
        Stage::Scope t(test_stage);
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        booked = t.stop();
        t.stop();  // booked once only
    }
    test_stage.add(1.0);
    const StatsSnapshot d = StatsSnapshot::now().since(before);
    CHECK_EQ(d.counter("test.counter"), 7u);
    CHECK_EQ(d.stage_calls.at("test.stage"), 2u);
    CHECK(booked >= 2.0);
    CHECK(std::abs(d.ms("test.stage") - (booked + 1.0)) < 1e-3);
    CHECK_EQ(d.counter("no.such.counter"), 0u);
}

TEST_CASE(interleaved_measurement_order_and_counts) {
    std::string order;
    const auto m = measure_interleaved({2, 3}, {[&] { order += 'a'; test_counter.add(1); },
                                               [&] { order += 'b'; test_counter.add(5); }});
    CHECK_EQ(order, std::string("ababababab"));  // two warm-up rounds, then three timed ones
    REQUIRE(m.size() == 2u);
    CHECK_EQ(m[0].ms.size(), 3u);
    CHECK_EQ(m[1].summary().runs, 3u);
    CHECK_EQ(m[0].last_run.counter("test.counter"), 1u);  // of its own run, not the other's
    CHECK_EQ(m[1].last_run.counter("test.counter"), 5u);
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
