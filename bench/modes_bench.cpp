// visaccess-bench-modes: paper VII-C's claims and Table I's quality row, measured as ratios
// in one run on one machine, on both oracles:
//   far vs near        the paper: far ~50 % faster than near on average
//   top-first vs centre (far mode) the paper: up to 90 % faster where the top samples are free
//   quality            Table I: accessibility test 13 ms without quality measuring, 20 ms with
// Each variant of a scene is analysed from one loaded world, interleaved run by run so that
// all see the same machine noise; medians are reported. Timings are never asserted.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "visaccess/analysis/analysis.hpp"
#include "visaccess/compare/result_diff.hpp"
#include "bench_options.hpp"
#include "visaccess/core/error.hpp"
#include "visaccess/io/scene_loader.hpp"
#include "visaccess/oracle/gl/gl_oracle.hpp"
#include "visaccess/oracle/raycast/raycast_oracle.hpp"

using namespace visaccess;
namespace fs = std::filesystem;

namespace {

const char* description = R"(Times the analysis of each scene (default: every bundled fixture) in four variants, on the
GL oracle and on the Embree ray caster: near and far mode (the scene's contact order), and
in far mode the centre and top-first contact orders. Then, with quality off and on (paper
Table I), the paper fixture, quality_fig9 and quality_collar (or the one --quality SCENE).
Medians of N runs (default 9) after one warm-up run, variants interleaved. Prints per
scene and on average the time saved, beside the paper's figures. Each variant's GL and ray-cast answers must
agree (oracle-agreement and one-pixel tolerances); any difference exits 1.
)";

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

struct Variant {
    const char* name;
    Mode mode;
    std::optional<ContactOrder> order;  // nullopt: the scene's own
    std::optional<bool> quality;        // nullopt: the scene's own
};

// Per oracle (gl, raycast) and variant: the median analysis time, and the work done (the
// same on every run and machine: what the timings are noisy measures of).
struct Timings {
    std::vector<double> ms[2];
    std::vector<std::size_t> queries[2], passes[2];
};

// Times each variant of `loaded` on both oracles; nullopt, after printing the differences,
// when the oracles' answers differ.
std::optional<Timings> time_variants(const World& loaded, const std::vector<Variant>& variants, Oracle* const (&oracles)[2],
                                     int repeat) {
    std::vector<World> worlds;
    for (const Variant& v : variants) {
        World w = loaded;
        seal_meshes(w);  // a copied world's meshes start unsealed (world.hpp)
        w.settings.mode = v.mode;
        if (v.order) w.settings.contact_order = *v.order;
        if (v.quality) w.settings.quality = *v.quality;
        worlds.push_back(std::move(w));
    }
    std::vector<std::vector<double>> samples[2];
    for (auto& s : samples) s.assign(variants.size(), {});
    Timings t;
    for (int o = 0; o < 2; ++o) t.queries[o].assign(variants.size(), 0), t.passes[o].assign(variants.size(), 0);
    for (int run = -1; run < repeat; ++run) {
        for (std::size_t i = 0; i < variants.size(); ++i) {
            AnalysisResult r[2];
            for (int o = 0; o < 2; ++o) {
                r[o] = analyse(worlds[i], *oracles[o]);
                if (run >= 0) samples[o][i].push_back(r[o].timing.analysis_ms);
                t.queries[o][i] = r[o].timing.queries;
                t.passes[o][i] = r[o].timing.environment_passes;
            }
            if (run > -1) continue;
            // Timings of wrong answers are worth nothing: checked on the warm-up run.
            const auto lines = diff_results(r[0], r[1], oracle_agreement, one_pixel);
            if (!lines.empty()) {
                std::printf("%s (%s): GL and ray-cast answers differ, no timings reported:\n", loaded.name.c_str(), variants[i].name);
                for (const auto& l : lines) std::printf("  %s\n", l.c_str());
                return std::nullopt;
            }
        }
    }
    for (int o = 0; o < 2; ++o)
        for (const auto& s : samples[o]) t.ms[o].push_back(median(s));
    return t;
}

double saving(double slow, double fast) { return 100 * (1 - fast / slow); }

double mean(const std::vector<double>& v) {
    double sum = 0;
    for (double x : v) sum += x;
    return v.empty() ? 0 : sum / static_cast<double>(v.size());
}

}  // namespace

