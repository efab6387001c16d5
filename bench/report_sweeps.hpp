#pragma once
// visaccess-report's sweeps and its goal table (issue 26): analysis time against resolution,
// box obstacles in and out of the sweeps and cloud points, every contender and GL with fast
// counts timed interleaved at each point, each FCL column's misses against the exact check
// marked on the plot; and "every FCL column against GL fast counts, with its misses", one
// row per scene, from the sweeps' points, Table I's rows and the real captures.
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "fcl_methods.hpp"
#include "report_writers.hpp"
#include "svg_plot.hpp"
#include "visaccess/analysis/result_json.hpp"
#include "visaccess/core/timers.hpp"
#include "visaccess/oracle/oracle.hpp"
#include "visaccess/world/world.hpp"

namespace visaccess::bench {

// One progress line per step on stderr.
struct Progress {
    int step = 0, total = 0;
    std::string part;  // " egl" in a child
    void operator()(const std::string& what) {
        ++step;
        std::fprintf(stderr, "[visaccess-report%s %2d/%d] %s\n", part.c_str(), step, total, what.c_str());
    }
    // At the end: a total that was not the count of steps is a defect of this program.
    void done() const {
        if (step != total)
            throw std::logic_error("visaccess-report counted " + std::to_string(step) + " steps against a total of " +
                                   std::to_string(total));
    }
};

// An oracle the report times, and how to make one.
struct Contender {
    std::string key, title;
    std::function<std::unique_ptr<Oracle>()> make;
};
inline bool is_fcl(const std::string& key) { return key.rfind("fcl", 0) == 0; }

// A copy of `w` with fast counts (the same verdicts, README: Speed: fast counts).
World with_fast_counts(const World& w);

// A world measured by the sweeps, at its x ("1000", "100k": `label`).
struct SweepPoint {
    double x = 0;
    std::string label;
    World world;
};

// One point measured: every contender's analysis of the world, then GL with fast counts
// (oracles[0] is GL), and each FCL column's verdicts against the exact check.
struct PointTimes {
    double x = 0;
    std::string label, scene;
    std::vector<Summary> times;                    // the contenders' order, then GL fast counts
    std::vector<std::optional<MethodMisses>> misses;  // per contender: FCL columns only
    std::vector<double> first_ms;                  // as `times`: the first timed run
};

// Each contender is timed `plan.repeat` times, interleaved, except where its analyses take
// long: a run after the first only while its runs so far and one more fit in `budget_ms`,
// so at least one. The captions and the JSON say where.
struct SweepPlan {
    RepeatPlan plan;
    double budget_ms = 1000;
};

std::vector<PointTimes> measure_points(const std::vector<Contender>& contenders, std::vector<std::unique_ptr<Oracle>>& oracles,
                                       const std::vector<SweepPoint>& points, const SweepPlan& plan, Progress& progress,
                                       const std::string& what);

// The plot's series: one per contender and GL fast counts; an FCL column's misses are a
// mark at each point where it has some, and named in its legend.
std::vector<Series> sweep_series(const std::vector<Contender>& contenders, const std::vector<PointTimes>& points);

// " Fewer runs where ...: FCL, continuous 2 runs at 10k (its first 426 ms).", to append to a
// caption, or "" where every contender had them all.
std::string fewer_runs_note(const std::vector<Contender>& contenders, const std::vector<PointTimes>& points,
                            const SweepPlan& plan);

// The plot written to out/plots/file, and its JSON entry (series with their runs and marks).
Json plot_entry(const std::filesystem::path& out, const std::string& file, const Plot& plot, const std::string& caption,
                const std::vector<PointTimes>& points = {}, const std::vector<Contender>& contenders = {});

// A row of the goal table (report_writers.hpp: fcl_goal_entry) from a point's measurements.
Json fcl_goal_entry(const std::vector<Contender>& contenders, const PointTimes& point, const std::string& source);

// The sweeps' points and where the goal table takes its rows from them.
struct SweepSettings {
    std::vector<double> resolutions_cm;
    std::vector<std::size_t> box_counts, cloud_points;
    std::vector<std::size_t> goal_box_counts, goal_cloud_points;  // of these, the ones swept give goal rows
    SweepPlan plan;
    int steps() const { return static_cast<int>(resolutions_cm.size() + 2 * box_counts.size() + cloud_points.size()); }
};

struct SweepsOut {
    Json plots = Json::array();
    Json goal_rows = Json::array();
};

// The resolution, boxes in and out of the sweeps, and cloud points sweeps on the paper fixture.
SweepsOut run_sweeps(const SweepSettings& s, const std::vector<Contender>& contenders,
                     std::vector<std::unique_ptr<Oracle>>& oracles, const World& paper, const std::filesystem::path& out,
                     const std::string& runs_note, Progress& progress);

}  // namespace visaccess::bench
