#include "cli/map_command.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "visaccess/analysis/access_map.hpp"
#include "visaccess/analysis/map_json.hpp"
#include "visaccess/core/error.hpp"
#include "visaccess/core/safe_write.hpp"
#include "visaccess/core/stopwatch.hpp"
#include "visaccess/io/scene_loader.hpp"
#include "visaccess/oracle/gl/gl_oracle.hpp"
#include "visaccess/oracle/raycast/raycast_oracle.hpp"
#include "visaccess/report/map_picture.hpp"
#include "visaccess/world/query_bodies.hpp"
#if VISACCESS_WITH_EXACT
#include "visaccess/exact/exact_sweep.hpp"
#else
#include "cli/exact_checker.hpp"
#endif

namespace fs = std::filesystem;

namespace visaccess {

const char* const map_description = R"(The accessibility map of the scene's target (formats.md, "Accessibility map"): for every
direction d of a set, the object test of paper V with d as the access direction (the
target pulled out along -d), on the scene's grid and settings, answered by the oracle.
Prints the free fraction and the target's stored access directions with the analysis's
verdict beside the map's nearest direction's. Exit 0 whatever the answer, 2 bad input;
with --exact, 1 on a false accept in conservative mode.)";

void add_map_options(CLI::App& c, MapCommandLine& a) {
    c.footer(map_description);
    c.add_option("SCENE", a.scene, "the scene file")->required();
    c.add_option("--directions", a.directions, "N directions of the Fibonacci lattice over the sphere (default 1000)")->type_name("N");
    c.add_flag("--hemisphere", a.hemisphere, "only the lattice's directions with z <= 0 (the target leaving upward)");
    c.add_option("--direction", a.direction, "one more direction (repeatable; normalised)")
        ->type_name("X,Y,Z")->expected(1)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    c.add_option("--oracle", a.oracle, "gl (default) or raycast")->type_name("gl|raycast");
    c.add_option("--backend", a.backend, "the GL context (with --oracle gl)")->type_name("osmesa|egl");
    c.add_option("--threads", a.threads, "ray-caster threads (with --oracle raycast)")->type_name("N");
    c.add_option("--counts", a.counts, "override analysis.counts")->type_name("full|fast");
    c.add_flag("--conservative", a.conservative, "analysis.conservative: true");
    c.add_option("--resolution", a.resolution, "override analysis.resolution (metres per pixel)")->type_name("R");
    c.add_option("--json", a.json, "write the visaccess/map-1 JSON (- : stdout)")->type_name("FILE|-");
    c.add_flag("--strip", a.strip, "leave timings and the renderer out of the JSON");
    c.add_option("--out", a.out, "write the picture: FILE.png or FILE.svg (repeatable)")
        ->type_name("PICTURE")->expected(1)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    c.add_flag("--exact", a.exact,
               "also decide every direction on the exact geometry (FCL, as compare --exact does) and list false "
               "accepts and rejects; exit 1 on a false accept in conservative mode");
}

namespace {

struct MapArguments {
    std::string scene;
    std::size_t directions = 1000;
    bool hemisphere = false, conservative = false, strip = false, exact = false;
    std::vector<Vec3> extra;
    std::string oracle = "gl";
    std::optional<GlBackend> backend;
    unsigned threads = 0;
    std::optional<Counts> counts;
    std::optional<double> resolution;
    std::optional<std::string> json;
    std::vector<std::string> pictures;
};

double number(const std::string& flag, const std::string& text) {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end || errno == ERANGE || !std::isfinite(v))
        throw UsageError(flag + " " + text + ": expected a finite number");
    return v;
}

