#pragma once
// Compares two results (a golden and a fresh result, or two oracles' or backends' results):
// verdicts, tried samples and the chosen access exactly; counts and bisected values within
// a tolerance. Values are compared as a result file holds them (analysis/result_json.hpp),
// so a result read back from its file compares the same as the one written. Returns one
// readable line per difference; empty when they agree.
#include <string>
#include <vector>

#include "visaccess/analysis/analysis.hpp"
#include "visaccess/compare/tolerance.hpp"

namespace visaccess {

// Bisected stand-offs, overlaps and clearances are compared within `lengths` (one pixel, or
// one pixel over the finger length for an overlap, at the expected result's resolution).
// Timings, the oracle and the renderer are not compared.
std::vector<std::string> diff_results(const AnalysisResult& expected, const AnalysisResult& actual,
                                      const CountTolerance& tolerance, const BisectionTolerance& lengths = one_pixel);

}  // namespace visaccess
