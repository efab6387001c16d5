#pragma once
// The accessibility analysis of paper IV-VI and VII-B/C, written once against the Oracle
// interface: it does not know whether it runs on OpenGL or on the ray caster.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "visaccess/oracle/oracle.hpp"
#include "visaccess/world/world.hpp"

namespace visaccess {

struct GripperTrial {
    std::size_t index = 0;  // sample index along the contact curve
    Vec3 point;             // world
    std::uint64_t occluded_samples = 0;  // at the contact point (stand-off 0, not grown)
    bool coarse = false;    // occluded_samples counted on the coarse grid (analysis.counts: fast)
    bool accessible = false;
    // With quality (paper VII-A): the smallest free stand-off (none when the gripper is
    // blocked even a finger length back) and the gripper-object overlap it leaves.
    std::optional<double> stand_off, overlap;
    // With clearance, on a sample free so far: the largest sideways growth still free.
    std::optional<double> clearance;
};

struct DirectionResult {
    std::string name;
    double priority = 0;
    Vec3 direction;  // world
    bool evaluated = false;
    std::uint64_t object_occluded_samples = 0;
    bool object_coarse = false;  // object_occluded_samples counted on the coarse grid (analysis.counts: fast)
    bool object_proved = false;  // object_occluded_samples proved on the CPU (analysis.counts: fast):
                                 // samples one environment triangle occludes, at most the full count
    bool retrievable = false;
    std::vector<GripperTrial> gripper;  // in the order tried
    bool accessible = false;
    int grid_width = 0, grid_height = 0;
    double analysis_ms = 0;  // this direction's share of Timing::analysis_ms
};

struct Choice {
    std::size_t direction = 0;  // index into AnalysisResult::directions
    std::size_t trial = 0;      // index into that direction's gripper trials
};

struct Timing {
    double load_ms = 0, analysis_ms = 0;
    double planes_ms = 0, objects_ms = 0, octree_ms = 0;  // parts of load_ms: the world built from range data
    double environment_ms = 0, query_ms = 0;  // parts of analysis_ms
    std::size_t environment_passes = 0, queries = 0;
};

// The octree the environment holds (formats.md's emission rule), for results and reports.
struct OctreeSummary {
    std::size_t points = 0, leaves = 0, cells = 0;
    std::vector<std::size_t> cells_per_level;  // by OctreeSettings::levels index
};

// The only description of a result: analyse() fills every member, and
// analysis/result_json.hpp writes it as visaccess/result-1 and reads it back.
struct AnalysisResult {
    std::string scene, oracle, target;
    std::string renderer;        // Oracle::renderer(); "" in a result read without it (a golden)
    std::string gripper;         // its id
    double finger_length = 0;    // L of the overlap, for comparing overlaps to a pixel
    AnalysisSettings settings;
    std::optional<CaptureSummary> capture;  // for a captured scene
    std::optional<OctreeSummary> octree;    // for a scene with point clouds
    std::vector<DirectionResult> directions;  // in the order tried
    std::optional<Choice> choice;
    Timing timing;
};

// What a query was, for pictures and per-query comparisons.
struct QueryId {
    std::string direction;
    std::string body;           // "object" or "gripper"
    std::optional<std::size_t> sample;
    double stand_off = 0;       // gripper: metres back from the contact point along the approach
    double grown = 0;           // gripper: metres grown sideways (a clearance step)
    BodyQuery query{};          // the body asked about and its pose (valid while the observer runs)
    bool coarse = false;        // asked on the coarse grid of fast counts (analysis.counts: fast)
};

// Called after every query the analysis uses, in the order it uses them, with its count,
// and its picture when pictures are asked for. Queries asked ahead of need (a direction's
// samples asked together in far mode) and not reached are neither observed nor counted.
using QueryObserver = std::function<void(const QueryId&, const View&, std::uint64_t occluded, const QueryPicture*)>;

struct AnalysisOptions {
    bool pictures = false;   // every query also fills a QueryPicture (a few extra passes)
    QueryObserver observer;  // optional
    // Plain counting may report a query proved free on the CPU without asking the oracle
    // (its full count, 0), and fast counts an object proved blocked (oracle/query_proof.hpp);
    // off where every query must reach the oracle (`visaccess compare`, which pairs each
    // with the ray caster's answer). Pictures too ask the oracle for every query.
    bool cpu_proofs = true;
};

// Access instances of the target in the order they are tried: priority, highest first;
// ties keep file order.
std::vector<const AccessInstance*> access_in_priority_order(const Object& target);

// The view of one access: the workspace's grid, with depth room for the target and the
// gripper, its region narrowed to where the target and the gripper at any sample can be
// (with quality, at any stand-off; with clearance, grown by up to max_clearance).
View access_view(const World& world, const AccessInstance& access);
// `fine` (access_view's) narrowed to where the target alone can be: the object query counts
// the same there, and its pass draws no environment only the gripper could reach.
View object_access_view(const World& world, const AccessInstance& access, const View& fine);

// analysis.counts: fast asks each direction's object query (and, where the coarse grid
// decided it free, its contact queries) first on a grid this many times coarser than
// access_view's (odd: its pixel centres are centres of the fine grid).
inline constexpr int coarse_factor = 3;
// ... for directions whose fine region holds at least this many pixels: below it, the coarse
// grid's extra pass costs more than the pixels it saves (bench/counts_bench.cpp measures it).
inline constexpr long long coarse_min_region_pixels = 32 * 1024;

// The coarse grid of fast counts over `fine` (access_view's).
// Plain counting: coarse_factor-coarser pixel centres, each a fine one, so a coarse count
// is a count of some of the fine samples, and one occluded sample there proves the fine
// query blocked; only the object query is asked there, so its region and depth are
// narrowed to the target alone. Conservative counting: coarse pixel squares, each the
// union of fine ones, so no coarse sample occluded proves the fine query free, and the
// contacts are tried there too: narrowed as access_view's. Any other coarse count leaves
// the query to the fine grid.
View coarse_access_view(const World& world, const AccessInstance& access, const View& fine);
// Whether a coarse count decides the query (see coarse_access_view).
bool coarse_count_decides(std::uint64_t coarse_count, bool conservative);

AnalysisResult analyse(const World& world, Oracle& oracle, const AnalysisOptions& options = {});

}  // namespace visaccess
