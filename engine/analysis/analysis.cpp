#include "visaccess/analysis/analysis.hpp"

#include <algorithm>
#include <map>
#include <span>

#include "visaccess/analysis/coarse_cells.hpp"
#include "visaccess/analysis/contact_order.hpp"
#include "visaccess/world/query_bodies.hpp"
#include "visaccess/analysis/quality.hpp"
#include "visaccess/core/timers.hpp"
#include "visaccess/oracle/query_proof.hpp"

namespace visaccess {
namespace {

// Registered where they happen (core/timers.hpp); the result's timing_ms is booked from the same scopes.
Stage analysis_stage("analysis"), environment_stage("analysis.environment"), query_stage("analysis.queries");
Stage proof_stage("analysis.free_space_proofs");  // part of analysis.queries
Stage blocked_proof_stage("analysis.blocked_proofs");  // part of analysis.queries
Counter passes_counter("analysis.environment_passes"), queries_counter("analysis.queries");

// Runs oracle calls, keeps the split between environment passes and queries, and knows
// which environment the oracle holds, so that a pass runs only when the next query needs
// another one (fast counts move between a direction's coarse and fine grids). With the CPU
// proofs (plain counting), a query proved free counts 0 without the oracle (full and fast
// counts: it is the full count), an object proved blocked counts its proved samples (fast
// counts only), and a pass is drawn only once a query needs the oracle.
class TimedOracle {
public:
    TimedOracle(Oracle& oracle, Timing& timing, const AnalysisOptions& options, double tolerance, bool prove_free,
                bool prove_blocked)
        : oracle_(oracle), timing_(timing), options_(options), tolerance_(tolerance),
          prove_(prove_free && options.cpu_proofs && oracle.counts_on_the_grid() && batches()),
          prove_blocked_(prove_ && prove_blocked) {}

    // The next queries run on `view` over `env`, with `joined` drawn in when given (the
    // target, for the gripper tests). Views are told apart by address: forget() before a
    // view the oracle may hold goes out of scope. Queries on a coarse grid of fast counts
    // are not tried for proofs: plain counting asks there to find the object blocked.
    void use(const View& view, const Environment& env, const TriangleMesh* joined = nullptr) {
        wanted_ = {&view, &env, joined};
        proving_ = prove_;
        if (proving_) proof_.use(view, env, joined, tolerance_);
    }
    void use_coarse(const View& view, const Environment& env, const TriangleMesh* joined = nullptr) {
        wanted_ = {&view, &env, joined};
        proving_ = false;
    }
    void forget() {
        held_ = wanted_ = {};
        proof_.forget();
    }

