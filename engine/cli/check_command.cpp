#include "cli/analysis_commands.hpp"

// visaccess check SCENE [--result FILE]: the scene's expect: block against a fresh
// analysis or a result written earlier.

#include <iostream>
#include <memory>
#include <string>
#include <utility>

#include "cli/scene_analysis.hpp"
#include "visaccess/analysis/expectation.hpp"
#include "visaccess/analysis/result_json.hpp"
#include "visaccess/core/error.hpp"

namespace visaccess {

int cmd_check(const CommandLine& o) {
    World world;
    AnalysisResult result;
    if (o.result_in) {
        load_with_overrides(o, world);
        result = read_result_file(*o.result_in);
        // A result of another scene, or of other settings, says nothing about this one.
        const std::pair<const char*, std::pair<Json, Json>> own[] = {
            {"scene", {result.scene, world.name}},
            {"target", {result.target, world.target_object().id}},
            {"settings", {result.settings, world.settings}}};
        for (const auto& [key, values] : own)
            if (values.first != values.second)
                throw UsageError("'" + *o.result_in + "' is not a result of " + o.scene + " with these settings (its '" +
                                 key + "' is " + values.first.dump() + ", expected " + values.second.dump() + ")");
    } else {
        std::unique_ptr<Oracle> oracle;
        result = run_analysis(o, world, oracle);
    }
    if (!world.expect) {
        std::cerr << o.scene << ": error: the scene has no expect: block\n";
        return 1;
    }
    int unmet = 0;
    for (const auto& c : check_expectations(*world.expect, result)) {
        std::cout << (c.met ? "  ok    " : "  FAIL  ") << c.what << ": expected " << c.expected << ", got " << c.actual << "\n";
        unmet += !c.met;
    }
    std::cout << world.name << ": " << (unmet ? std::to_string(unmet) + " expectation(s) unmet" : "all expectations met") << "\n";
    return unmet ? 1 : 0;
}

}  // namespace visaccess
