#pragma once
// Compares two visaccess/result-1 documents (a golden and a fresh result, or two oracles'
// or backends' results): verdicts, tried samples and the chosen access exactly; counts
// within a tolerance. Returns one readable line per difference; empty when they agree.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "compare/tolerance.hpp"

namespace visaccess {

std::vector<std::string> diff_results(const nlohmann::ordered_json& expected, const nlohmann::ordered_json& actual,
                                      const CountTolerance& tolerance);

}  // namespace visaccess
