// visaccess-stress-thin: the thin-obstacle stress set. Scenes generated in memory from a fixed
// seed around one block on a table (scenes/thin_rod_subpixel.yaml without its rod), each
// analysed by both oracles in both modes (plain, conservative) and every query decided on
// the exact geometry too (engine/exact). Reports false accepts and false rejects per mode,
// resolution and oracle, and the plain mode's miss rate against the obstacle's thickness
// (a table and an SVG plot). Exit 1 when conservative mode accepts anything the exact
// geometry blocks, or either mode blocks a resting or sliding contact (mat, wall, slot) that
// the exact geometry and the documented rule keep free.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "visaccess/analysis/analysis.hpp"
#include "bench_options.hpp"
#include "visaccess/compare/result_diff.hpp"
#include "visaccess/core/error.hpp"
#include "visaccess/core/pose.hpp"
#include "visaccess/exact/query_judge.hpp"
#include "visaccess/io/scene_loader.hpp"
#include "visaccess/oracle/gl/gl_oracle.hpp"
#include "visaccess/oracle/raycast/raycast_oracle.hpp"
#include "fcl_methods.hpp"
#include "fcl_peer.hpp"

using namespace visaccess;
namespace fs = std::filesystem;

namespace {

const char* description = R"(Generates thin obstacles around a 6 x 6 x 8 cm block lifted off a table (access -z), from 0.05
to 2 pixels thick at random sub-pixel offsets and angles, at resolutions 0.5, 1 and 2 mm:
  rod      a long rod above the block, across its way out
  (rods, plates and needles: half along a grid axis, half turned by a random angle)
  plate    a thin upright plate above the block, across its way out
  needle   a short needle above the block, wholly inside its silhouette
  finger   a rod beside the block in a finger's way down (the block itself is free)
  mat      a thin mat under the block, its top within the contact tolerance of the block's
           bottom (a resting contact: must stay free in both modes)
  side     a rod on the table beside the block, 0.2 to 3 pixels from it (exact: free)
  wall     a wall the block slides along as it is lifted: its face from s/4 outside the
           block's side to s/3 inside it, at a random sub-pixel offset, tilted by up to
           1 mrad, with side_tolerance s = 3 pixels (exact, eroded by s: free)
  slot     two such walls, on opposite sides of the block (exact: free)
(wall and slot must stay free in both modes: the conservative rule keeps a gap of more than a
pixel square's diagonal between the eroded block and the environment free.)
Each scene is analysed by the GL oracle and the ray caster, plain and conservative, and every
query they make is decided on the exact geometry. Writes thin_stress.svg (the plain mode's
miss rate against thickness) and thin_stress.txt into DIR (default build/stress-thin).
--quick: 1 mm only, 4 scenes per kind (the ctest subset). Default 24 per kind.
)";

struct Rng {
    std::mt19937_64 engine;  // its output is fixed by the standard: the same scenes everywhere
    double uniform(double lo, double hi) { return lo + (hi - lo) * double(engine() >> 11) * 0x1.0p-53; }
};

enum class Kind { rod, plate, needle, finger, mat, side, wall, slot };
constexpr std::array<Kind, 8> kinds{Kind::rod, Kind::plate,  Kind::needle, Kind::finger,
                                    Kind::mat, Kind::side, Kind::wall,   Kind::slot};
// The kinds the exact geometry keeps free that the conservative rule must keep free too.
bool contact_kind(Kind k) { return k == Kind::mat || k == Kind::wall || k == Kind::slot; }
const char* kind_name(Kind k) {
    switch (k) {
    case Kind::rod: return "rod";
    case Kind::plate: return "plate";
    case Kind::needle: return "needle";
    case Kind::finger: return "finger";
    case Kind::mat: return "mat";
    case Kind::side: return "side";
    case Kind::wall: return "wall";
    case Kind::slot: return "slot";
    }
    return "?";
}

struct Case {
    Kind kind;
    double thickness_px;  // obstacle thickness in pixels
    bool aligned;         // its long side along a grid axis
    std::vector<TriangleMesh> obstacles;
    std::optional<double> side_tolerance;  // the scene's, where the kind sets one
};

// A box of `size` turned by `yaw` about z and centred on `centre`.
TriangleMesh placed_box(const Vec3& size, double yaw, const Vec3& centre) {
    return make_box(size).transformed(make_pose(centre, quaternion_from_rpy(0, 0, yaw)));
}

// The block: |x|, |y| <= 0.03, z in [0, 0.08]; the fingers come down at |y| in [0.045, 0.055].
Case make_case(Kind kind, double res, Rng& rng) {
    const double px = rng.uniform(0.05, 2.0), th = px * res;
    const double offset = rng.uniform(-3.0, 3.0) * res;  // sub-pixel offset from the block's centre line
    const double yaw = rng.uniform(0, 1) < 0.5 ? 0.0 : rng.uniform(0, M_PI);
    const double tol = 0.0005;
    Case c{kind, px, yaw == 0.0, {}, std::nullopt};
    // A wall of the block's height and more, along a side (axis 0: x, 1: y; sign: which),
    // its inner face `intrusion` metres inside the block's face (negative: outside), tilted
    // about the side's long axis by up to 1 mrad either way.
    const auto wall_along = [&](int axis, double sign, double s) {
        const double intrusion = rng.uniform(-0.25, 1.0 / 3.0) * s, tilt = rng.uniform(-0.001, 0.001);
        const double t = 0.01, face = 0.03 - intrusion;  // the block's half width is 0.03
        const Vec3 size = axis == 0 ? Vec3(t, 0.12, 0.16) : Vec3(0.12, t, 0.16);
        Vec3 centre = Vec3(0, 0, 0.08);
        centre[axis] = sign * (face + t / 2);
        const Eigen::Quaterniond q = axis == 0 ? quaternion_from_rpy(0, tilt, 0) : quaternion_from_rpy(tilt, 0, 0);
        // Turned about the wall's inner face's centre line at mid-height: the face leans by at
        // most 1 mrad * 8 cm = 0.08 mm at the block's top and bottom.
        Vec3 pivot = Vec3(0, 0, 0.04);
        pivot[axis] = sign * face;
        return make_box(size).transformed(make_pose(pivot + q * (centre - pivot), q));
    };
    switch (kind) {
    case Kind::rod:
        c.obstacles = {placed_box({th, 0.20, th}, yaw, {offset, rng.uniform(-0.01, 0.01), rng.uniform(0.10, 0.20)})};
        break;
    case Kind::plate:
        c.obstacles = {placed_box({th, 0.20, 0.03}, yaw, {offset, rng.uniform(-0.01, 0.01), rng.uniform(0.11, 0.20)})};
        break;
    case Kind::needle:
        c.obstacles = {placed_box({th, rng.uniform(0.01, 0.03), th}, yaw,
                                  {rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01), rng.uniform(0.10, 0.20)})};
        break;
    case Kind::finger:  // along x, under the +y finger's path, clear of the block
        c.aligned = true;
        c.obstacles = {placed_box({0.10, th, th}, 0.0, {rng.uniform(-0.005, 0.005), 0.05 + rng.uniform(-0.003, 0.003),
                                                        rng.uniform(0.03, 0.07)})};
        break;
    case Kind::mat:  // top at z = e, |e| <= 0.3 tolerance: into the block's bottom or below it
        c.obstacles = {make_box({0.20, 0.20, th}, {0, 0, rng.uniform(-0.3, 0.3) * tol - th / 2})};
        break;
    case Kind::side:  // resting on the table, parallel to the block's +x side, 0.2 to 3 pixels away
        c.obstacles = {make_box({th, 0.10, th}, {0.03 + rng.uniform(0.2, 3.0) * res + th / 2, 0, th / 2})};
        break;
    case Kind::wall:  // x sides only: the fingers come down along y (at |y| in [0.045, 0.055])
        c.side_tolerance = 3 * res;
        c.obstacles = {wall_along(0, rng.uniform(0, 1) < 0.5 ? 1.0 : -1.0, *c.side_tolerance)};
        break;
    case Kind::slot:
        c.side_tolerance = 3 * res;
        c.obstacles = {wall_along(0, 1.0, *c.side_tolerance), wall_along(0, -1.0, *c.side_tolerance)};
        break;
    }
    return c;
}

