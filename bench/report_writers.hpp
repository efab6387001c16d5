#pragma once
// The Table I report's document (visaccess/table1-1 JSON, what visaccess-report measured)
// written as Markdown for people and CSV for spreadsheets. The JSON is the one source:
// both are views of it.
#include <string>

#include "visaccess/core/timers.hpp"
#include "visaccess/report/result_json.hpp"

namespace visaccess::bench {

// A measured cell: the summary of its runs and the counters of one run.
Json timing_cell(const Summary& s, const StatsSnapshot& counted);
// A cell without a number, saying why ("n/a: ...", "not built yet: ...").
Json text_cell(const std::string& why);

std::string report_markdown(const Json& report);
std::string report_csv(const Json& report);
// The lines a person reads first: the accessibility rows against the paper, and the ratios.
std::string report_headlines(const Json& report);

}  // namespace visaccess::bench
