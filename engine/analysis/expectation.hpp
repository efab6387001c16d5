#pragma once
// Checks a result against the scene's `expect:` block (what the fixture's author says
// must come out).
#include <string>
#include <vector>

#include "visaccess/analysis/analysis.hpp"
#include "visaccess/world/world.hpp"

namespace visaccess {

struct ExpectationCheck {
    std::string what;  // "result.accessible", "retrievable[-x]", ...
    std::string expected, actual;  // as the result file would write them; "(absent)" where it has none
    bool met = false;
};

// One entry per expectation.
std::vector<ExpectationCheck> check_expectations(const Expectation& expect, const AnalysisResult& result);

}  // namespace visaccess