    // One query on the environment in use, used at once (with pictures, every query goes this way).
    std::uint64_t query(const TriangleMesh& body, const Pose& pose, QueryId id) {
        id.query = {&body, pose};
        if (proved_free(id.query)) {
            report(*wanted_.view, id, 0);
            return 0;
        }
        hold_wanted();
        QueryPicture picture;
        Stage::Scope t(query_stage);
        const std::uint64_t n = oracle_.occluded_samples(body, pose, options_.pictures ? &picture : nullptr);
        timing_.query_ms += t.stop();
        report(*wanted_.view, id, n, options_.pictures ? &picture : nullptr);
        return n;
    }
    // Queries asked together on the environment in use, ahead of their use: each is
    // reported (with the view it was asked on) when the analysis uses it.
    std::vector<std::uint64_t> ask(std::span<const BodyQuery> queries) {
        std::vector<std::uint64_t> counts(queries.size(), 0);
        const Unproved rest = unproved(queries);
        if (!rest.queries.empty()) {
            hold_wanted();
            Stage::Scope t(query_stage);
            const std::vector<std::uint64_t> asked = oracle_.batch_occluded_samples(rest.queries);
            timing_.query_ms += t.stop();
            for (std::size_t n = 0; n < asked.size(); ++n) counts[rest.positions[n]] = asked[n];
        }
        return counts;
    }
    // Queries asked on the environment in use, counted later (collect), after other views:
    // GL draws those views' environments before it waits.
    void submit(std::span<const BodyQuery> queries) {
        const Unproved rest = unproved(queries);
        const std::size_t first = submitted_to_oracle_.size();
        submitted_to_oracle_.resize(first + queries.size(), false);
        for (const std::size_t i : rest.positions) submitted_to_oracle_[first + i] = true;
        if (rest.queries.empty()) return;
        hold_wanted();
        Stage::Scope t(query_stage);
        oracle_.submit(rest.queries);
        timing_.query_ms += t.stop();
    }
    std::vector<std::uint64_t> collect() {
        const std::vector<bool> submitted = std::exchange(submitted_to_oracle_, {});
        std::vector<std::uint64_t> counts(submitted.size(), 0);
        if (std::find(submitted.begin(), submitted.end(), true) == submitted.end()) return counts;
        Stage::Scope t(query_stage);
        const std::vector<std::uint64_t> asked = oracle_.collect();
        timing_.query_ms += t.stop();
        for (std::size_t i = 0, n = 0; i < submitted.size(); ++i)
            if (submitted[i]) counts[i] = asked[n++];
        return counts;
    }
    // The object query of a direction decided on the CPU before any pass, on `view` (the
    // fine grid): its proved samples (object_proved), or 0 proved free (the full count);
    // nothing where neither proof holds, or blocked proofs are off (full counts: a blocked
    // count is the oracle's).
    std::optional<std::uint64_t> prove_object(const View& view, const Environment& env, const BodyQuery& q) {
        if (!prove_blocked_) return std::nullopt;
        use(view, env);
        {
            Stage::Scope t(query_stage), p(blocked_proof_stage);
            const std::uint64_t blocked = proof_.proved_blocked(*q.body, q.pose);
            timing_.query_ms += t.stop();
            if (blocked) return blocked;
        }
        if (proved_free(q)) return 0;
        return std::nullopt;
    }
    // A query the analysis used: counted and observed.
    void report(const View& view, const QueryId& id, std::uint64_t n, const QueryPicture* picture = nullptr) {
        ++timing_.queries;
        queries_counter.add();
        if (options_.observer) options_.observer(id, view, n, picture);
    }
    bool batches() const { return !options_.pictures; }

private:
    struct Held {
        const View* view = nullptr;
        const Environment* env = nullptr;
        const TriangleMesh* joined = nullptr;
        bool operator==(const Held&) const = default;
    };
    // The queries the proof leaves to the oracle, and where they stand among those asked.
    struct Unproved {
        std::vector<BodyQuery> queries;
        std::vector<std::size_t> positions;
    };

    bool proved_free(const BodyQuery& q) {
        if (!proving_) return false;
        Stage::Scope t(query_stage), p(proof_stage);
        const bool free = proof_.proves_free(*q.body, q.pose);
        timing_.query_ms += t.stop();
        return free;
    }
    Unproved unproved(std::span<const BodyQuery> queries) {
        Unproved rest;
        for (std::size_t i = 0; i < queries.size(); ++i)
            if (!proved_free(queries[i])) rest.queries.push_back(queries[i]), rest.positions.push_back(i);
        return rest;
    }

    // The oracle made to hold the environment in use: drawn, or extended by the joined mesh.
    void hold_wanted() {
        if (held_ == wanted_) return;
        const bool extend = held_.view == wanted_.view && held_.env == wanted_.env && held_.joined == nullptr;
        held_ = {};  // until both steps succeed: no query may run on a half-made environment
        if (!extend) prepare(*wanted_.view, *wanted_.env);
        if (wanted_.joined) add(*wanted_.joined);
        held_ = wanted_;
    }
    void prepare(const View& view, const Environment& env) {
        Stage::Scope t(environment_stage);
        oracle_.prepare(view, env, tolerance_);
        timing_.environment_ms += t.stop();
        ++timing_.environment_passes;
        passes_counter.add();
    }
    void add(const TriangleMesh& mesh) {
        Stage::Scope t(environment_stage);
        oracle_.add_to_environment(mesh);
        timing_.environment_ms += t.stop();
    }

