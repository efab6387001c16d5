// visaccess-bench-speed: what geometry outside every sweep costs (issue 7), both oracles, as
// ratios in one run. The paper fixture gains N triangles of tessellated boxes inside its
// two neighbours (drawn by the ±x views, hidden there, so no count moves), and then 3N more
// where no sweep passes (y in [0.15, 0.28]); the goal is at most 1.3x the time of the first.
// Every count of both worlds is checked equal (the outside geometry cannot change one).
// Timings are reported, never asserted.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "visaccess/analysis/analysis.hpp"
#include "visaccess/core/error.hpp"
#include "bench_options.hpp"
#include "visaccess/core/timers.hpp"
#include "visaccess/io/scene_loader.hpp"
#include "visaccess/oracle/gl/gl_oracle.hpp"
#include "visaccess/oracle/raycast/raycast_oracle.hpp"

using namespace visaccess;
namespace fs = std::filesystem;

namespace {

const char* description = R"(The paper fixture with N triangles of meshes inside its neighbours, against the same with
3N more triangles where no sweep passes, at N = 100k and 1M (--quick: 100k only), on the
GL oracle and the ray caster (one thread and the default). Medians of interleaved runs
after a warm-up (default 5); the ratio's goal is at most 1.3.
)";

// A closed, outward-wound box of `size` at `centre`, each face a k x k grid (12 k^2 triangles).
TriangleMesh tessellated_box(const Vec3& size, const Vec3& centre, int k) {
    TriangleMesh m;
    for (int axis = 0; axis < 3; ++axis)
        for (const double side : {-1.0, 1.0}) {
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            const auto base = static_cast<std::uint32_t>(m.vertices.size());
            for (int j = 0; j <= k; ++j)
                for (int i = 0; i <= k; ++i) {
                    Vec3 p;
                    p[axis] = 0.5 * side * size[axis];
                    p[u] = (double(i) / k - 0.5) * size[u];
                    p[v] = (double(j) / k - 0.5) * size[v];
                    m.vertices.push_back(centre + p);
                }
            const auto at = [&](int i, int j) { return base + static_cast<std::uint32_t>(j * (k + 1) + i); };
            for (int j = 0; j < k; ++j)
                for (int i = 0; i < k; ++i) {
                    // u x v points along +axis: counter-clockwise from outside on the + side.
                    if (side > 0) {
                        m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
                        m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
                    } else {
                        m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
                        m.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
                    }
                }
        }
    return m;
}

// `count` boxes of about `triangles` triangles in all, spread over [lo, hi] along x and z.
void add_boxes(World& w, std::size_t triangles, int count, const Vec3& lo, const Vec3& hi) {
    const int k = std::max(1, static_cast<int>(std::lround(std::sqrt(double(triangles) / count / 12.0))));
    const Vec3 cell = (hi - lo).cwiseQuotient(Vec3(count, 1, 1));
    for (int i = 0; i < count; ++i) {
        const Vec3 centre = lo + cell.cwiseProduct(Vec3(i + 0.5, 0.5, 0.5));
        w.obstacles.push_back(tessellated_box(0.8 * cell, centre, k));
    }
}

std::size_t triangle_count(const World& w) {
    std::size_t n = 0;
    for (const auto& o : w.obstacles) n += o.triangles.size();
    return n;
}

// Every count of the analysis, in order: equal lists mean equal answers.
std::vector<std::uint64_t> counts(const AnalysisResult& r) {
    std::vector<std::uint64_t> c;
    for (const auto& d : r.directions) {
        c.push_back(d.object_occluded_samples);
        for (const auto& g : d.gripper) c.push_back(g.occluded_samples);
    }
    return c;
}

}  // namespace

int main(int argc, char** argv) try {
    const auto options = bench::parse_paper_bench_options(
        argc, argv, description, (fs::path(VISACCESS_SOURCE_DIR) / "scenes" / "paper_cereal_box.yaml").string());
    if (!options) return 0;
    int repeat = options->repeat;
    const bool quick = options->quick;
    const std::string& scene = options->scene;
    const World paper = load_scene(scene);
    auto gl = make_gl_oracle(default_gl_backend());
    auto rc1 = make_raycast_oracle(1);
    auto rc = make_raycast_oracle();
    std::printf("GL: %s; ray caster: Embree 3 on TBB; medians of %d interleaved runs after a warm-up; ms\n\n",
                gl->renderer().c_str(), repeat);
    std::printf("%-10s %-12s %12s %14s %8s  %s\n", "N", "oracle", "N inside", "+3N outside", "ratio", "counts");
    bool all_equal = true;
    for (const std::size_t n : quick ? std::vector<std::size_t>{100'000} : std::vector<std::size_t>{100'000, 1'000'000}) {
        World a = paper;
        // Inside the neighbours (x in +-[0.135, 0.185], y in [-0.15, 0.15]): hidden, but in the views.
        add_boxes(a, n / 2, 4, {-0.18, -0.14, 0.01}, {-0.14, 0.14, 0.39});
        add_boxes(a, n / 2, 4, {0.14, -0.14, 0.01}, {0.18, 0.14, 0.39});
        World b = a;
        add_boxes(b, 3 * n, 12, {-0.28, 0.15, 0.0}, {0.28, 0.28, 0.5});
        seal_meshes(a);  // as the loader leaves a world
        seal_meshes(b);
        for (auto [oracle, label] : {std::pair<Oracle*, const char*>{gl.get(), "gl"}, {rc1.get(), "raycast x1"},
                                     {rc.get(), "raycast"}}) {
            const auto ca = counts(analyse(a, *oracle)), cb = counts(analyse(b, *oracle));
            const auto m = measure_interleaved({1, repeat}, {[&] { analyse(a, *oracle); }, [&] { analyse(b, *oracle); }});
            const double ta = m[0].summary().median, tb = m[1].summary().median;
            all_equal = all_equal && ca == cb;
            std::printf("%-10zu %-12s %9.2f ms %11.2f ms %8.2f  %s\n", triangle_count(a), label, ta, tb, tb / ta,
                        ca == cb ? "equal" : "DIFFER");
        }
    }
    std::printf("\n(the second world holds %s; goal: ratio <= 1.3)\n", "3x the first's triangles where no sweep passes");
    return all_equal ? 0 : 1;
} catch (...) {
    return report_current_error("visaccess-bench-speed");
}