struct Tally {
    std::size_t scenes = 0, queries = 0, false_accepts = 0, false_rejects = 0;
};

// Plain-mode misses by thickness: [bin] -> (blocked object queries, missed).
constexpr int kBins = 10;  // 0.2 pixel each, 0 to 2 pixels
using MissCurve = std::array<std::pair<std::size_t, std::size_t>, kBins>;

struct Run {
    std::string oracle;
    bool conservative;
};

// Keyed by (resolution, oracle, aligned).
using MissCurves = std::map<std::tuple<double, std::string, bool>, MissCurve>;

// The GL oracle's curves (the ray caster's are in the table): one colour per resolution,
// solid for obstacles along a grid axis, dashed for turned ones.
std::string svg_plot(const MissCurves& curves) {
    const double w = 640, h = 400, left = 70, right = 170, top = 40, bottom = 60;
    const double pw = w - left - right, ph = h - top - bottom;
    const auto sx = [&](double px) { return left + pw * px / 2.0; };
    const auto sy = [&](double rate) { return top + ph * (1.0 - rate); };
    std::ostringstream s;
    s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    s << "<text x=\"" << left << "\" y=\"24\" font-size=\"14\">Plain mode (GL): blocked object sweeps reported free</text>\n";
    for (int k = 0; k <= 10; ++k) {  // grid and ticks
        const double px = 0.2 * k, rate = 0.1 * k;
        s << "<line x1=\"" << sx(px) << "\" y1=\"" << top << "\" x2=\"" << sx(px) << "\" y2=\"" << top + ph
          << "\" stroke=\"#eee\"/>\n<text x=\"" << sx(px) << "\" y=\"" << top + ph + 16 << "\" text-anchor=\"middle\">"
          << px << "</text>\n";
        s << "<line x1=\"" << left << "\" y1=\"" << sy(rate) << "\" x2=\"" << left + pw << "\" y2=\"" << sy(rate)
          << "\" stroke=\"#eee\"/>\n<text x=\"" << left - 6 << "\" y=\"" << sy(rate) + 4 << "\" text-anchor=\"end\">"
          << 10 * k << "</text>\n";
    }
    s << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << pw << "\" height=\"" << ph
      << "\" fill=\"none\" stroke=\"black\"/>\n";
    s << "<text x=\"" << left + pw / 2 << "\" y=\"" << h - 20 << "\" text-anchor=\"middle\">obstacle thickness (pixels)</text>\n";
    s << "<text transform=\"translate(20," << top + ph / 2 << ") rotate(-90)\" text-anchor=\"middle\">miss rate (%)</text>\n";
    const char* colours[] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd"};
    int line = 0;
    std::map<double, int> colour_of;
    for (const auto& [key, curve] : curves) {
        const auto& [res, oracle, aligned] = key;
        if (oracle != "gl") continue;
        const char* colour = colours[colour_of.try_emplace(res, int(colour_of.size())).first->second % 4];
        const bool dashed = !aligned;
        std::ostringstream points;
        for (int b = 0; b < kBins; ++b)
            if (curve[b].first > 0)
                points << sx(0.2 * b + 0.1) << "," << sy(double(curve[b].second) / double(curve[b].first)) << " ";
        s << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\"" << (dashed ? " stroke-dasharray=\"6,4\"" : "")
          << " points=\"" << points.str() << "\"/>\n";
        const double ly = top + 14 + 18 * line;
        s << "<line x1=\"" << left + pw + 12 << "\" y1=\"" << ly << "\" x2=\"" << left + pw + 40 << "\" y2=\"" << ly
          << "\" stroke=\"" << colour << "\" stroke-width=\"2\"" << (dashed ? " stroke-dasharray=\"6,4\"" : "") << "/>\n";
        s << "<text x=\"" << left + pw + 46 << "\" y=\"" << ly + 4 << "\">" << res * 1e3 << " mm, "
          << (aligned ? "aligned" : "turned") << "</text>\n";
        ++line;
    }
    s << "</svg>\n";
    return s.str();
}

