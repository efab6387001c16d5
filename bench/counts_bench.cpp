// visaccess-bench-counts: fast counts against full counts (analysis.counts, issue 7's "below
// the floor"), as ratios in one run on one machine, on both oracles. Each scene is analysed
// with full and with fast counts from one loaded world, interleaved run by run; the two
// results of each oracle must give the same verdicts (compare/tolerance.hpp, verdicts), or
// the bench exits 1. Timings are reported, never asserted.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_options.hpp"
#include "visaccess/analysis/analysis.hpp"
#include "visaccess/compare/result_diff.hpp"
#include "visaccess/core/error.hpp"
#include "visaccess/core/timers.hpp"
#include "visaccess/io/scene_loader.hpp"
#include "visaccess/oracle/gl/gl_oracle.hpp"
#include "visaccess/oracle/raycast/raycast_oracle.hpp"

using namespace visaccess;
namespace fs = std::filesystem;

namespace {

const char* description = R"(Times each scene (default: every bundled fixture) with full counts and with fast counts
(analysis.counts: fast: each object and contact query asked first on a 3x coarser grid that
decides it where it can, and each fine one proved free on the CPU counted 0 without the
oracle), on the GL oracle and on the Embree ray caster, interleaved, after
one warm-up run each; medians of N runs (default 9). Prints per scene the medians, fast / full
and the passes and queries of each, then the geometric mean of the ratios; the paper
fixture's fast GL analysis is issue 7's goal (at most 1.5 ms on 2 cores). Exit 1 when fast and
full verdicts differ anywhere.
)";

struct Measured {
    double ms[2][2] = {};          // [oracle][full, fast]: median analysis time
    std::size_t work[2][2][2] = {};  // [oracle][full, fast][passes, queries]
};

}  // namespace

int main(int argc, char** argv) try {
    int repeat = 9;
    GlBackend backend = default_gl_backend();
    std::vector<std::string> scenes;
    CLI::App app(description, bench::program_name(argc, argv));
    bench::add_repeat(app, repeat, 100000);
    bench::add_backend(app, backend);
    app.add_option("SCENE", scenes, "scene files (default: every bundled fixture)");
    if (!bench::parse_command_line(app, argc, argv)) return 0;
    if (scenes.empty()) {
        for (const auto& e : fs::directory_iterator(fs::path(VISACCESS_SOURCE_DIR) / "scenes"))
            if (e.path().extension() == ".yaml") scenes.push_back(e.path().string());
        std::sort(scenes.begin(), scenes.end());
    }
    auto gl = make_gl_oracle(backend);
    auto rc = make_raycast_oracle();
    Oracle* const oracles[2] = {gl.get(), rc.get()};
    const char* names[2] = {"gl", "raycast"};
    std::printf("GL: %s; ray caster: Embree 3; medians of %d interleaved runs after one warm-up; ms\n\n",
                gl->renderer().c_str(), repeat);
    std::printf("%-32s %-8s %9s %9s %7s   %s\n", "scene", "oracle", "full", "fast", "ratio", "passes+queries full, fast");

    double log_ratio[2] = {0, 0};
    int measured = 0, differing = 0;
    for (const std::string& path : scenes) {
        World worlds[2] = {load_scene(path), load_scene(path)};
        worlds[0].settings.counts = Counts::full;
        worlds[1].settings.counts = Counts::fast;
        Measured m;
        std::vector<double> samples[2][2];
        bool same = true;
        for (int run = -1; run < repeat; ++run)
            for (int o = 0; o < 2; ++o) {
                AnalysisResult r[2];
                // Which goes first alternates run by run: the first analysis after the other
                // oracle's runs slower (caches), which must not count against either.
                for (const int c : run % 2 ? std::array{1, 0} : std::array{0, 1}) {
                    r[c] = analyse(worlds[c], *oracles[o]);
                    if (run >= 0) samples[o][c].push_back(r[c].timing.analysis_ms);
                    m.work[o][c][0] = r[c].timing.environment_passes;
                    m.work[o][c][1] = r[c].timing.queries;
                }
                if (run > -1) continue;
                // Timings of wrong answers are worth nothing: checked on the warm-up run.
                for (const std::string& line : diff_results(r[0], r[1], verdicts_only)) {
                    std::printf("%s (%s): fast counts differ from full: %s\n", worlds[0].name.c_str(), names[o], line.c_str());
                    same = false;
                }
            }
        if (!same) {
            ++differing;
            continue;
        }
        ++measured;
        for (int o = 0; o < 2; ++o) {
            for (int c = 0; c < 2; ++c) m.ms[o][c] = summarize(samples[o][c]).median;
            const double ratio = m.ms[o][1] / m.ms[o][0];
            log_ratio[o] += std::log(ratio);
            std::printf("%-32s %-8s %9.3f %9.3f %7.2f   %zu+%zu, %zu+%zu\n", worlds[0].name.c_str(), names[o], m.ms[o][0],
                        m.ms[o][1], ratio, m.work[o][0][0], m.work[o][0][1], m.work[o][1][0], m.work[o][1][1]);
        }
    }
    if (measured > 0) {
        std::printf("\nfast / full, geometric mean over %d scenes:", measured);
        for (int o = 0; o < 2; ++o) std::printf("  %s %.2f", names[o], std::exp(log_ratio[o] / measured));
        std::printf("\n(issue 7's goal: the paper fixture's GL analysis at most 1.5 ms on 2 cores)\n");
    }
    if (differing) {
        std::printf("%d scene(s) where fast and full verdicts differ\n", differing);
        return 1;
    }
    return 0;
} catch (...) {
    return report_current_error("visaccess-bench-counts");
}
