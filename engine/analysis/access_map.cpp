#include "visaccess/analysis/access_map.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>

#include "visaccess/core/stopwatch.hpp"
#include "visaccess/core/timers.hpp"
#include "visaccess/oracle/free_space_proof.hpp"
#include "visaccess/world/query_bodies.hpp"

namespace visaccess {
namespace {

Stage map_stage("map"), map_oracle_stage("map.oracle"), map_proof_stage("map.free_space_proofs");
Counter map_passes_counter("map.environment_passes"), map_queries_counter("map.queries");

}  // namespace

std::vector<Vec3> fibonacci_directions(std::size_t n, bool hemisphere) {
    std::vector<Vec3> out;
    const double golden_angle = std::numbers::pi * (3.0 - std::sqrt(5.0));
    for (std::size_t k = 0; k < n; ++k) {
        const double z = 1.0 - (2.0 * double(k) + 1.0) / double(n);
        if (hemisphere && z > 0) continue;
        const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
        const double phi = double(k) * golden_angle;
        out.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
    }
    return out;
}

double AccessMap::free_fraction() const {
    if (directions.empty()) return 0;
    const auto free = std::count_if(directions.begin(), directions.end(), [](const MapDirection& d) { return d.retrievable; });
    return double(free) / double(directions.size());
}

View map_view(const World& world, const Vec3& direction) {
    const Object& target = world.target_object();
    const AlignedBox box = target.local.bounds();
    AlignedBox placed;
    for (const auto& c : box.corners()) placed.extend(target.pose * c);
    // The target lies in the workspace (checked at load): its diagonal of depth on each side
    // holds it, as access_view's margin holds the target and the gripper.
    const double margin = (placed.max - placed.min).norm() + world.settings.contact_tolerance;
    View view(direction, world.workspace, world.settings.resolution, margin);
    view.narrow_region(view.footprint(box, target.pose));
    view.narrow_depth(view.depth_span(box, target.pose).second);
    return view.cropped_to_region();
}

std::size_t nearest_map_direction(const AccessMap& map, const Vec3& direction) {
    std::size_t best = 0;
    double best_dot = -2;
    const Vec3 d = direction.normalized();
    for (std::size_t i = 0; i < map.directions.size(); ++i) {
        const double dot = map.directions[i].direction.dot(d);
        if (dot > best_dot) best = i, best_dot = dot;
    }
    return best;
}

std::vector<StoredAccessVerdict> stored_access_verdicts(const AccessMap& map, const AnalysisResult& analysis) {
    std::vector<StoredAccessVerdict> out;
    if (map.directions.empty()) return out;
    for (const DirectionResult& d : analysis.directions) {
        if (!d.evaluated) continue;
        StoredAccessVerdict v;
        v.name = d.name;
        v.direction = d.direction.normalized();
        v.retrievable = d.retrievable;
        v.occluded_samples = d.object_occluded_samples;
        v.nearest = nearest_map_direction(map, v.direction);
        const double dot = std::clamp(map.directions[v.nearest].direction.dot(v.direction), -1.0, 1.0);
        v.angle_deg = std::acos(dot) * 180.0 / std::numbers::pi;
        v.agrees = map.directions[v.nearest].retrievable == v.retrievable;
        out.push_back(v);
    }
    return out;
}

AccessMap compute_access_map(const World& world, Oracle& oracle, std::span<const Vec3> directions,
                             const MapOptions& options) {
    Stage::Scope whole(map_stage);
    const Object& target = world.target_object();
    const AnalysisSettings& s = world.settings;
    AccessMap map;
    map.scene = world.name;
    map.target = target.id;
    map.oracle = oracle.name();
    map.renderer = oracle.renderer();
    map.settings = s;
    MapTiming& timing = map.timing;
    const bool fast = s.counts == Counts::fast;
    const bool prove = fast && !s.conservative && options.prove_free;
    oracle.set_conservative(s.conservative);

    // Every view made and reserved before the first pass (the oracle sizes its buffers once
    // for a run; a view must stay put while the oracle holds it).
    const Stopwatch views_watch;
    std::vector<View> fine;
    std::vector<std::vector<View>> coarse;  // per direction: its coarse grids, coarsest first
    fine.reserve(directions.size());
    coarse.reserve(directions.size());
    const AlignedBox box = target.local.bounds();
    for (const Vec3& d : directions) {
        fine.push_back(map_view(world, d));
        std::vector<View> levels;
        if (fast && fine.back().region().area() >= coarse_min_region_pixels) {
            // Plain counting: a cascade of coarse centres (each a subset of the fine
            // samples: one occluded proves the direction blocked), the probe at 9x first,
            // since most directions of a cluttered place are blocked and a pass costs its
            // pixels. Conservative counting: the squares at 3x (none occluded proves free).
            const std::vector<int> factors = s.conservative ? std::vector<int>{coarse_factor}
                                                            : std::vector<int>{map_probe_factor, coarse_factor};
            for (const int f : factors) {
                View c = s.conservative ? fine.back().coarsened_squares(f) : fine.back().coarsened_centres(f);
                c.narrow_region(c.footprint(box, target.pose));
                c.narrow_depth(c.depth_span(box, target.pose).second);
                levels.push_back(std::move(c));
            }
        }
        coarse.push_back(std::move(levels));
    }
    for (std::size_t i = 0; i < fine.size(); ++i) {
        oracle.reserve(fine[i]);
        for (const View& c : coarse[i]) oracle.reserve(c);
    }
    timing.views_ms = views_watch.elapsed_ms();

    const Environment env = object_test_environment(world);
    QueryBodies bodies(world);
    FreeSpaceProof proof;
    map.directions.resize(directions.size());
    const std::size_t batch = std::max<std::size_t>(1, options.batch);
    for (std::size_t b0 = 0; b0 < directions.size(); b0 += batch) {
        const std::size_t b1 = std::min(directions.size(), b0 + batch);
        // The target as each direction tests it: eroded across that direction.
        const Stopwatch bodies_watch;
        std::vector<std::shared_ptr<const TriangleMesh>> body(b1 - b0);
        for (std::size_t i = b0; i < b1; ++i) body[i - b0] = bodies.object_along(directions[i]);
        timing.bodies_ms += bodies_watch.elapsed_ms();

        std::vector<std::size_t> open;  // directions of the batch not decided yet
        for (std::size_t i = b0; i < b1; ++i) {
            MapDirection& m = map.directions[i];
            m.direction = directions[i].normalized();
            if (prove && body[i - b0]->triangles.size() <= map_proof_max_body_triangles) {
                Stage::Scope p(map_proof_stage);
                proof.use(fine[i], env, nullptr, s.contact_tolerance);
                const bool free = proof.proves_free(*body[i - b0], target.pose);
                timing.proofs_ms += p.stop();
                if (free) {
                    m.counted = MapCount::proved_free;
                    ++timing.proved_free;
                    continue;
                }
            }
            open.push_back(i);
        }
        proof.forget();

        // One round: each open direction's pass and query on its grid of `level` (a coarse
        // level, or the fine grid: -1), then one read-back; the directions a coarse count
        // decided leave `open`.
        const auto round = [&](int level) {
            std::vector<std::size_t> asked;
            Stage::Scope t(map_oracle_stage);
            for (const std::size_t i : open) {
                if (level >= 0 && std::size_t(level) >= coarse[i].size()) continue;
                oracle.prepare(level >= 0 ? coarse[i][std::size_t(level)] : fine[i], env, s.contact_tolerance);
                const BodyQuery q{body[i - b0].get(), target.pose};
                oracle.submit({&q, 1});
                asked.push_back(i);
                ++timing.environment_passes;
                map_passes_counter.add();
                map_queries_counter.add();
            }
            const std::vector<std::uint64_t> counts = oracle.collect();
            timing.oracle_ms += t.stop();
            timing.oracle_queries += asked.size();
            for (std::size_t n = 0; n < asked.size(); ++n) {
                MapDirection& m = map.directions[asked[n]];
                m.occluded_samples = counts[n];
                if (level >= 0 && coarse_count_decides(counts[n], s.conservative)) {
                    m.counted = MapCount::coarse;
                    ++timing.coarse_decided;
                }
            }
            std::vector<std::size_t> still;
            for (const std::size_t i : open)
                if (level >= 0 && map.directions[i].counted != MapCount::coarse) still.push_back(i);
            open = std::move(still);
        };
        if (fast)
            for (int level = 0; level < 2 && !open.empty(); ++level) round(level);
        if (!open.empty()) round(-1);
        for (std::size_t i = b0; i < b1; ++i) map.directions[i].retrievable = map.directions[i].occluded_samples == 0;
        if (options.progress) options.progress(b1, directions.size());
    }
    timing.total_ms = whole.stop();
    return map;
}

}  // namespace visaccess