// The command line's values checked, with the messages the tests pin.
MapArguments checked(const MapCommandLine& c) {
    MapArguments a;
    a.scene = c.scene;
    a.hemisphere = c.hemisphere, a.conservative = c.conservative, a.strip = c.strip, a.exact = c.exact;
    if (const auto& t = c.directions) {
        char* end = nullptr;
        const long n = std::strtol(t->c_str(), &end, 10);
        if (t->empty() || *end || n < 1 || n > 1000000)
            throw UsageError("--directions must be a whole number from 1 to 1000000, got '" + *t + "'");
        a.directions = std::size_t(n);
    }
    for (const std::string& t : c.direction) {
        std::vector<double> xyz;
        std::stringstream in(t);
        for (std::string part; std::getline(in, part, ',');) xyz.push_back(number("--direction", part));
        if (xyz.size() != 3) throw UsageError("--direction " + t + ": expected X,Y,Z");
        const Vec3 d(xyz[0], xyz[1], xyz[2]);
        if (!(d.norm() > 1e-9)) throw UsageError("--direction " + t + ": the direction has no length");
        a.extra.push_back(d.normalized());
    }
    if (c.oracle) {
        a.oracle = *c.oracle;
        if (a.oracle != "gl" && a.oracle != "raycast") throw UsageError("--oracle must be gl or raycast");
    }
    if (const auto& t = c.backend) {
        if (*t == "osmesa") a.backend = GlBackend::osmesa;
        else if (*t == "egl") a.backend = GlBackend::egl;
        else throw UsageError("--backend must be osmesa or egl");
    }
    if (const auto& t = c.threads) {
        char* end = nullptr;
        const long n = std::strtol(t->c_str(), &end, 10);
        if (t->empty() || *end || n < 1 || n > 1024) throw UsageError("--threads must be a whole number from 1 to 1024");
        a.threads = unsigned(n);
    }
    if (const auto& t = c.counts) {
        if (*t == "full") a.counts = Counts::full;
        else if (*t == "fast") a.counts = Counts::fast;
        else throw UsageError("--counts must be full or fast");
    }
    if (const auto& t = c.resolution) {
        const double r = number("--resolution", *t);
        if (!(r > 0)) throw UsageError("--resolution must be a number above zero (metres)");
        a.resolution = r;
    }
    a.json = c.json;
    for (const std::string& t : c.out) {
        const std::string ext = fs::path(t).extension().string();
        if (ext != ".png" && ext != ".svg") throw UsageError("--out " + t + ": the picture must be a .png or .svg file");
        a.pictures.push_back(t);
    }
    if (a.backend && a.oracle != "gl") throw UsageError("--backend applies to --oracle gl only");
    if (a.threads && a.oracle != "raycast") throw UsageError("--threads applies to --oracle raycast only");
    return a;
}


}  // namespace

