#include "cli/analysis_commands.hpp"

// visaccess diff EXPECTED ACTUAL: two result files, within the tolerance asked for.

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "visaccess/analysis/result_json.hpp"
#include "visaccess/compare/result_diff.hpp"
#include "visaccess/compare/tolerance.hpp"
#include "visaccess/core/error.hpp"

namespace fs = std::filesystem;

namespace visaccess {

int cmd_diff(const CommandLine& o) {
    const std::string& expected_path = o.files[0];
    if (!fs::exists(expected_path)) {
        std::cerr << expected_path << ": error: no such result. If it is a fixture's golden, create it with "
                  << "'scripts/bless " << fs::path(expected_path).stem().string() << "' and review the diff\n";
        return 1;
    }
    std::string t = o.tolerance.value_or("golden");
    const AnalysisResult expected = read_result_file(expected_path), actual = read_result_file(o.files[1]);
    if (o.exact_on) {
        // Goldens are blessed on one renderer: there a count that moves by one sample is a
        // change to explain, not noise. Other renderers keep the tolerance asked for.
        std::ifstream in(*o.exact_on);
        std::string blessed;
        if (!in || !std::getline(in, blessed) || blessed.empty())
            throw UsageError("--exact-on " + *o.exact_on + ": cannot read a renderer's name from it (scripts/bless writes it)");
        if (actual.renderer == blessed) t = "exact";
    }
    const CountTolerance* tolerance = t == "golden" ? &golden_counts : t == "agreement" ? &oracle_agreement
                                    : t == "exact" ? &exact_counts : t == "verdicts" ? &verdicts_only : nullptr;
    if (!tolerance) throw UsageError("--tolerance must be golden, agreement, exact or verdicts");
    const BisectionTolerance& lengths = tolerance == &exact_counts || tolerance == &verdicts_only ? exact_bisection : one_pixel;
    const auto lines = diff_results(expected, actual, *tolerance, lengths);
    for (const auto& l : lines) std::cout << "  " << l << "\n";
    std::cout << expected_path << " vs " << o.files[1] << ": "
              << (lines.empty() ? "same" : std::to_string(lines.size()) + " difference(s)") << " (tolerance "
              << tolerance->name << ")\n";
    return lines.empty() ? 0 : 1;
}

}  // namespace visaccess
