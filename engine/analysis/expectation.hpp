#pragma once
// Checks a result against the scene's `expect:` block (what the fixture's author says
// must come out).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "visaccess/world/world.hpp"

namespace visaccess {

struct ExpectationCheck {
    std::string what;  // "result.accessible", "retrievable[-x]", ...
    std::string expected, actual;
    bool met = false;
};

// One entry per expectation, on a visaccess/result-1 document.
std::vector<ExpectationCheck> check_expectations(const Expectation& expect, const nlohmann::ordered_json& result);

}  // namespace visaccess