int cmd_map(const MapCommandLine& command_line, char** argv) {
    const MapArguments a = checked(command_line);
#if !VISACCESS_WITH_EXACT
    if (a.exact) run_exact_checker("map", argv);
#else
    (void)argv;
#endif
    World world = load_scene(a.scene);
    if (a.counts) world.settings.counts = *a.counts;
    if (a.resolution) {
        if (auto defect = grid_defect(world.workspace, *a.resolution)) throw UsageError("--resolution: " + *defect);
        world.settings.resolution = *a.resolution;
    }
    if (a.conservative && !world.settings.conservative) {
        world.settings.conservative = true;
        if (auto defect = side_erosion_defect(world)) throw UsageError(world.source + ": " + *defect);
    }
    std::vector<Vec3> directions = fibonacci_directions(a.directions, a.hemisphere);
    directions.insert(directions.end(), a.extra.begin(), a.extra.end());
    if (directions.empty()) throw UsageError("no direction to map (--hemisphere of one direction keeps none)");

    std::unique_ptr<Oracle> oracle = a.oracle == "raycast" ? make_raycast_oracle(a.threads)
                                                           : make_gl_oracle(a.backend.value_or(default_gl_backend()));
    // The stored directions' verdicts come from the analysis itself, on the same oracle.
    const Stopwatch analysis_watch;
    const AnalysisResult analysis = analyse(world, *oracle);
    const double analysis_ms = analysis_watch.elapsed_ms();

    MapOptions options;
    const bool long_map = directions.size() >= 500;
    options.progress = [&](std::size_t done, std::size_t total) {
        if (long_map && (done == total || done * 4 / total != (done - std::min(done, options.batch)) * 4 / total))
            std::fprintf(stderr, "map: %zu of %zu directions\n", done, total);
    };
    const AccessMap map = compute_access_map(world, *oracle, directions, options);
    const std::vector<StoredAccessVerdict> access = stored_access_verdicts(map, analysis);

    std::FILE* out = a.json && *a.json == "-" ? stderr : stdout;
    const MapTiming& t = map.timing;
    std::fprintf(out, "%s: target %s, %zu directions, free %.1f %% (oracle %s)\n", map.scene.c_str(), map.target.c_str(),
                 map.directions.size(), 100 * map.free_fraction(), map.oracle.c_str());
    std::fprintf(out, "  map %.1f ms (%.3f ms a direction: %zu passes, %zu queries, %zu proved free, %zu proved blocked, "
                      "%zu decided coarse); analysis %.1f ms\n",
                 t.total_ms, t.total_ms / double(map.directions.size()), t.environment_passes, t.oracle_queries,
                 t.proved_free, t.proved_blocked, t.coarse_decided, analysis_ms);
    for (const StoredAccessVerdict& v : access)
        std::fprintf(out, "  access %-10s %-9s (%llu occluded); nearest map direction %zu, %.2f deg away: %s -> %s\n",
                     v.name.c_str(), v.retrievable ? "free" : "blocked", static_cast<unsigned long long>(v.occluded_samples),
                     v.nearest, v.angle_deg, map.directions[v.nearest].retrievable ? "free" : "blocked",
                     v.agrees ? "agrees" : "DIFFERS");
    if (a.json) {
        const std::string text = map_json(map, access, a.strip).dump(1) + "\n";
        if (*a.json == "-") std::cout << text;
        else write_file_atomically(*a.json, text);
    }
    for (const std::string& p : a.pictures) {
        if (fs::path(p).extension() == ".png") write_png(p, render_map_picture(map, access));
        else write_file_atomically(p, render_map_svg(map, access));
    }

#if VISACCESS_WITH_EXACT
    if (a.exact) {
        // The exact counterpart of every direction (exact/exact_sweep.hpp), on the body the
        // oracle tested (eroded across that direction).
        const Stopwatch exact_watch;
        const auto env = exact_object_environment(world);
        QueryBodies bodies(world);
        std::size_t accepts = 0, rejects = 0;
        for (std::size_t i = 0; i < map.directions.size(); ++i) {
            const MapDirection& d = map.directions[i];
            const auto body = bodies.object_along(d.direction);
            const SweepVerdict v = env->sweep(*body, world.target_object().pose, d.direction, world.settings.contact_tolerance,
                                              SweepMethod::continuous, world.settings.resolution);
            if (d.retrievable && v.collides) {
                ++accepts;
                std::fprintf(out, "  FALSE ACCEPT  direction %zu (%.4f, %.4f, %.4f): 0 samples; exact: meets %s %.3g mm in front of a back face\n",
                             i, d.direction.x(), d.direction.y(), d.direction.z(), v.obstacle.c_str(), 1e3 * v.distance);
            } else if (!d.retrievable && !v.collides) {
                ++rejects;
                std::fprintf(out, "  false reject  direction %zu (%.4f, %.4f, %.4f): %llu samples; exact: free\n", i,
                             d.direction.x(), d.direction.y(), d.direction.z(),
                             static_cast<unsigned long long>(d.occluded_samples));
            }
        }
        std::fprintf(out, "%s: exact (FCL) over %zu directions in %.1f ms: %zu false accept(s), %zu false reject(s) (%s)\n",
                     map.scene.c_str(), map.directions.size(), exact_watch.elapsed_ms(), accepts, rejects,
                     world.settings.conservative ? "conservative" : "plain");
        if (accepts && world.settings.conservative) return 1;
    }
#endif
    return 0;
}

}  // namespace visaccess