int run(int argc, char** argv) {
    bool quick = false;
    int per_kind = 24;
    std::uint64_t seed = 10;
    fs::path out = fs::path(VISACCESS_BINARY_DIR) / "stress-thin";
    CLI::App app(description, bench::program_name(argc, argv));
    app.add_flag("--quick", quick, "1 mm only, at most 4 scenes a kind");
    bench::add_whole_number(app, "--per-kind", per_kind, 1, 10000, "scenes per kind and resolution");
    app.add_option("--seed", seed, "the generator's seed (default 10)")->type_name("S");
    app.add_option("--out", out, "where thin_stress.txt and .svg go (default build/stress-thin)")->type_name("DIR");
    if (!bench::parse_command_line(app, argc, argv)) return 0;
    if (quick) per_kind = std::min(per_kind, 4);
    const std::vector<double> resolutions = quick ? std::vector<double>{0.001} : std::vector<double>{0.0005, 0.001, 0.002};

    World base = load_scene(fs::path(VISACCESS_SOURCE_DIR) / "scenes" / "thin_rod_subpixel.yaml");
    base.obstacles.clear();
    auto gl = make_gl_oracle(default_gl_backend());
    auto raycast = make_raycast_oracle(0);
    const std::vector<Run> runs{{"gl", false}, {"raycast", false}, {"gl", true}, {"raycast", true}};

    std::map<std::tuple<double, bool, std::string, Kind>, Tally> tallies;
    // FCL as its users call it (fcl_methods.hpp) and the FCL peer's discrete poses, on the
    // plain-mode scenes, against the same exact check: keyed by (resolution, column, kind).
    std::vector<std::pair<std::string, std::unique_ptr<Oracle>>> fcl_columns;
    for (const bench::FclUserMethod m : bench::fcl_user_methods)
        fcl_columns.emplace_back(bench::method_key(m), std::make_unique<bench::FclUserOracle>(m));
    fcl_columns.emplace_back("fcl_discrete", std::make_unique<bench::FclPeerOracle>(SweepMethod::discrete));
    std::map<std::tuple<double, std::string, Kind>, Tally> fcl_tallies;
    MissCurves misses;
    std::size_t conservative_accepts = 0, conservative_contact_rejects = 0, plain_contact_rejects = 0;
    std::size_t fast_runs = 0, fast_coarse = 0, fast_proved = 0, fast_differences = 0;
    Rng rng{std::mt19937_64(seed)};
    for (const double res : resolutions) {
        for (const Kind kind : kinds) {
            for (int n = 0; n < per_kind; ++n) {
                const Case c = make_case(kind, res, rng);
                World scene = base;
                scene.settings.resolution = res;
                scene.settings.side_tolerance = c.side_tolerance;
                scene.obstacles.insert(scene.obstacles.end(), c.obstacles.begin(), c.obstacles.end());
                // One judge per mode: the side tolerance's default follows the mode.
                std::map<bool, World> worlds;
                std::map<bool, std::unique_ptr<QueryJudge>> judges;
                for (const bool conservative : {false, true}) {
                    World& w = worlds[conservative] = scene;
                    w.settings.conservative = conservative;
                    seal_meshes(w);  // a copied world's meshes start unsealed (world.hpp)
                    judges[conservative] = std::make_unique<QueryJudge>(w, SweepMethod::continuous);
                }
                for (const auto& [key, oracle] : fcl_columns) {
                    const bench::MethodMisses m = bench::misses_against_exact(worlds[false], *oracle);
                    Tally& t = fcl_tallies[{res, key, kind}];
                    ++t.scenes;
                    t.queries += m.queries, t.false_accepts += m.false_accepts, t.false_rejects += m.false_rejects;
                }
                for (const Run& r : runs) {
                    World& world = worlds[r.conservative];
                    QueryJudge& judge = *judges[r.conservative];
                    Tally& t = tallies[{res, r.conservative, r.oracle, kind}];
                    ++t.scenes;
                    AnalysisOptions options;
                    options.observer = [&](const QueryId& id, const View&, std::uint64_t occluded, const QueryPicture*) {
                        const SweepVerdict& exact = judge.verdict(id);
                        const ExactAgreement a = judge_query(occluded, exact);
                        ++t.queries;
                        t.false_accepts += a == ExactAgreement::false_accept;
                        t.false_rejects += a == ExactAgreement::false_reject;
                        if (r.conservative && a == ExactAgreement::false_accept) {
                            ++conservative_accepts;
                            std::fprintf(stderr, "conservative false accept: %s %g mm, %.2f px, %s %s%s (exact: %s)\n",
                                         kind_name(kind), res * 1e3, c.thickness_px, r.oracle.c_str(), id.body.c_str(),
                                         id.sample ? (" sample " + std::to_string(*id.sample)).c_str() : "",
                                         exact.obstacle.c_str());
                        }
                        if (contact_kind(kind) && occluded > 0) {
                            ++(r.conservative ? conservative_contact_rejects : plain_contact_rejects);
                            std::fprintf(stderr, "%s rejected a contact: %s %g mm, %s %s%s (%llu samples)\n",
                                         r.conservative ? "conservative" : "plain", kind_name(kind), res * 1e3,
                                         r.oracle.c_str(), id.body.c_str(),
                                         id.sample ? (" sample " + std::to_string(*id.sample)).c_str() : "",
                                         static_cast<unsigned long long>(occluded));
                        }
                        if (!r.conservative && id.body == "object" && exact.collides) {
                            auto& bin = misses[{res, r.oracle, c.aligned}][std::min(kBins - 1, static_cast<int>(c.thickness_px / 0.2))];
                            ++bin.first;
                            bin.second += occluded == 0;
                        }
                    };
                    Oracle& oracle = r.oracle == "gl" ? *gl : *raycast;
                    analyse(world, oracle, options);
                    // Fast counts (analysis.counts) must give the verdicts of full counts. At a
                    // third of the resolution, where the regions are large enough for the coarse
                    // grid, whose centres then fall on the obstacles' scale of the original grid.
                    World finer = world;
                    finer.settings.resolution = res / coarse_factor;
                    seal_meshes(finer);
                    const AnalysisResult full = analyse(finer, oracle);
                    finer.settings.counts = Counts::fast;
                    const AnalysisResult fast = analyse(finer, oracle);
                    ++fast_runs;
                    for (const DirectionResult& d : fast.directions) {
                        fast_coarse += d.object_coarse;
                        fast_proved += d.object_proved;
                        for (const GripperTrial& g : d.gripper) fast_coarse += g.coarse;
                    }
                    for (const std::string& l : diff_results(full, fast, verdicts_only)) {
                        ++fast_differences;
                        std::fprintf(stderr, "fast counts differ: %s %g mm, %.2f px, %s %s: %s\n", kind_name(kind), res * 1e3,
                                     c.thickness_px, r.oracle.c_str(), r.conservative ? "conservative" : "plain", l.c_str());
                    }
                }
            }
        }
    }

    std::ostringstream table;
    table << "thin-obstacle stress set: seed " << seed << ", " << per_kind << " scenes per kind and resolution\n";
    table << "false accepts / false rejects over all queries (exact geometry: continuous sweeps, FCL GST_INDEP)\n\n";
    char line[256];
    std::snprintf(line, sizeof line, "%-6s %-13s %-8s", "res mm", "mode", "oracle");
    table << line;
    for (const Kind k : kinds) {
        std::snprintf(line, sizeof line, " %13s", kind_name(k));
        table << line;
    }
    table << "   queries  FA  FR\n";
    for (const double res : resolutions)
        for (const bool conservative : {false, true})
            for (const std::string oracle : {"gl", "raycast"}) {
                std::snprintf(line, sizeof line, "%-6g %-13s %-8s", res * 1e3, conservative ? "conservative" : "plain", oracle.c_str());
                table << line;
                Tally all;
                for (const Kind k : kinds) {
                    const Tally& t = tallies[{res, conservative, oracle, k}];
                    std::snprintf(line, sizeof line, " %6zu / %4zu", t.false_accepts, t.false_rejects);
                    table << line;
                    all.queries += t.queries, all.false_accepts += t.false_accepts, all.false_rejects += t.false_rejects;
                }
                std::snprintf(line, sizeof line, " %9zu %3zu %3zu\n", all.queries, all.false_accepts, all.false_rejects);
                table << line;
            }
    table << "\nFCL as its users call it (bench/fcl_methods.hpp) and the FCL peer's discrete poses (fcl_discrete), "
             "plain-mode scenes: false accepts / false rejects against the same exact check\n";
    std::snprintf(line, sizeof line, "%-6s %-22s", "res mm", "FCL column");
    table << line;
    for (const Kind k : kinds) {
        std::snprintf(line, sizeof line, " %13s", kind_name(k));
        table << line;
    }
    table << "   queries  FA  FR\n";
    for (const double res : resolutions)
        for (const auto& [key, oracle] : fcl_columns) {
            std::snprintf(line, sizeof line, "%-6g %-22s", res * 1e3, key.c_str());
            table << line;
            Tally all;
            for (const Kind k : kinds) {
                const Tally& t = fcl_tallies[{res, key, k}];
                std::snprintf(line, sizeof line, " %6zu / %4zu", t.false_accepts, t.false_rejects);
                table << line;
                all.queries += t.queries, all.false_accepts += t.false_accepts, all.false_rejects += t.false_rejects;
            }
            std::snprintf(line, sizeof line, " %9zu %3zu %3zu\n", all.queries, all.false_accepts, all.false_rejects);
            table << line;
        }
    table << "\nplain mode miss rate of blocked object sweeps by thickness (missed / blocked)\n";
    std::snprintf(line, sizeof line, "%-6s %-8s %-8s", "res mm", "oracle", "obstacle");
    table << line;
    for (int b = 0; b < kBins; ++b) {
        std::snprintf(line, sizeof line, "   %.1f-%.1f", 0.2 * b, 0.2 * (b + 1));
        table << line;
    }
    table << "\n";
    for (const auto& [key, curve] : misses) {
        std::snprintf(line, sizeof line, "%-6g %-8s %-8s", std::get<0>(key) * 1e3, std::get<1>(key).c_str(),
                      std::get<2>(key) ? "aligned" : "turned");
        table << line;
        for (const auto& [blocked, missed] : curve) {
            std::snprintf(line, sizeof line, " %9s", (std::to_string(missed) + "/" + std::to_string(blocked)).c_str());
            table << line;
        }
        table << "\n";
    }
    std::snprintf(line, sizeof line,
                  "\nconservative: %zu false accepts; rejected contacts (mat, wall, slot): %zu conservative, %zu plain\n",
                  conservative_accepts, conservative_contact_rejects, plain_contact_rejects);
    table << line;
    std::snprintf(line, sizeof line,
                  "fast counts (at a third of each resolution): %zu analyses, full and fast, %zu counts decided on "
                  "the coarse grid, %zu objects proved blocked on the CPU, %zu verdict differences\n",
                  fast_runs, fast_coarse, fast_proved, fast_differences);
    table << line;
    std::printf("%s", table.str().c_str());
    fs::create_directories(out);
    std::ofstream(out / "thin_stress.txt") << table.str();
    std::ofstream(out / "thin_stress.svg") << svg_plot(misses);
    std::printf("wrote %s and %s\n", (out / "thin_stress.txt").c_str(), (out / "thin_stress.svg").c_str());
    return conservative_accepts || conservative_contact_rejects || plain_contact_rejects || fast_differences ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (...) {
        return report_current_error("visaccess-stress-thin");
    }
}
