// visaccess-bench-conservative: what the conservative pixel rule and the side tolerance cost,
// as ratios in one run on one machine: each scene analysed plain and conservative, each with
// its default side tolerance and with --side S, by the GL oracle and the ray caster,
// interleaved, medians after a warm-up. Timings are reported, never asserted.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "visaccess/analysis/analysis.hpp"
#include "bench_options.hpp"
#include "visaccess/core/error.hpp"
#include "visaccess/core/stopwatch.hpp"
#include "visaccess/io/scene_loader.hpp"
#include "visaccess/oracle/gl/gl_oracle.hpp"
#include "visaccess/oracle/raycast/raycast_oracle.hpp"

using namespace visaccess;

namespace {

const char* description = R"(For each scene: the analysis (environment passes and queries, not loading) in four settings,
by the GL oracle and by the ray caster: plain (side_tolerance 0), plain with side_tolerance S,
conservative (its default side_tolerance, the contact tolerance), conservative with S; medians
of N runs (default 7) after one warm-up, the eight interleaved (rotated run by run); each setting's time over plain's,
per oracle. S: --side (default 0.001 m). The erosion of the bodies is part of each analysis.
)";

struct Setting {
    const char* name;
    bool conservative;
    bool side;  // side_tolerance S (else the mode's default)
};
constexpr Setting settings[] = {{"plain", false, false}, {"plain+S", false, true}, {"cons", true, false}, {"cons+S", true, true}};

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

int run(int argc, char** argv) {
    int repeat = 7;
    double side = 0.001;
    std::vector<std::string> scenes;
    CLI::App app(description, bench::program_name(argc, argv));
    bench::add_repeat(app, repeat, 1000);
    app.add_option("--side", side, "the side tolerance S of the +S settings, metres (default 0.001)")
        ->check(CLI::PositiveNumber)->type_name("S");
    app.add_option("SCENE", scenes, "scene files");
    if (!bench::parse_command_line(app, argc, argv)) return 0;
    if (scenes.empty()) throw UsageError("name at least one SCENE (try --help)");
    auto gl = make_gl_oracle(default_gl_backend());
    auto raycast = make_raycast_oracle(0);
    std::printf("GL: %s; ray caster: Embree 3; medians of %d runs after a warm-up; analysis ms; S = %g m\n\n",
                gl->renderer().c_str(), repeat, side);
    std::printf("%-30s %-7s %9s %15s %15s %15s\n", "scene", "oracle", "plain", "plain+S", "cons", "cons+S");
    for (const std::string& path : scenes) {
        World world = load_scene(path);
        std::vector<double> t[2][4];
        for (int k = -1; k < repeat; ++k)
            for (int o = 0; o < 2; ++o)
                for (int step = 0; step < 4; ++step) {
                    const int m = (step + k + 1) % 4;  // each setting in each place of the round, in turn
                    world.settings.conservative = settings[m].conservative;
                    world.settings.side_tolerance = settings[m].side ? std::optional(side) : std::nullopt;
                    Oracle& oracle = o == 0 ? *gl : *raycast;
                    const Stopwatch s;
                    analyse(world, oracle);
                    if (k >= 0) t[o][m].push_back(s.elapsed_ms());
                }
        for (int o = 0; o < 2; ++o) {
            const double plain = median(t[o][0]);
            std::printf("%-30s %-7s %9.2f", o == 0 ? world.name.c_str() : "", o == 0 ? "gl" : "raycast", plain);
            for (int m = 1; m < 4; ++m) std::printf(" %8.2f (%.2fx)", median(t[o][m]), median(t[o][m]) / plain);
            std::printf("\n");
        }
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (...) {
        return report_current_error("visaccess-bench-conservative");
    }
}
