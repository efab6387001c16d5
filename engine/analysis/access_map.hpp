#pragma once
// Accessibility maps (formats.md, "Accessibility map"): the object test of paper V asked
// for many directions instead of the target's few stored ones. Along direction d the
// target is pulled out opposite to d, on the scene's grid and settings (conservative,
// side_tolerance, locality, fast counts), through the Oracle interface, so both oracles
// answer maps as they answer analyses.
//
// Speed: a map is many views of one environment. Each view is the analysis's grid narrowed
// to the target's footprint and depth (object_access_view's, without the gripper), so the
// oracle draws only the environment that can block the target; the directions are asked in
// batches (every view's environment pass and query submitted before one read-back); with
// fast counts, plain counting tries the CPU free-space proof first, then grids 9x and 3x
// coarser (one occluded sample there proves the direction blocked), conservative counting
// the 3x coarse squares (none occluded proves it free), and only what those leave reaches
// the fine grid.
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "visaccess/analysis/analysis.hpp"

namespace visaccess {

// Fast counts, plain counting: a map direction is first asked on coarse centres this many
// times coarser than its grid (a probe: one occluded sample proves it blocked), then on
// analysis.hpp's coarse_factor, then on the fine grid.
inline constexpr int map_probe_factor = 9;

// The free-space proof projects every triangle of the body, per direction: past this many
// (a scanned target: the YCB cracker box's 16384) it costs more than the pass it would save
// (2.7 ms a direction against 2.8 ms of oracle time on real_cracker_box), and is not tried.
inline constexpr std::size_t map_proof_max_body_triangles = 4096;

// Direction k of n on the Fibonacci lattice (formats.md): z = 1 - (2k + 1)/n, azimuth k
// times the golden angle; with `hemisphere`, only those with z <= 0 (the target leaving
// upward), in lattice order.
std::vector<Vec3> fibonacci_directions(std::size_t n, bool hemisphere);

// How a map direction's count was reached (fast counts decide some without the fine grid).
enum class MapCount { fine, coarse, proved_free, proved_blocked };

struct MapDirection {
    Vec3 direction;  // world, unit: the access direction (the target leaves along -direction)
    std::uint64_t occluded_samples = 0;
    MapCount counted = MapCount::fine;
    bool retrievable = false;
};

struct MapTiming {
    double total_ms = 0;
    double bodies_ms = 0;       // eroding the target per direction (side_tolerance)
    double views_ms = 0;        // making and reserving the views
    double proofs_ms = 0;       // the CPU proofs, free and blocked (fast counts, plain counting)
    double oracle_ms = 0;       // environment passes, queries and read-backs
    std::size_t environment_passes = 0, oracle_queries = 0, proved_free = 0, proved_blocked = 0, coarse_decided = 0;
};

struct AccessMap {
    std::string scene, target, oracle, renderer;
    AnalysisSettings settings;
    std::vector<MapDirection> directions;  // in the order asked
    MapTiming timing;
    double free_fraction() const;
};

struct MapOptions {
    std::size_t batch = 64;  // directions whose passes are drawn before one read-back
    // Fast counts (plain counting) may prove a direction free or blocked on the CPU; off
    // where every direction must reach the oracle.
    bool cpu_proofs = true;
    // Called after each batch with the directions done so far and the total (progress).
    std::function<void(std::size_t done, std::size_t total)> progress;
};

// The view of the map's direction d: the analysis's grid along d (the workspace's, at the
// scene's resolution), its region and depth narrowed to the target, the grid cut to that
// region (View::cropped_to_region: the same pixel centres, buffers of the target's size).
View map_view(const World& world, const Vec3& direction);

AccessMap compute_access_map(const World& world, Oracle& oracle, std::span<const Vec3> directions,
                             const MapOptions& options = {});

// The map's direction nearest `direction` (the largest dot product; ties: the first).
std::size_t nearest_map_direction(const AccessMap& map, const Vec3& direction);

// A stored access direction of the target, its object verdict from the analysis, and the
// map's nearest direction's.
struct StoredAccessVerdict {
    std::string name;
    Vec3 direction;
    bool retrievable = false;          // the analysis's object test
    std::uint64_t occluded_samples = 0;
    std::size_t nearest = 0;           // index into the map's directions
    double angle_deg = 0;              // between the two
    bool agrees = false;               // the same verdict
};
// Every evaluated direction of `analysis` (a result of the same world) against `map`.
std::vector<StoredAccessVerdict> stored_access_verdicts(const AccessMap& map, const AnalysisResult& analysis);

}  // namespace visaccess
