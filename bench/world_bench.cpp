// visaccess-bench-world: the world model from range data (paper III) measured, as ratios in
// one run on one machine: point-cloud loading, octree construction (the paper: 60 ms),
// plane extraction (the paper: 19 ms), the GL analysis against the number of emitted cells,
// what cells outside every sweep cost, and GL against the ray caster on a point-cloud scene.
// Every cloud is generated here from a fixed seed. Timings are reported, never asserted.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "visaccess/analysis/analysis.hpp"
#include "bench_scenes.hpp"
#include "visaccess/core/error.hpp"
#include "bench_options.hpp"
#include "visaccess/core/timers.hpp"
#include "visaccess/io/point_cloud.hpp"
#include "visaccess/io/scene_loader.hpp"
#include "visaccess/oracle/cell_selection.hpp"
#include "visaccess/oracle/gl/gl_oracle.hpp"
#include "visaccess/oracle/raycast/raycast_oracle.hpp"
#include "visaccess/world/capture.hpp"
#include "visaccess/world/octree.hpp"
#include "pcd_binary_twin.hpp"

using namespace visaccess;
using namespace visaccess::bench;
namespace fs = std::filesystem;

namespace {

const char* description = R"(Measures the world model from range data with generated clouds (fixed seeds):
  load      a 3M-point binary PLY read
  octree    300k points into the multi-resolution octree, at 4 mm and at 1 mm (paper: 60 ms)
  planes    RANSAC plane extraction on 300k points, 2 planes (paper: 19 ms)
  cells     GL analysis of the paper fixture against emitted cells (1k to 1M)
  outside   the same analysis with 3x the points placed where no sweep passes (goal: <= 1.3x)
  raycast   GL against the ray caster on the paper fixture with about 100k points (goal: GL >= 10x faster)
  real      the real Kinect capture of scenes/real_milk_carton.yaml (PCL's binary_compressed PCD, 241k finite
            points of 307k): its file read compressed against the same file re-encoded as DATA binary
            (goal: <= 1.5x), and the capture pipeline's plane extraction and octree against a third of
            the paper's figures (goals: <= 19 / 3 and <= 60 / 3 ms)
Medians of N runs (default 5) after a warm-up, interleaved where two things are compared.
--quick runs fewer sizes and repeats. The paper scene defaults to scenes/paper_cereal_box.yaml.
)";

double median(std::vector<double> v) { return summarize(std::move(v)).median; }

template <class F>
double median_ms(int repeat, F&& f) { return measure({1, repeat}, f).summary().median; }

// Share of the emitted cells that no view of the analysis draws.
double share_outside(const World& w) {
    if (!w.cells || w.cells->empty()) return 0.0;
    const CellSelector selector(*w.cells);
    std::vector<bool> drawn(w.cells->cells.size(), false);
    for (const AccessInstance& a : w.target_object().access) {
        const CellSelection s = selector.select(access_view(w, a), world_clip(w));
        for (const auto* list : {&s.inside_clip, &s.straddling})
            for (const std::uint32_t i : *list) drawn[i] = true;
    }
    return 1.0 - double(std::count(drawn.begin(), drawn.end(), true)) / double(drawn.size());
}

// `compressed` re-encoded as DATA binary (engine/tests/pcd_binary_twin.hpp), written to `binary`.
void write_binary_twin(const fs::path& compressed, const fs::path& binary) {
    std::ifstream in(compressed, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(binary, std::ios::binary) << visaccess::test::pcd_binary_twin(bytes).file;
}

}  // namespace