    Oracle& oracle_;
    Timing& timing_;
    const AnalysisOptions& options_;
    double tolerance_;
    bool prove_;          // queries proved free (plain counting)
    bool prove_blocked_;  // objects proved blocked (plain counting, fast counts)
    bool proving_ = false;  // the queries on the environment in use are tried
    QueryProof proof_;
    Held wanted_, held_;  // the environment in use, and what the oracle holds: nothing, or that
    std::vector<bool> submitted_to_oracle_;  // per query submitted since the last collect: not proved free
};

}  // namespace

std::vector<const AccessInstance*> access_in_priority_order(const Object& target) {
    std::vector<const AccessInstance*> order;
    for (const auto& a : target.access) order.push_back(&a);
    std::stable_sort(order.begin(), order.end(),
                     [](const AccessInstance* a, const AccessInstance* b) { return a->priority > b->priority; });
    return order;
}

namespace {

// The tested bodies of one access, by the same (local bounds, pose) boxes whose footprints
// the oracles query: the target, and the gripper at every sample.
struct TestedBodies {
    AlignedBox target_box, gripper_box;
    Pose target_pose;
    std::vector<Pose> gripper_poses;

    TestedBodies(const World& world, const AccessInstance& access) {
        const AnalysisSettings& s = world.settings;
        const Object& target = world.target_object();
        target_box = target.local.bounds();
        target_pose = target.pose;
        gripper_box = s.clearance ? world.gripper.grown(max_clearance).bounds() : world.gripper.mesh.bounds();
        for (const auto& c : access.samples) {
            gripper_poses.push_back(gripper_pose(c.point, access.direction, c.closing));
            // A stand-off moves the gripper along the view: the same footprint, more depth.
            if (s.quality) gripper_poses.push_back(gripper_pose(c.point - world.gripper.finger_length * access.direction,
                                                                access.direction, c.closing));
        }
    }
    // The view's region and depth narrowed to where the bodies can be.
    void narrow(View& view) const {
        PixelRect region = view.footprint(target_box, target_pose);
        double deepest = view.depth_span(target_box, target_pose).second;
        for (const Pose& p : gripper_poses) {
            region = bounding_rect(region, view.footprint(gripper_box, p));
            deepest = std::max(deepest, view.depth_span(gripper_box, p).second);
        }
        view.narrow_region(region);
        view.narrow_depth(deepest);
    }
    // ... to where the target alone can be: a view only its object query uses.
    void narrow_to_target(View& view) const {
        view.narrow_region(view.footprint(target_box, target_pose));
        view.narrow_depth(view.depth_span(target_box, target_pose).second);
    }
};

}  // namespace

View access_view(const World& world, const AccessInstance& access) {
    const AnalysisSettings& s = world.settings;
    const TestedBodies bodies(world, access);
    AlignedBox all;
    for (const auto& c : bodies.target_box.corners()) all.extend(bodies.target_pose * c);
    for (const Pose& p : bodies.gripper_poses)
        for (const auto& c : bodies.gripper_box.corners()) all.extend(p * c);
    // The target lies in the workspace (checked at load), so every body point is within the
    // bodies' diagonal of it: that much depth on each side holds them all.
    const double margin = (all.max - all.min).norm() + s.contact_tolerance;
    View view(access.direction, world.workspace, s.resolution, margin);
    bodies.narrow(view);
    return view;
}

View object_access_view(const World& world, const AccessInstance& access, const View& fine) {
    View object = fine;
    TestedBodies(world, access).narrow_to_target(object);
    return object;
}

View coarse_access_view(const World& world, const AccessInstance& access, const View& fine) {
    const TestedBodies bodies(world, access);
    if (world.settings.conservative) {  // the contacts, too, are tried there when it proves the object free
        View coarse = fine.coarsened_squares(coarse_factor);
        bodies.narrow(coarse);
        return coarse;
    }
    // Plain counting: it only ever proves the object blocked, which ends the direction, so
    // the object query is the only one asked there and its pass need draw no environment
    // that only the gripper can reach.
    View coarse = fine.coarsened_centres(coarse_factor);
    bodies.narrow_to_target(coarse);
    return coarse;
}

bool coarse_count_decides(std::uint64_t coarse_count, bool conservative) {
    return conservative ? coarse_count == 0 : coarse_count > 0;
}

namespace {

// The gripper's count at a contact point, and whether the coarse grid gave it.
struct ContactCount {
    std::uint64_t samples = 0;
    bool coarse = false;
};

// One sample's gripper tests (papers VI, VII-A, IX) on its direction's environment with the
// target drawn in, at the analysis resolution.
class SampleTester {
public:
    SampleTester(const World& world, QueryBodies& bodies, TimedOracle& timed, const View& view, const Environment& env,
                 const DirectionResult& d)
        : world_(world), s_(world.settings), bodies_(bodies), timed_(timed), view_(view), env_(env), d_(d) {}

