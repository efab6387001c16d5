#include "visaccess/analysis/analysis.hpp"

#include <algorithm>
#include <span>

#include "visaccess/analysis/contact_order.hpp"
#include "visaccess/analysis/quality.hpp"
#include "visaccess/core/timers.hpp"

namespace visaccess {
namespace {

// Registered where they happen (core/timers.hpp); the result's timing_ms is booked from the same scopes.
Stage analysis_stage("analysis"), environment_stage("analysis.environment"), query_stage("analysis.queries");
Counter passes_counter("analysis.environment_passes"), queries_counter("analysis.queries");

// Runs oracle calls and keeps the split between environment passes and queries.
class TimedOracle {
public:
    TimedOracle(Oracle& oracle, Timing& timing, const AnalysisOptions& options)
        : oracle_(oracle), timing_(timing), options_(options) {}

    void prepare(const View& view, const Environment& env, double tolerance) {
        Stage::Scope t(environment_stage);
        oracle_.prepare(view, env, tolerance);
        timing_.environment_ms += t.stop();
        ++timing_.environment_passes;
        passes_counter.add();
    }
    void add(const TriangleMesh& mesh) {
        Stage::Scope t(environment_stage);
        oracle_.add_to_environment(mesh);
        timing_.environment_ms += t.stop();
    }
    // One query asked and used at once (with pictures, every query goes this way).
    std::uint64_t query(const View& view, const TriangleMesh& body, const Pose& pose, QueryId id) {
        QueryPicture picture;
        Stage::Scope t(query_stage);
        const std::uint64_t n = oracle_.occluded_samples(body, pose, options_.pictures ? &picture : nullptr);
        timing_.query_ms += t.stop();
        id.query = {&body, pose};
        report(view, id, n, options_.pictures ? &picture : nullptr);
        return n;
    }
    // Queries asked together, ahead of their use: each is reported when the analysis uses it.
    std::vector<std::uint64_t> ask(std::span<const BodyQuery> queries) {
        Stage::Scope t(query_stage);
        std::vector<std::uint64_t> counts = oracle_.batch_occluded_samples(queries);
        timing_.query_ms += t.stop();
        return counts;
    }
    // A query the analysis used: counted and observed.
    void report(const View& view, const QueryId& id, std::uint64_t n, const QueryPicture* picture = nullptr) {
        ++timing_.queries;
        queries_counter.add();
        if (options_.observer) options_.observer(id, view, n, picture);
    }
    bool batches() const { return !options_.pictures; }

private:
    Oracle& oracle_;
    Timing& timing_;
    const AnalysisOptions& options_;
};

}  // namespace

std::vector<const AccessInstance*> access_in_priority_order(const Object& target) {
    std::vector<const AccessInstance*> order;
    for (const auto& a : target.access) order.push_back(&a);
    std::stable_sort(order.begin(), order.end(),
                     [](const AccessInstance* a, const AccessInstance* b) { return a->priority > b->priority; });
    return order;
}

View access_view(const World& world, const AccessInstance& access) {
    // The tested bodies: the target, and the gripper at every sample, by the same
    // (local bounds, pose) boxes whose footprints the oracles query.
    const AnalysisSettings& s = world.settings;
    const Object& target = world.target_object();
    const AlignedBox target_box = target.local.bounds();
    const AlignedBox gripper_box = s.clearance ? world.gripper.grown(max_clearance).bounds() : world.gripper.mesh.bounds();
    std::vector<Pose> gripper_poses;
    for (const auto& c : access.samples) {
        gripper_poses.push_back(gripper_pose(c.point, access.direction, c.closing));
        // A stand-off moves the gripper along the view: the same footprint, more depth.
        if (s.quality) gripper_poses.push_back(gripper_pose(c.point - world.gripper.finger_length * access.direction,
                                                            access.direction, c.closing));
    }
    AlignedBox bodies;
    for (const auto& c : target_box.corners()) bodies.extend(target.pose * c);
    for (const Pose& p : gripper_poses)
        for (const auto& c : gripper_box.corners()) bodies.extend(p * c);
    // The target lies in the workspace (checked at load), so every body point is within the
    // bodies' diagonal of it: that much depth on each side holds them all.
    const double margin = (bodies.max - bodies.min).norm() + s.contact_tolerance;
    View view(access.direction, world.workspace, s.resolution, margin);
    PixelRect region = view.footprint(target_box, target.pose);
    for (const Pose& p : gripper_poses) region = bounding_rect(region, view.footprint(gripper_box, p));
    view.narrow_region(region);
    view.narrow_depth(view.depth_span(bodies).second);
    return view;
}

namespace {

// One sample's gripper tests (papers VI, VII-A, IX) on its direction's prepared environment.
class SampleTester {
public:
    SampleTester(const World& world, TimedOracle& timed, const View& view, const DirectionResult& d)
        : world_(world), s_(world.settings), timed_(timed), view_(view), d_(d) {}

