#pragma once
// The benches' shared option values, and the command line of the benches built on the
// paper fixture (visaccess-bench-world, visaccess-bench-speed):
// [--repeat N] [--quick] [--scene PAPER_SCENE] [--help].
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>
#include <utility>

#include "visaccess/core/error.hpp"
#include "visaccess/oracle/gl/gl_oracle.hpp"

namespace visaccess::bench {

// --repeat N of visaccess-bench and visaccess-bench-modes: a whole number from 1 to 100000.
inline int parse_repeat(const std::string& n) {
    char* end = nullptr;
    const long r = std::strtol(n.c_str(), &end, 10);
    if (n.empty() || *end || r < 1 || r > 100000) throw UsageError("--repeat must be a whole number from 1 to 100000");
    return static_cast<int>(r);
}

// --backend osmesa|egl.
inline GlBackend parse_backend(const std::string& b) {
    if (b != "osmesa" && b != "egl") throw UsageError("--backend must be osmesa or egl");
    return b == "osmesa" ? GlBackend::osmesa : GlBackend::egl;
}

struct PaperBenchOptions {
    int repeat = 5;
    bool quick = false;
    std::string scene;
};

// The options (the scene `paper_scene` unless --scene), or nothing when --help printed
// `help`. Bad usage throws UsageError.
inline std::optional<PaperBenchOptions> parse_paper_bench_options(int argc, char** argv, const char* help,
                                                                  std::string paper_scene) {
    PaperBenchOptions o;
    o.scene = std::move(paper_scene);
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