    // The gripper at the contact point, the first query of every sample.
    BodyQuery contact_query(const ContactSample& sample) const {
        return {&bodies_.gripper(0), gripper_pose(sample.point, d_.direction, sample.closing)};
    }

    // `contact`: the count of contact_query(sample), already reported.
    GripperTrial test(std::size_t k, const ContactSample& sample, ContactCount contact) {
        const Vec3 approach = d_.direction;
        const auto pose_at = [&](double stand_off) {
            return gripper_pose(sample.point - stand_off * approach, approach, sample.closing);
        };
        GripperTrial trial;
        trial.index = k;
        trial.point = sample.point;
        trial.occluded_samples = contact.samples;
        trial.coarse = contact.coarse;
        bool free = trial.occluded_samples == 0;
        double stand_off = 0;
        if (s_.quality) {
            // Blocked at the contact point: the smallest free stand-off, if a finger length back is free.
            const double length = world_.gripper.finger_length;
            if (!free && query(k, bodies_.gripper(0), pose_at(length), length, 0) == 0) {
                free = true;
                stand_off = bisect_to_step(0, length, s_.resolution, [&](double so) {
                    return query(k, bodies_.gripper(0), pose_at(so), so, 0) == 0;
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
            const auto free_grown = [&](double c) { return query(k, bodies_.gripper(c), pose, stand_off, c) == 0; };
            double c = bisect_to_step(max_clearance, 0, s_.resolution, free_grown);
            if (max_clearance - c <= s_.resolution && free_grown(max_clearance)) c = max_clearance;
            trial.clearance = c;
            trial.accessible = *trial.clearance >= s_.min_clearance;
        }
        return trial;
    }

private:
    std::uint64_t query(std::size_t k, const TriangleMesh& body, const Pose& pose, double stand_off, double grown) {
        timed_.use(view_, env_, &world_.target_object().world);
        return timed_.query(body, pose, {d_.name, "gripper", k, stand_off, grown});
    }
    const World& world_;
    const AnalysisSettings& s_;
    QueryBodies& bodies_;
    TimedOracle& timed_;
    const View& view_;
    const Environment& env_;
    const DirectionResult& d_;
};

// The contact counts of a direction's samples, in the order tried, each asked on the
// coarse grid first where there is one (fast counts) and on the fine grid when the coarse
// count does not decide it. Queries are asked together ahead of use: in near mode all of a
// grid's at once (every sample is tested); in far mode in windows doubling from one, since
// the first accessible sample ends the direction (at most twice the work of the samples
// reached, in a logarithmic number of waits). Each count is reported when it is used.
class ContactCounts {
public:
    ContactCounts(TimedOracle& timed, const SampleTester& tester, const DirectionResult& d, const AccessInstance& access,
                  std::vector<std::size_t> order, const Environment& env, const TriangleMesh& target, const View& fine,
                  const View* coarse, const AnalysisSettings& s)
        : timed_(timed), tester_(tester), d_(d), access_(access), order_(std::move(order)), env_(env), target_(target),
          conservative_(s.conservative), fine_{&fine, s.mode == Mode::far ? 1u : order_.size()} {
        if (coarse) coarse_ = Grid{coarse, fine_.window};
    }
    const std::vector<std::size_t>& order() const { return order_; }

    // Every fine contact query submitted now (on the environment in use, the target drawn
    // in), its counts given to collected_fine_ahead() once collected: the direction's object
    // query and its contacts wait together. Only without a coarse grid for the contacts.
    void submit_fine_ahead() {
        std::vector<BodyQuery> batch;
        for (std::size_t j = 0; j < order_.size(); ++j) batch.push_back(id(fine_, j).query);
        timed_.submit(batch);
    }
    void collected_fine_ahead(const std::vector<std::uint64_t>& counts) {
        for (std::size_t j = 0; j < counts.size(); ++j) fine_.asked[j] = counts[j];
    }

    ContactCount at(std::size_t i) {
        if (coarse_) {
            const std::uint64_t c = count(*coarse_, i);
            if (coarse_count_decides(c, conservative_)) return {c, true};
        }
        return {count(fine_, i), false};
    }

private:
    struct Grid {
        const View* view;
        std::size_t window;                              // the size of the next batch
        std::map<std::size_t, std::uint64_t> asked = {};  // by position in order_
    };

    QueryId id(const Grid& g, std::size_t i) const {
        const std::size_t k = order_[i];
        return {d_.name, "gripper", k, 0, 0, tester_.contact_query(access_.samples[k]), &g != &fine_};
    }
    // The fine grid asks only for samples the coarse grid has left undecided.
    bool wanted(const Grid& g, std::size_t i) const {
        if (&g == &fine_ && coarse_) {
            const auto c = coarse_->asked.find(i);
            return c != coarse_->asked.end() && !coarse_count_decides(c->second, conservative_);
        }
        return true;
    }
    std::uint64_t count(Grid& g, std::size_t i) {
        const QueryId q = id(g, i);
        if (!timed_.batches()) {
            use(g);
            return timed_.query(*q.query.body, q.query.pose, q);
        }
        if (!g.asked.contains(i)) ask(g, i);
        const std::uint64_t n = g.asked.at(i);
        timed_.report(*g.view, q, n);
        return n;
    }
    void use(const Grid& g) {
        if (&g == &fine_) timed_.use(*g.view, env_, &target_);
        else timed_.use_coarse(*g.view, env_, &target_);
    }
    // A window of `g`'s queries from position i on.
    void ask(Grid& g, std::size_t i) {
        use(g);
        std::vector<std::size_t> positions;
        for (std::size_t j = i; j < order_.size() && positions.size() < g.window; ++j) {
            if (&g == &fine_ && coarse_ && !coarse_->asked.contains(j)) break;  // not known to need it yet
            if (j == i || wanted(g, j)) positions.push_back(j);
        }
        std::vector<BodyQuery> batch;
        for (const std::size_t j : positions) batch.push_back(id(g, j).query);
        const std::vector<std::uint64_t> counts = timed_.ask(batch);
        for (std::size_t n = 0; n < positions.size(); ++n) g.asked[positions[n]] = counts[n];
        g.window *= 2;
    }

    TimedOracle& timed_;
    const SampleTester& tester_;
    const DirectionResult& d_;
    const AccessInstance& access_;
    std::vector<std::size_t> order_;
    const Environment& env_;
    const TriangleMesh& target_;
    bool conservative_;
    Grid fine_;
    std::optional<Grid> coarse_;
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
        o.cells_per_level = world.cells->count_per_level(world.octree->levels.size());
        result.octree = o;
    }
    result.timing.load_ms = world.build_timing.load_ms;
    result.timing.planes_ms = world.build_timing.planes_ms;
    result.timing.objects_ms = world.build_timing.objects_ms;
    result.timing.octree_ms = world.build_timing.octree_ms;
    // Plain counting reports a query proved free on the CPU without asking (the full count),
    // and fast counts an object proved blocked (part of it).
    TimedOracle timed(oracle, result.timing, options, s.contact_tolerance, !s.conservative,
                      s.counts == Counts::fast && !s.conservative);
    oracle.set_conservative(s.conservative);

    const Environment object_env = object_test_environment(world);
    QueryBodies bodies(world);  // the target and the gripper as tested (side_tolerance)
    // Every direction's grids, made before any is used: the oracle tells views apart by address.
    struct Grids {
        View fine;
        std::optional<View> coarse;  // fast counts, where the region is large enough for the
                                     // pixels it saves to outweigh its extra pass
        std::optional<std::uint64_t> coarse_object;  // the object's coarse count, asked ahead
        std::unique_ptr<CellSet> coarse_cells;       // plain counting: the cells its pass draws, when not all
        Environment coarse_env;                      // the coarse object query's environment
        View object;                                 // the fine grid narrowed to the target (object_access_view)
        BodyQuery object_query;                      // the target as this direction tests it
        std::optional<std::uint64_t> proved_object;  // fast counts: the object's count proved on the CPU
    };
    const std::vector<const AccessInstance*> order = access_in_priority_order(target);
    std::vector<Grids> grids;
    grids.reserve(order.size());
    for (const AccessInstance* access : order) {
        View fine = access_view(world, *access);
        View target_only = object_access_view(world, *access, fine);
        grids.push_back(Grids{std::move(fine), std::nullopt, std::nullopt, nullptr, object_env, std::move(target_only),
                              BodyQuery{&bodies.object(*access), target.pose}, std::nullopt});
    }
    // Fast counts, plain counting: objects proved blocked (or free) on the CPU need no
    // coarse pass, nor its part of the cells. Every direction is tried here in near mode,
    // the first in far mode (the rest as they come, their coarse grids made beforehand).
    for (std::size_t a = 0; a < grids.size() && (a == 0 || s.mode == Mode::near); ++a)
        grids[a].proved_object = timed.prove_object(grids[a].object, object_env, grids[a].object_query);
    std::optional<CellSelector> cell_selector;  // for the coarse passes' parts of many cells, when one is drawn
    const bool coarse_parts = s.counts == Counts::fast && !s.conservative && coarse_part_worth_trying(object_env);
    for (std::size_t a = 0; a < grids.size(); ++a) {
        Grids& g = grids[a];
        if (s.counts != Counts::fast || g.proved_object || g.fine.region().area() < coarse_min_region_pixels) continue;
        g.coarse = coarse_access_view(world, *order[a], g.fine);
        if (coarse_parts && !cell_selector) cell_selector.emplace(*object_env.cells);
        if (cell_selector && (g.coarse_cells = cells_nearest_target(object_env, *cell_selector, *g.coarse, s.contact_tolerance)))
            g.coarse_env.cells = g.coarse_cells.get();  // on the heap: its address stays
    }
    for (const Grids& g : grids) {
        if (g.proved_object) continue;
        oracle.reserve(g.fine);
        if (g.coarse) oracle.reserve(*g.coarse);
    }
    // In near mode every direction is evaluated: the coarse object queries of all are asked
    // before the first is read, so the rasterizer is waited on once for all of them.
    double ahead_ms = 0;  // shared among the directions asked ahead, in their analysis_ms
    std::size_t asked_ahead = 0;
    if (s.mode == Mode::near && timed.batches()) {
        const Stopwatch ahead;
        for (Grids& g : grids)
            if (g.coarse && !g.proved_object) {
                timed.use_coarse(*g.coarse, g.coarse_env);
                timed.submit({&g.object_query, 1});
            }
        const std::vector<std::uint64_t> counts = timed.collect();
        std::size_t n = 0;
        for (Grids& g : grids)
            if (g.coarse && !g.proved_object) g.coarse_object = counts[n++];
        asked_ahead = n;
        ahead_ms = ahead.elapsed_ms();
    }

    bool found = false;
    for (std::size_t a = 0; a < order.size(); ++a) {
        const AccessInstance* access = order[a];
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
        const View& view = grids[a].fine;
        const std::optional<View>& coarse = grids[a].coarse;
        d.grid_width = view.width();
        d.grid_height = view.height();

        // Object visibility (paper V): zero occluded back-face samples means retrievable.
        const BodyQuery& object = grids[a].object_query;
        const QueryId object_query{d.name, "object", std::nullopt, 0, 0, object};
        if (s.mode == Mode::far && a > 0 && !grids[a].proved_object)
            grids[a].proved_object = timed.prove_object(grids[a].object, object_env, object);
        const std::optional<std::uint64_t>& proved = grids[a].proved_object;
        if (proved) {
            d.object_occluded_samples = *proved;
            d.object_proved = *proved > 0;
            timed.report(grids[a].object, object_query, *proved);
        } else if (coarse) {
            QueryId coarse_query = object_query;
            coarse_query.coarse = true;
            if (grids[a].coarse_object) {
                d.object_occluded_samples = *grids[a].coarse_object;
                timed.report(*coarse, coarse_query, d.object_occluded_samples);
            } else {
                timed.use_coarse(*coarse, grids[a].coarse_env);
                d.object_occluded_samples = timed.query(*object.body, object.pose, coarse_query);
            }
            d.object_coarse = coarse_count_decides(d.object_occluded_samples, s.conservative);
        }
        // Gripper visibility (paper VI): the target joins the environment, drawn once per
        // grid for every sample, stand-off and clearance step of this direction. The
        // contacts try the coarse grid where it decided the object: it proves the same
        // verdict (conservative counting: free) and is still prepared. (Plain counting's
        // coarse grid proves blockage; a blocked object ends the direction.)
        SampleTester tester(world, bodies, timed, view, object_env, d);
        ContactCounts contacts(timed, tester, d, *access, contact_order(access->samples, s.contact_order), object_env,
                               target.world, view, d.object_coarse ? &*coarse : nullptr, s);
        if (!d.object_coarse && !proved) {
            // An object the coarse grid did not find blocked (plain counting) is most likely
            // free: in near mode its contact queries are asked with it, the target drawn in
            // between, so the direction waits once; they are reported only if it is free.
            if (coarse && !s.conservative && s.mode == Mode::near && timed.batches()) {
                timed.use(view, object_env);
                timed.submit({&object, 1});
                timed.use(view, object_env, &target.world);
                contacts.submit_fine_ahead();
                const std::vector<std::uint64_t> counts = timed.collect();
                d.object_occluded_samples = counts[0];
                timed.report(view, object_query, counts[0]);
                contacts.collected_fine_ahead({counts.begin() + 1, counts.end()});
            } else {
                // Otherwise the object is asked alone first, on the fine grid narrowed to the
                // target (the same count: no other pixel or depth can change it), so a blocked
                // direction draws no environment only the gripper could reach. Pictures keep
                // the whole view, for the surroundings they show.
                timed.use(timed.batches() ? grids[a].object : view, object_env);
                d.object_occluded_samples = timed.query(*object.body, object.pose, object_query);
            }
        }
        d.retrievable = d.object_occluded_samples == 0;

        if (d.retrievable)
            for (std::size_t i = 0; i < contacts.order().size(); ++i) {
                const std::size_t k = contacts.order()[i];
                d.gripper.push_back(tester.test(k, access->samples[k], contacts.at(i)));
                if (d.gripper.back().accessible) {
                    d.accessible = found = true;
                    if (s.mode == Mode::far) break;
                }
            }
        d.analysis_ms = direction.elapsed_ms() + (grids[a].coarse_object ? ahead_ms / double(asked_ahead) : 0.0);
        result.directions.push_back(std::move(d));
    }
    timed.forget();
    result.choice = choose(result.directions, s.quality);
    result.timing.analysis_ms = analysis.stop();
    return result;
}

}  // namespace visaccess
