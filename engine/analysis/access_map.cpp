#include "visaccess/analysis/access_map.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>

#include "visaccess/core/stopwatch.hpp"
#include "visaccess/core/timers.hpp"
#include "visaccess/oracle/query_proof.hpp"
#include "visaccess/world/query_bodies.hpp"

namespace visaccess {
namespace {

Stage map_stage("map"), map_oracle_stage("map.oracle"), map_proof_stage("map.proofs");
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
    // Plain counting: directions proved free on the CPU (the full count), and with fast
    // counts, proved blocked (part of it).
    const bool prove = !s.conservative && options.cpu_proofs && oracle.counts_on_the_grid(), prove_blocked = prove && fast;
    oracle.set_conservative(s.conservative);

    // The views, made before the first pass (a view must stay put while the oracle holds it).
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
    timing.views_ms = views_watch.elapsed_ms();

    const Environment env = object_test_environment(world);
    QueryBodies bodies(world);
    map.directions.resize(directions.size());
    for (std::size_t i = 0; i < directions.size(); ++i) map.directions[i].direction = directions[i].normalized();
    // The target as direction i tests it: eroded across it (made again at each level: the
    // erosion of a thousand scanned bodies would not be kept).
    const auto body_of = [&](std::size_t i) {
        const Stopwatch watch;
        auto b = bodies.object_along(directions[i]);
        timing.bodies_ms += watch.elapsed_ms();
        return b;
    };

    // Plain counting: the CPU proofs first, blocked (fast counts) then free.
    std::vector<std::size_t> open;  // directions not decided yet
    {
        QueryProof proof;
        for (std::size_t i = 0; i < directions.size(); ++i) {
            if (prove) {
                const auto body = body_of(i);
                if (body->triangles.size() <= map_proof_max_body_triangles) {
                    Stage::Scope p(map_proof_stage);
                    proof.use(fine[i], env, nullptr, s.contact_tolerance);
                    MapDirection& m = map.directions[i];
                    if (prove_blocked && (m.occluded_samples = proof.proved_blocked(*body, target.pose))) {
                        m.counted = MapCount::proved_blocked;
                        ++timing.proved_blocked;
                    } else if (proof.proves_free(*body, target.pose)) {
                        m.counted = MapCount::proved_free;
                        ++timing.proved_free;
                    }
                    timing.proofs_ms += p.stop();
                    if (m.counted != MapCount::fine) continue;
                }
            }
            open.push_back(i);
        }
    }

    // Level by level (coarsest first, the fine grid last: -1), each a run of its own views:
    // the oracle sizes its buffer by the views reserved for a run, and a query costs every
    // tile of that buffer, so the probes' small views do not pay for the fine ones'. Within
    // a level, `batch` directions' passes and queries go before one read-back; a direction
    // a coarse count decides leaves `open`.
    const std::size_t batch = std::max<std::size_t>(1, options.batch);
    const int coarse_levels = fast ? (s.conservative ? 1 : 2) : 0;
    std::size_t done_before = 0;
    for (int level = 0; level <= coarse_levels && !open.empty(); ++level) {
        const bool on_fine = level == coarse_levels;
        const auto view_of = [&](std::size_t i) -> const View* {
            if (on_fine) return &fine[i];
            return std::size_t(level) < coarse[i].size() ? &coarse[i][std::size_t(level)] : nullptr;
        };
        std::vector<std::size_t> asked_here;
        for (const std::size_t i : open)
            if (view_of(i)) asked_here.push_back(i);
        for (const std::size_t i : asked_here) oracle.reserve(*view_of(i));
        for (std::size_t b0 = 0; b0 < asked_here.size(); b0 += batch) {
            const std::size_t b1 = std::min(asked_here.size(), b0 + batch);
            std::vector<std::shared_ptr<const TriangleMesh>> held;  // until the read-back
            Stage::Scope t(map_oracle_stage);
            for (std::size_t n = b0; n < b1; ++n) {
                const std::size_t i = asked_here[n];
                held.push_back(body_of(i));
                oracle.prepare(*view_of(i), env, s.contact_tolerance);
                const BodyQuery q{held.back().get(), target.pose};
                oracle.submit({&q, 1});
                ++timing.environment_passes;
                map_passes_counter.add();
                map_queries_counter.add();
            }
            const std::vector<std::uint64_t> counts = oracle.collect();
            timing.oracle_ms += t.stop();
            timing.oracle_queries += b1 - b0;
            for (std::size_t n = b0; n < b1; ++n) {
                MapDirection& m = map.directions[asked_here[n]];
                m.occluded_samples = counts[n - b0];
                m.counted = MapCount::fine;
                if (!on_fine && coarse_count_decides(counts[n - b0], s.conservative)) {
                    m.counted = MapCount::coarse;
                    ++timing.coarse_decided;
                }
            }
            if (options.progress && on_fine) options.progress(done_before + b1, directions.size());
        }
        std::vector<std::size_t> still;
        for (const std::size_t i : open)
            if (on_fine ? false : map.directions[i].counted != MapCount::coarse) still.push_back(i);
        open = std::move(still);
        if (on_fine) break;
        done_before = directions.size() - open.size();
    }
    for (MapDirection& m : map.directions) m.retrievable = m.occluded_samples == 0;
    if (options.progress) options.progress(directions.size(), directions.size());
    timing.total_ms = whole.stop();
    return map;
}

}  // namespace visaccess