int main(int argc, char** argv) try {
    int repeat = 9;
    GlBackend backend = default_gl_backend();
    const std::string bundled = std::string(VISACCESS_SOURCE_DIR) + "/scenes/";
    std::vector<std::string> quality_scenes = {bundled + "paper_cereal_box.yaml", bundled + "quality_fig9.yaml",
                                               bundled + "quality_collar.yaml"};
    std::vector<std::string> scenes;
    CLI::App app(description, bench::program_name(argc, argv));
    bench::add_repeat(app, repeat, 100000);
    bench::add_backend(app, backend);
    app.add_option_function<std::string>("--quality", [&](const std::string& s) { quality_scenes = {s}; },
                                         "time quality off and on on this scene alone (default: the paper fixture, "
                                         "quality_fig9 and quality_collar)")
        ->type_name("SCENE");
    app.add_option("SCENE", scenes, "scene files (default: every bundled fixture)");
    if (!bench::parse_command_line(app, argc, argv)) return 0;
    if (scenes.empty()) {
        for (const auto& e : fs::directory_iterator(bundled))
            if (e.path().extension() == ".yaml") scenes.push_back(e.path().string());
        std::sort(scenes.begin(), scenes.end());
    }
    auto gl = make_gl_oracle(backend);
    auto rc = make_raycast_oracle();
    Oracle* const oracles[2] = {gl.get(), rc.get()};
    const char* oracle_names[2] = {"gl", "raycast"};
    std::printf("GL: %s; ray caster: Embree 3; medians of %d interleaved runs after one warm-up\n\n",
                gl->renderer().c_str(), repeat);

    // Paper VII-C. Far and near keep the scene's contact order; the two orders run in far mode.
    const std::vector<Variant> modes = {{"near", Mode::near, std::nullopt, std::nullopt},
                                        {"far", Mode::far, std::nullopt, std::nullopt},
                                        {"far+center", Mode::far, ContactOrder::center, std::nullopt},
                                        {"far+top", Mode::far, ContactOrder::top, std::nullopt}};
    std::printf("%-30s %-8s %8s %8s %7s   %9s %9s %7s   %s\n", "scene", "oracle", "near", "far", "saved",
                "center", "top", "saved", "passes+queries near/far, center/top");
    std::vector<double> far_saving[2], top_saving[2], far_work[2], top_work[2];
    int disagreeing = 0;
    for (const std::string& path : scenes) {
        const World world = load_scene(path);
        const auto t = time_variants(world, modes, oracles, repeat);
        if (!t) {
            ++disagreeing;
            continue;
        }
        for (int o = 0; o < 2; ++o) {
            const std::vector<double>& ms = t->ms[o];
            far_saving[o].push_back(saving(ms[0], ms[1]));
            top_saving[o].push_back(saving(ms[2], ms[3]));
            const auto work = [&](std::size_t i) { return t->passes[o][i] + t->queries[o][i]; };
            far_work[o].push_back(saving(static_cast<double>(work(0)), static_cast<double>(work(1))));
            top_work[o].push_back(saving(static_cast<double>(work(2)), static_cast<double>(work(3))));
            std::printf("%-30s %-8s %8.2f %8.2f %6.1f%%   %9.2f %9.2f %6.1f%%   %zu/%zu, %zu/%zu\n", world.name.c_str(),
                        oracle_names[o], ms[0], ms[1], far_saving[o].back(), ms[2], ms[3], top_saving[o].back(), work(0),
                        work(1), work(2), work(3));
        }
    }
    std::printf("\n%-39s %-8s %12s %14s %14s %14s\n", "paper VII-C, time saved", "oracle", "mean", "best scene", "paper",
                "work, mean");
    const auto best = [](const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); };
    for (int o = 0; o < 2; ++o) {
        if (far_saving[o].empty()) continue;
        std::printf("%-39s %-8s %11.1f%% %13.1f%% %14s %13.1f%%\n", "far instead of near", oracle_names[o],
                    mean(far_saving[o]), best(far_saving[o]), "~50% (mean)", mean(far_work[o]));
        std::printf("%-39s %-8s %11.1f%% %13.1f%% %14s %13.1f%%\n", "top-first instead of centre (far mode)",
                    oracle_names[o], mean(top_saving[o]), best(top_saving[o]), "up to 90%", mean(top_work[o]));
    }

    // Table I: the accessibility test without and with quality measuring, on the paper
    // fixture (every top sample free at its contact point: nothing to bisect) and on the
    // fixtures whose grippers need stand-offs.
    std::printf("\nTable I, accessibility test           without quality   with quality   ratio   queries\n");
    std::printf("  %-34s %14s %14s %7s\n", "paper (Pentium 4, GeForce 6600GT)", "13 ms", "20 ms", "1.54");
    for (const std::string& path : quality_scenes) {
        const World world = load_scene(path);
        const std::vector<Variant> quality = {{"quality off", world.settings.mode, std::nullopt, false},
                                              {"quality on", world.settings.mode, std::nullopt, true}};
        const auto t = time_variants(world, quality, oracles, repeat);
        if (!t) {
            ++disagreeing;
            continue;
        }
        for (int o = 0; o < 2; ++o)
            std::printf("  %-34s %11.2f ms %11.2f ms %7.2f   %zu / %zu\n", (world.name + " " + oracle_names[o]).c_str(),
                        t->ms[o][0], t->ms[o][1], t->ms[o][1] / t->ms[o][0], t->queries[o][0], t->queries[o][1]);
    }
    if (disagreeing) {
        std::printf("%d scene(s) with answers that differ between the oracles\n", disagreeing);
        return 1;
    }
    return 0;
} catch (...) {
    return report_current_error("visaccess-bench-modes");
}
