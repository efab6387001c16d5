// visaccess-bench-conservative: what the conservative pixel rule costs, as ratios in one run
// on one machine: each scene analysed plain and conservative by the GL oracle and the ray
// caster, interleaved, medians after a warm-up. Timings are reported, never asserted.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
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

const char* description = R"(For each scene: the analysis (environment passes and queries, not loading) in plain and in
conservative mode, by the GL oracle and by the ray caster; medians of N runs (default 7)
after one warm-up, the four interleaved; and the conservative/plain ratio per oracle.
)";

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

int run(int argc, char** argv) {
    int repeat = 7;
    std::vector<std::string> scenes;
    CLI::App app(description, bench::program_name(argc, argv));
    bench::add_repeat(app, repeat, 1000);
    app.add_option("SCENE", scenes, "scene files");
    if (!bench::parse_command_line(app, argc, argv)) return 0;
    if (scenes.empty()) throw UsageError("name at least one SCENE (try --help)");
    auto gl = make_gl_oracle(default_gl_backend());
    auto raycast = make_raycast_oracle(0);
    std::printf("GL: %s; ray caster: Embree 3; medians of %d runs after a warm-up; analysis ms\n\n", gl->renderer().c_str(),
                repeat);
    std::printf("%-28s %10s %10s %7s %10s %10s %7s\n", "scene", "gl plain", "gl cons", "ratio", "rc plain", "rc cons", "ratio");
    for (const std::string& path : scenes) {
        World world = load_scene(path);
        std::vector<double> t[4];
        for (int k = -1; k < repeat; ++k)
            for (int m = 0; m < 4; ++m) {
                world.settings.conservative = m % 2 == 1;
                Oracle& oracle = m < 2 ? *gl : *raycast;
                const Stopwatch s;
                analyse(world, oracle);
                if (k >= 0) t[m].push_back(s.elapsed_ms());
            }
        const double gp = median(t[0]), gc = median(t[1]), rp = median(t[2]), rc = median(t[3]);
        std::printf("%-28s %10.2f %10.2f %6.2fx %10.2f %10.2f %6.2fx\n", world.name.c_str(), gp, gc, gc / gp, rp, rc, rc / rp);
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