    // The gripper at the contact point, the first query of every sample.
    BodyQuery contact_query(const ContactSample& sample) const {
        return {&world_.gripper.mesh, gripper_pose(sample.point, d_.direction, sample.closing)};
    }

    // `contact`: the count of contact_query(sample) when it was asked ahead (reported here).
    GripperTrial test(std::size_t k, const ContactSample& sample, const std::uint64_t* contact) {
        const Vec3 approach = d_.direction;
        const auto pose_at = [&](double stand_off) {
            return gripper_pose(sample.point - stand_off * approach, approach, sample.closing);
        };
        GripperTrial trial;
        trial.index = k;
        trial.point = sample.point;
        if (contact) {
            const BodyQuery q = contact_query(sample);
            timed_.report(view_, {d_.name, "gripper", k, 0, 0, q}, *contact);
            trial.occluded_samples = *contact;
        } else {
            trial.occluded_samples = query(k, world_.gripper.mesh, pose_at(0), 0, 0);
        }
        bool free = trial.occluded_samples == 0;
        double stand_off = 0;
        if (s_.quality) {
            // Blocked at the contact point: the smallest free stand-off, if a finger length back is free.
            const double length = world_.gripper.finger_length;
            if (!free && query(k, world_.gripper.mesh, pose_at(length), length, 0) == 0) {
                free = true;
                stand_off = bisect_to_step(0, length, s_.resolution, [&](double so) {
                    return query(k, world_.gripper.mesh, pose_at(so), so, 0) == 0;
                });
            }
            if (free) trial.stand_off = stand_off;
            trial.overlap = free ? gripper_overlap(length, stand_off,
                                                   object_depth(world_.target_object().world, sample.point, approach))
                                 : 0.0;
        }
        trial.accessible = free && (!s_.quality || *trial.overlap > s_.min_overlap);
        if (trial.accessible && s_.clearance) {
            // Free at no growth (just tested); the largest growth up to max_clearance still free.
            // The bisection starts as if max_clearance were blocked and asks it only when every
            // step below was free: the object between the jaws nearly always stops the growth
            // well below it (and a gripper grown past half its opening overlaps itself, whose
            // coincident faces the two oracles count differently).
            const Pose pose = pose_at(stand_off);
            const auto free_grown = [&](double c) { return query(k, world_.gripper.grown(c), pose, stand_off, c) == 0; };
            double c = bisect_to_step(max_clearance, 0, s_.resolution, free_grown);
            if (max_clearance - c <= s_.resolution && free_grown(max_clearance)) c = max_clearance;
            trial.clearance = c;
            trial.accessible = *trial.clearance >= s_.min_clearance;
        }
        return trial;
    }

private:
    std::uint64_t query(std::size_t k, const TriangleMesh& body, const Pose& pose, double stand_off, double grown) {
        return timed_.query(view_, body, pose, {d_.name, "gripper", k, stand_off, grown});
    }
    const World& world_;
    const AnalysisSettings& s_;
    TimedOracle& timed_;
    const View& view_;
    const DirectionResult& d_;
};

// The chosen access (formats.md): the highest-priority accessible direction, and in it the
// first accessible sample tried. With quality, directions of that same priority compete too
// (paper VII-A: the overlap re-weighs equal priorities), and the highest overlap wins; ties
// go to the one tried first.
std::optional<Choice> choose(const std::vector<DirectionResult>& directions, bool quality) {
    std::optional<Choice> best;
    double best_overlap = -1;
    for (std::size_t i = 0; i < directions.size(); ++i) {
        const DirectionResult& d = directions[i];
        if (!d.accessible) continue;
        if (best && (!quality || d.priority != directions[best->direction].priority)) break;
        for (std::size_t k = 0; k < d.gripper.size(); ++k) {
            const GripperTrial& t = d.gripper[k];
            if (!t.accessible) continue;
            const double overlap = t.overlap.value_or(0);
            if (!best || (quality && overlap > best_overlap)) best = Choice{i, k}, best_overlap = overlap;
            if (!quality) break;
        }
    }
    return best;
}

}  // namespace

AnalysisResult analyse(const World& world, Oracle& oracle, const AnalysisOptions& options) {
    Stage::Scope analysis(analysis_stage);
    const Object& target = world.target_object();
    const AnalysisSettings& s = world.settings;
    AnalysisResult result;
    result.scene = world.name;
    result.oracle = oracle.name();
    result.renderer = oracle.renderer();
    result.target = target.id;
    result.gripper = world.gripper.id;
    result.finger_length = world.gripper.finger_length;
    result.settings = s;
    result.capture = world.capture;
    if (world.cells) {
        OctreeSummary o;
        o.points = world.cells->points;
        o.leaves = world.cells->leaves;
        o.cells = world.cells->cells.size();
        o.cells_per_level.assign(world.octree->levels.size(), 0);
        for (const Cell& c : world.cells->cells) ++o.cells_per_level[c.level];
        result.octree = o;
    }
    result.timing.load_ms = world.build_timing.load_ms;
    result.timing.planes_ms = world.build_timing.planes_ms;
    result.timing.objects_ms = world.build_timing.objects_ms;
    result.timing.octree_ms = world.build_timing.octree_ms;
    TimedOracle timed(oracle, result.timing, options);
    oracle.set_conservative(s.conservative);

    const Environment object_env = object_test_environment(world);
    const Environment gripper_env = gripper_test_environment(world);
    bool found = false;
    for (const AccessInstance* access : access_in_priority_order(target)) {
        DirectionResult d;
        d.name = access->name;
        d.priority = access->priority;
        d.direction = access->direction;
        // Far mode (paper VII-C): once one access is found, the rest are not evaluated.
        if (s.mode == Mode::far && found) {
            result.directions.push_back(d);
            continue;
        }
        d.evaluated = true;
        const Stopwatch direction;
        const View view = access_view(world, *access);
        d.grid_width = view.width();
        d.grid_height = view.height();

        // Object visibility (paper V): zero occluded back-face samples means retrievable.
        timed.prepare(view, object_env, s.contact_tolerance);
        d.object_occluded_samples = timed.query(view, target.local, target.pose, {d.name, "object", std::nullopt});
        d.retrievable = d.object_occluded_samples == 0;

        if (d.retrievable) {
            // Gripper visibility (paper VI): the target joins the environment, prepared once
            // for every sample, stand-off and clearance step of this direction.
            timed.add(target.world);
            SampleTester tester(world, timed, view, d);
            const std::vector<std::size_t> order = contact_order(access->samples, s.contact_order);
            // The samples' contact queries are asked together: in near mode all of them (every
            // sample is tested); in far mode in windows doubling from one, since the first
            // accessible sample ends the direction (asked ahead: at most twice the work of
            // the samples reached, in a logarithmic number of waits).
            std::vector<std::uint64_t> contact;  // the counts of order[first], order[first + 1], ...
            std::size_t first = 0, window = s.mode == Mode::far ? 1 : order.size();
            for (std::size_t i = 0; i < order.size(); ++i) {
                if (timed.batches() && i == first + contact.size()) {
                    std::vector<BodyQuery> batch;
                    for (std::size_t j = i; j < std::min(order.size(), i + window); ++j)
                        batch.push_back(tester.contact_query(access->samples[order[j]]));
                    contact = timed.ask(batch);
                    first = i;
                    window *= 2;
                }
                const std::size_t k = order[i];
                const std::uint64_t* ahead = timed.batches() ? &contact[i - first] : nullptr;
                d.gripper.push_back(tester.test(k, access->samples[k], ahead));
                if (d.gripper.back().accessible) {
                    d.accessible = found = true;
                    if (s.mode == Mode::far) break;
                }
            }
        }
        d.analysis_ms = direction.elapsed_ms();
        result.directions.push_back(std::move(d));
    }
    result.choice = choose(result.directions, s.quality);
    result.timing.analysis_ms = analysis.stop();
    return result;
}

}  // namespace visaccess
