#pragma once
// The command line shared by the benches built on the paper fixture (visaccess-bench-world,
// visaccess-bench-speed): [--repeat N] [--quick] [--scene PAPER_SCENE] [--help].
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "core/error.hpp"

namespace visaccess::bench {

struct PaperBenchOptions {
    int repeat = 5;
    bool quick = false;
    std::string scene = (std::filesystem::path(VISACCESS_SOURCE_DIR) / "scenes" / "paper_cereal_box.yaml").string();
};

// The options, or nothing when --help printed `help`. Bad usage throws UsageError.
inline std::optional<PaperBenchOptions> parse_paper_bench_options(int argc, char** argv, const char* help) {
    PaperBenchOptions o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--help" || a == "-h") {
            std::cout << help;
            return std::nullopt;
        }
        if (a == "--quick") o.quick = true;
        else if (a == "--repeat" && i + 1 < argc) {
            char* end = nullptr;
            const long r = std::strtol(argv[++i], &end, 10);
            if (*end || r < 1 || r > 1000) throw UsageError("--repeat must be a whole number from 1 to 1000");
            o.repeat = static_cast<int>(r);
        } else if (a == "--scene" && i + 1 < argc) o.scene = argv[++i];
        else throw UsageError("unknown or incomplete option '" + a + "' (try --help)");
    }
    return o;
}

}  // namespace visaccess::bench
