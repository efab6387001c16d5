// visaccess-bench-map: an accessibility map against the analysis it generalises (issue 25's
// goal), as ratios in one run on one machine: the scene's 4-direction analysis and its
// N-direction map (default 1000) on the GL oracle, full and fast counts (medians, in one
// process); then the same map from the ray caster and from FCL (the exact sweep that
// `compare --exact` runs, over the same directions), with their agreement direction by
// direction. Timings are reported, never asserted; exit 1 when GL and the ray caster differ
// beyond the oracle-agreement tolerance, or FCL finds a false accept in conservative mode.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "bench_options.hpp"
#include "visaccess/analysis/access_map.hpp"
#include "visaccess/compare/tolerance.hpp"
#include "visaccess/core/error.hpp"
#include "visaccess/core/process_memory.hpp"
#include "visaccess/core/stopwatch.hpp"
#include "visaccess/exact/exact_sweep.hpp"
#include "visaccess/io/scene_loader.hpp"
#include "visaccess/oracle/gl/gl_oracle.hpp"
#include "visaccess/oracle/raycast/raycast_oracle.hpp"
#include "visaccess/world/query_bodies.hpp"

using namespace visaccess;

namespace {

const char* description = R"(Times the scene's analysis (its stored access directions) and its accessibility map of N
directions (default 1000, the Fibonacci lattice) on the GL oracle, full counts and fast
counts, each after one warm-up; medians of R runs (default 3). Then the same
map once on the Embree ray caster and once on FCL (the exact sweep of every direction), and
their agreement with GL's map direction by direction. Prints the times and the ratios
(map / analysis; per direction). Default scene: the paper fixture at its 0.05 cm grid.
)";

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) try {
    prefer_huge_pages_for_the_heap();  // as visaccess itself runs (core/process_memory.hpp)
    int repeat = 3;
    long n = 1000;
    GlBackend backend = default_gl_backend();
    std::string scene = std::string(VISACCESS_SOURCE_DIR) + "/scenes/paper_cereal_box.yaml";
    CLI::App app(description, bench::program_name(argc, argv));
    bench::add_repeat(app, repeat, 1000);
    bench::add_backend(app, backend);
    app.add_option("--directions", n, "directions of the map (default 1000)")->check(CLI::Range(1L, 1000000L));
    bool gl_only = false;
    app.add_flag("--gl-only", gl_only, "time GL's analysis and maps only (no ray caster, no FCL)");
    app.add_option("SCENE", scene, "the scene (default: scenes/paper_cereal_box.yaml)");
    if (!bench::parse_command_line(app, argc, argv)) return 0;

    World world = load_scene(scene);
    const std::vector<Vec3> directions = fibonacci_directions(std::size_t(n), false);
    auto gl = make_gl_oracle(backend);
    const std::size_t stored = world.target_object().access.size();
    std::printf("%s: target %s, %zu stored access directions, map of %zu directions, grid %.2f mm (%s)\n",
                world.name.c_str(), world.target_object().id.c_str(), stored, directions.size(),
                1e3 * world.settings.resolution, gl->renderer().c_str());

    // Per counts: the analysis R times, then the map R times, each after a warm-up run: the
    // GL oracle sizes its buffers per run of views, and switching between the analysis's
    // views and the map's thousand at every call would time the reallocations.
    std::vector<double> analysis_ms[2], map_ms[2];
    AccessMap gl_map[2];
    const Counts scene_counts = world.settings.counts;  // the analysis the goal is measured against
    for (const Counts c : {Counts::fast, Counts::full}) {
        const int k = c == Counts::fast;
        world.settings.counts = c;
        for (int r = -1; r < repeat; ++r) {
            const AnalysisResult a = analyse(world, *gl);
            if (r >= 0) analysis_ms[k].push_back(a.timing.analysis_ms);
        }
        for (int r = -1; r < repeat; ++r) {
            AccessMap m = compute_access_map(world, *gl, directions);
            if (r < 0) continue;
            map_ms[k].push_back(m.timing.total_ms);
            gl_map[k] = std::move(m);
        }
    }
    world.settings.counts = Counts::full;
    std::printf("\n%-6s %14s %14s %12s %14s %12s  %s\n", "counts", "analysis ms", "map ms", "map/analysis",
                "ms/direction", "per-dir gain", "map work");
    for (int k = 0; k < 2; ++k) {
        const double a = median(analysis_ms[k]), m = median(map_ms[k]);
        const MapTiming& t = gl_map[k].timing;
        std::printf("%-6s %14.2f %14.2f %11.1fx %14.4f %11.1fx  %zu passes, %zu queries, %zu proved free, %zu proved blocked, %zu coarse\n",
                    k ? "fast" : "full", a, m, m / a, m / double(directions.size()),
                    (a / double(stored)) / (m / double(directions.size())), t.environment_passes, t.oracle_queries,
                    t.proved_free, t.proved_blocked, t.coarse_decided);
    }
    for (int k = 0; k < 2; ++k)
        for (std::size_t i = 0; i < directions.size(); ++i)
            if (gl_map[k].directions[i].retrievable != gl_map[0].directions[i].retrievable)
                throw std::runtime_error("fast and full counts' maps differ at direction " + std::to_string(i));

    const double gl_ms = median(map_ms[0]), gl_fast_ms = median(map_ms[1]);
    // The goal: the map as fast as it is drawn (fast counts: the verdicts of full counts)
    // against the analysis the scene asks for (its own analysis.counts). Counts alike are
    // printed beside it: a full-count map draws every blocked direction's count whole, and
    // a fast-count analysis of a fixture whose every query is proved draws nothing at all,
    // so neither pair can be 10x cheaper per direction than the other.
    const auto print_goal = [&] {
        const double scene_analysis = median(analysis_ms[scene_counts == Counts::fast]), goal = 40.0 * scene_analysis;
        std::printf("\ngoal (issue 25): %zu directions within 40x the scene's %zu-direction analysis (its own counts: %s, "
                    "%.2f ms): the map with fast counts (the same verdicts) %.1f ms against %.1f ms: %s\n",
                    directions.size(), stored, scene_counts == Counts::fast ? "fast" : "full", scene_analysis, gl_fast_ms, goal,
                    gl_fast_ms <= goal ? "met" : "NOT met");
        std::printf("  counts alike: full map %.1f ms against 40x the full analysis, %.1f ms; fast map %.1f ms against 40x "
                    "the fast analysis, %.1f ms\n",
                    gl_ms, 40.0 * median(analysis_ms[0]), gl_fast_ms, 40.0 * median(analysis_ms[1]));
    };
    if (gl_only) {
        std::printf("\nGL only (--gl-only): full %.1f ms, fast %.1f ms for %zu directions\n", median(map_ms[0]),
                    median(map_ms[1]), directions.size());
        print_goal();
        return 0;
    }
    // The ray caster's map, full counts, once.
    auto rc = make_raycast_oracle();
    (void)compute_access_map(world, *rc, fibonacci_directions(20, false));  // its BVHs built
    const AccessMap rc_map = compute_access_map(world, *rc, directions);
    std::size_t verdicts = 0, beyond = 0;
    for (std::size_t i = 0; i < directions.size(); ++i) {
        const std::uint64_t x = gl_map[0].directions[i].occluded_samples, y = rc_map.directions[i].occluded_samples;
        verdicts += (x == 0) != (y == 0);
        beyond += !oracle_agreement.accepts(x, y);
    }

    // FCL: the exact sweep of every direction, on the body the oracles tested.
    const Stopwatch fcl_watch;
    const auto env = exact_object_environment(world);
    QueryBodies bodies(world);
    std::size_t false_accepts = 0, false_rejects = 0, fcl_free = 0;
    for (std::size_t i = 0; i < directions.size(); ++i) {
        const auto body = bodies.object_along(directions[i]);
        const SweepVerdict v = env->sweep(*body, world.target_object().pose, directions[i].normalized(),
                                          world.settings.contact_tolerance, SweepMethod::continuous, world.settings.resolution);
        fcl_free += !v.collides;
        const bool gl_free = gl_map[0].directions[i].retrievable;
        false_accepts += gl_free && v.collides;
        false_rejects += !gl_free && !v.collides;
    }
    const double fcl_ms = fcl_watch.elapsed_ms();

    std::printf("\n%-22s %12s %10s %12s  %s\n", "map of the same directions", "ms", "free %", "vs GL full", "agreement with GL (full counts)");
    std::printf("%-22s %12.1f %10.1f %11.2fx  -\n", "GL, full counts", gl_ms, 100 * gl_map[0].free_fraction(), 1.0);
    std::printf("%-22s %12.1f %10.1f %11.2fx  same verdicts\n", "GL, fast counts", gl_fast_ms, 100 * gl_map[1].free_fraction(),
                gl_fast_ms / gl_ms);
    std::printf("%-22s %12.1f %10.1f %11.2fx  %zu verdict(s) differ, %zu count(s) beyond %s\n", "ray caster, full counts",
                rc_map.timing.total_ms, 100 * rc_map.free_fraction(), rc_map.timing.total_ms / gl_ms, verdicts, beyond,
                oracle_agreement.name);
    std::printf("%-22s %12.1f %10.1f %11.2fx  %zu false accept(s), %zu false reject(s) of GL (%s)\n", "FCL exact sweep", fcl_ms,
                100.0 * double(fcl_free) / double(directions.size()), fcl_ms / gl_ms, false_accepts, false_rejects,
                world.settings.conservative ? "conservative" : "plain");
    print_goal();
    return beyond || (false_accepts && world.settings.conservative) ? 1 : 0;
} catch (...) {
    return report_current_error("visaccess-bench-map");
}
