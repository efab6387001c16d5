#pragma once
// The Table I report's document (visaccess/table1-1 JSON, what visaccess-report measured)
// written as Markdown for people and CSV for spreadsheets. The JSON is the one source:
// both are views of it.
#include <cstddef>
#include <string>
#include <vector>

#include "visaccess/core/timers.hpp"
#include "visaccess/analysis/result_json.hpp"

namespace visaccess::bench {

// A measured cell: the summary of its runs and the counters of one run.
Json timing_cell(const Summary& s, const StatsSnapshot& counted);
// A cell without a number, saying why ("n/a: ...", "not built yet: ...").
Json text_cell(const std::string& why);

// One FCL column on one scene: its median and runs, its verdicts against the exact check.
struct FclColumnResult {
    std::string key, title;
    double ms = 0;
    std::size_t runs = 0;
    std::size_t queries = 0, false_accepts = 0, false_rejects = 0;
    std::vector<std::string> where;  // one line per disagreement
};

// A row of the goal table ("every FCL column against GL fast counts"): GL fast counts beside
// every FCL column, and the fastest column without misses or false rejects, if any.
Json fcl_goal_entry(const std::string& scene, const std::string& source, double gl_fast_ms, std::size_t gl_fast_runs,
                    const std::vector<FclColumnResult>& columns);

std::string report_markdown(const Json& report);
std::string report_csv(const Json& report);
// The goal table (every FCL column against GL fast counts, per scene) as CSV: one line a column.
std::string report_fcl_csv(const Json& report);
// The lines a person reads first: the accessibility rows against the paper, and the ratios.
std::string report_headlines(const Json& report);

}  // namespace visaccess::bench