int main(int argc, char** argv) try {
    const auto options = parse_paper_bench_options(
        argc, argv, description, (fs::path(VISACCESS_SOURCE_DIR) / "scenes" / "paper_cereal_box.yaml").string());
    if (!options) return 0;
    int repeat = options->repeat;
    const bool quick = options->quick;
    const std::string& scene = options->scene;
    if (quick) repeat = std::min(repeat, 3);
    const World paper = load_scene(scene);
    auto gl = make_gl_oracle(default_gl_backend());
    auto rc = make_raycast_oracle();
    std::printf("GL: %s; ray caster: Embree 3; medians of %d runs after a warm-up; all times in ms\n\n",
                gl->renderer().c_str(), repeat);

    {  // load
        const std::size_t n = quick ? 1'000'000 : 3'000'000;
        const fs::path file = fs::temp_directory_path() / "visaccess-bench-world-cloud.ply";
        write_ply_points(file, clutter_points(n, {-0.3, -0.3, 0}, {0.3, 0.3, 0.5}, 1));
        const double ms = median_ms(repeat, [&] { read_point_cloud(file, {scene, 0, 0}); });
        std::printf("load     %zu-point binary PLY (%.1f MB): %.1f ms\n", n, double(fs::file_size(file)) / 1e6, ms);
        fs::remove(file);
    }
    {  // octree
        const auto pts = clutter_points(300'000, {-0.3, -0.3, 0}, {0.3, 0.3, 0.5}, 2);
        for (const double res : {0.004, 0.001}) {
            std::size_t cells = 0;
            const double ms = median_ms(repeat, [&] {
                cells = build_octree_cells(pts, octree_levels(res), {0, 0, 0.15}, paper.workspace).cells.size();
            });
            std::printf("octree   300k points at %.0f mm (levels x1 within 0.10 m, x2 within 0.25 m, x4 beyond): "
                        "%.1f ms, %zu cells   (paper: 60 ms)\n", res * 1e3, ms, cells);
        }
    }
    {  // planes
        SplitMix64 rng{3};
        std::vector<Vec3> pts;
        for (int i = 0; i < 180'000; ++i) pts.emplace_back(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.001, 0.001));
        for (int i = 0; i < 60'000; ++i) pts.emplace_back(rng.uniform(-0.3, 0.3), 0.3 + rng.uniform(-0.001, 0.001), rng.uniform(0, 0.5));
        const auto clutter = clutter_points(60'000, {-0.2, -0.2, 0.01}, {0.2, 0.2, 0.3}, 4);
        pts.insert(pts.end(), clutter.begin(), clutter.end());
        PlaneExtractionSettings s;
        s.max = 2;
        s.distance = 0.004;
        s.min_points = 5000;
        std::size_t found = 0;
        const double ms = median_ms(repeat, [&] {
            std::vector<Vec3> copy = pts;
            found = extract_planes(copy, s).size();
        });
        std::printf("planes   RANSAC on 300k points (table, wall, clutter; 2 planes): %.1f ms, %zu planes   (paper: 19 ms)\n\n",
                    ms, found);
    }
    {  // cells
        std::printf("cells    GL analysis of %s with clutter in its sweeps (one 4 mm level)\n", paper.name.c_str());
        std::printf("         %10s %10s %12s %12s\n", "points", "cells", "analysis", "not drawn");
        OctreeSettings fine;
        fine.resolution = 0.004;
        fine.levels = {{std::nullopt, 0.004}};
        std::vector<std::size_t> sizes = {1'000, 10'000, 100'000, 1'000'000};
        if (quick) sizes = {1'000, 10'000, 100'000};
        for (const std::size_t n : sizes) {
            // Clutter all over the workspace above the table: part of it in the sweeps.
            const World w = with_points(paper, clutter_points(n, {-0.3, -0.3, 0.0}, {0.3, 0.3, 0.58}, 5), fine);
            const double ms = median_ms(repeat, [&] { analyse(w, *gl); });
            std::printf("         %10zu %10zu %10.2f ms %11.0f %%\n", n, w.cells->cells.size(), ms, 100 * share_outside(w));
        }
    }
    {  // outside
        std::printf("\noutside  the same analysis with 3x the points placed where no sweep passes (y in [0.15, 0.28])\n");
        const auto inside = clutter_points(30'000, {-0.13, -0.08, 0.0}, {0.13, 0.08, 0.50}, 6);
        const auto outside = clutter_points(90'000, {-0.28, 0.15, 0.0}, {0.28, 0.28, 0.50}, 7);
        std::vector<Vec3> both = inside;
        both.insert(both.end(), outside.begin(), outside.end());
        const World a = with_points(paper, inside, octree_levels(0.004)), b = with_points(paper, both, octree_levels(0.004));
        for (Oracle* o : {gl.get(), rc.get()}) {
            std::vector<double> ta, tb;
            analyse(a, *o), analyse(b, *o);
            for (int i = 0; i < repeat; ++i) {  // interleaved
                const Stopwatch s1;
                analyse(a, *o);
                ta.push_back(s1.elapsed_ms());
                const Stopwatch s2;
                analyse(b, *o);
                tb.push_back(s2.elapsed_ms());
            }
            std::printf("         %-8s %zu cells: %.2f ms; with %zu cells (%.0f %% not drawn): %.2f ms; ratio %.2f (goal <= 1.3)\n",
                        o->name().c_str(), a.cells->cells.size(), median(ta), b.cells->cells.size(), 100 * share_outside(b),
                        median(tb), median(tb) / median(ta));
        }
    }
    {  // real
        const fs::path scene_file = fs::path(VISACCESS_SOURCE_DIR) / "scenes" / "real_milk_carton.yaml";
        const fs::path compressed = fs::path(VISACCESS_SOURCE_DIR) / "scenes" / "real" / "clouds" / "milk_cartoon_all_small_clorox.pcd";
        const fs::path binary = fs::temp_directory_path() / "visaccess-bench-world-milk-binary.pcd";
        write_binary_twin(compressed, binary);
        std::vector<double> tc, tb;
        std::size_t points = 0;
        for (int i = 0; i < repeat + 1; ++i) {  // interleaved, the first a warm-up
            const Stopwatch s1;
            points = read_point_cloud(compressed, {scene, 0, 0}).points.size();
            const double c = s1.elapsed_ms();
            const Stopwatch s2;
            const std::size_t again = read_point_cloud(binary, {scene, 0, 0}).points.size();
            const double b = s2.elapsed_ms();
            if (again != points) throw std::runtime_error("the binary twin of the milk cloud reads other points");
            if (i > 0) tc.push_back(c), tb.push_back(b);
        }
        fs::remove(binary);
        std::printf("\nreal     %s, %zu finite points: read compressed %.2f ms, as DATA binary %.2f ms: %.1fx (goal <= 1.5x)\n",
                    compressed.filename().c_str(), points, median(tc), median(tb), median(tc) / median(tb));
        std::vector<double> planes, octree;
        for (int i = 0; i < repeat + 1; ++i) {
            const World w = load_scene(scene_file);
            if (i > 0) planes.push_back(w.build_timing.planes_ms), octree.push_back(w.build_timing.octree_ms);
        }
        std::printf("         its capture: plane extraction %.2f ms (%.2f of a third of the paper's 19 ms: goal <= 1), "
                    "octree %.2f ms (%.2f of a third of the paper's 60 ms: goal <= 1)\n",
                    median(planes), median(planes) / (19.0 / 3), median(octree), median(octree) / (60.0 / 3));
    }
    {  // raycast
        const World w = with_points(paper, clutter_points(100'000, {-0.3, -0.3, 0.0}, {0.3, 0.3, 0.58}, 8), octree_levels(0.004));
        std::vector<double> tg, tr;
        analyse(w, *gl), analyse(w, *rc);
        for (int i = 0; i < repeat; ++i) {
            const Stopwatch s1;
            analyse(w, *gl);
            tg.push_back(s1.elapsed_ms());
            const Stopwatch s2;
            analyse(w, *rc);
            tr.push_back(s2.elapsed_ms());
        }
        std::printf("\nraycast  %s with 100k points (%zu cells): GL %.2f ms, ray caster %.2f ms: GL %.1fx faster (goal >= 10x)\n",
                    paper.name.c_str(), w.cells->cells.size(), median(tg), median(tr), median(tr) / median(tg));
    }
    return 0;
} catch (...) {
    return report_current_error("visaccess-bench-world");
}
