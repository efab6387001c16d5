#pragma once
// What an analysis of a world may cost at most, counted from the world alone, before any
// rendering: a small file can ask for hours of work (200 access instances of 10000 samples
// each), and a harness run unattended must refuse that up front instead of running it.
#include <cstdint>

#include "visaccess/world/world.hpp"

namespace visaccess {

struct WorkBound {
    std::uint64_t access = 0;   // access instances of the target
    std::uint64_t samples = 0;  // contact samples, over all of them
    // Occlusion queries, at most: per access instance, one for the object and, for each
    // sample, queries_per_sample() for the gripper (far mode, blocked objects and samples
    // that stop early ask fewer).
    std::uint64_t queries = 0;
    // Pixels the oracles may cover, at most: per access instance two environment passes over
    // its view's region (the object's environment, then the target added), and each query's
    // footprint on the grid (a stand-off moves along the view, so its footprint is the final
    // pose's; with clearance, every gripper footprint is the most grown one's). The ray caster
    // casts about one ray per pixel covered, GL rasterises about one fragment.
    std::uint64_t pixels = 0;
};

// Queries one contact sample may cost (analysis.cpp's SampleTester): 1 at the final pose;
// with `quality`, 1 a finger length back and the stand-off's bisection in [0, length] to one
// pixel, ceil(log2(length / resolution)); with `clearance`, the growth's bisection in
// [0, max_clearance], ceil(log2(max_clearance / resolution)), and max_clearance itself.
std::uint64_t queries_per_sample(const World& world);

// Access instances, samples and queries only: no view is made (a scene far beyond the query
// limit is refused without the pixel count's work, one footprint per sample).
WorkBound query_bound(const World& world);
// All of it, pixels from the views and footprints the analysis itself will use
// (access_view, View::footprint).
WorkBound analysis_work_bound(const World& world);

// The limits on that work, and their defaults (README "Limits" says why these).
struct WorkLimits {
    // Each bounds the run to minutes on this project's 2-core machine, never hours.
    // 100000 queries: ~1.5 min of the ray caster at 0.9 ms a query (a small gripper at
    // 0.5 mm), ~3 min at the 1.8 ms; GL asks ~0.1 ms. The bundled fixtures ask <= 41.
    static constexpr std::uint64_t default_max_queries = 100'000;
    // 1e9 pixels: ~2.5 min of the ray caster at the ~7M pixels/s measured here, ~20 s of GL;
    // four full 8192^2 views fit (8e8). The bundled fixtures cover <= 4.3e6.
    static constexpr std::uint64_t default_max_pixels = 1'000'000'000;
    std::uint64_t max_queries = default_max_queries;
    std::uint64_t max_pixels = default_max_pixels;
};

}  // namespace visaccess
