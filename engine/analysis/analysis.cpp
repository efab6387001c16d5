#include "analysis/analysis.hpp"

#include <algorithm>

#include "analysis/contact_order.hpp"
#include "core/stopwatch.hpp"

namespace visaccess {
namespace {

// Runs oracle calls and keeps the split between environment passes and queries.
class TimedOracle {
public:
    TimedOracle(Oracle& oracle, Timing& timing, const AnalysisOptions& options)
        : oracle_(oracle), timing_(timing), options_(options) {}

    void prepare(const View& view, const Environment& env, double tolerance) {
        const Stopwatch t;
        oracle_.prepare(view, env, tolerance);
        timing_.environment_ms += t.elapsed_ms();
        ++timing_.environment_passes;
    }
    void add(const TriangleMesh& mesh) {
        const Stopwatch t;
        oracle_.add_to_environment(mesh);
        timing_.environment_ms += t.elapsed_ms();
    }
    std::uint64_t query(const View& view, const TriangleMesh& body, const Pose& pose, const QueryId& id) {
        QueryPicture picture;
        const Stopwatch t;
        const std::uint64_t n = oracle_.occluded_samples(body, pose, options_.pictures ? &picture : nullptr);
        timing_.query_ms += t.elapsed_ms();
        ++timing_.queries;
        if (options_.observer) options_.observer(id, view, n, options_.pictures ? &picture : nullptr);
        return n;
    }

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
    const Object& target = world.target_object();
    const AlignedBox target_box = target.local.bounds(), gripper_box = world.gripper.mesh.bounds();
    std::vector<Pose> gripper_poses;
    for (const auto& s : access.samples) gripper_poses.push_back(gripper_pose(s.point, access.direction, s.closing));
    AlignedBox bodies;
    for (const auto& c : target_box.corners()) bodies.extend(target.pose * c);
    for (const Pose& p : gripper_poses)
        for (const auto& c : gripper_box.corners()) bodies.extend(p * c);
    // The target lies in the workspace (checked at load), so every body point is within the
    // bodies' diagonal of it: that much depth on each side holds them all.
    const double margin = (bodies.max - bodies.min).norm() + world.settings.contact_tolerance;
    View view(access.direction, world.workspace, world.settings.resolution, margin);
    PixelRect region = view.footprint(target_box, target.pose);
    for (const Pose& p : gripper_poses) region = bounding_rect(region, view.footprint(gripper_box, p));
    view.narrow_region(region);
    return view;
}

AnalysisResult analyse(const World& world, Oracle& oracle, const AnalysisOptions& options) {
    const Stopwatch analysis;
    const Object& target = world.target_object();
    const AnalysisSettings& s = world.settings;
    AnalysisResult result;
    result.scene = world.name;
    result.oracle = oracle.name();
    result.target = target.id;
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
    result.timing.planes_ms = world.build_timing.planes_ms;
    result.timing.objects_ms = world.build_timing.objects_ms;
    result.timing.octree_ms = world.build_timing.octree_ms;
    TimedOracle timed(oracle, result.timing, options);
    oracle.set_conservative(s.conservative);

    const Environment object_env = object_test_environment(world);
    const Environment gripper_env = gripper_test_environment(world);
    for (const AccessInstance* access : access_in_priority_order(target)) {
        DirectionResult d;
        d.name = access->name;
        d.priority = access->priority;
        d.direction = access->direction;
        // Far mode (paper VII-C): once one access is found, the rest are not evaluated.
        if (s.mode == Mode::far && result.choice) {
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
            // Gripper visibility (paper VI): the target joins the environment.
            timed.add(target.world);
            for (std::size_t k : contact_order(access->samples, s.contact_order)) {
                const ContactSample& sample = access->samples[k];
                GripperTrial trial;
                trial.index = k;
                trial.point = sample.point;
                const Pose pose = gripper_pose(sample.point, access->direction, sample.closing);
                trial.occluded_samples = timed.query(view, world.gripper.mesh, pose, {d.name, "gripper", k});
                trial.accessible = trial.occluded_samples == 0;
                d.gripper.push_back(trial);
                if (trial.accessible && !d.accessible) {
                    d.accessible = true;
                    if (!result.choice) result.choice = Choice{result.directions.size(), d.gripper.size() - 1};
                    if (s.mode == Mode::far) break;
                }
            }
        }
        d.analysis_ms = direction.elapsed_ms();
        result.directions.push_back(std::move(d));
    }
    result.timing.analysis_ms = analysis.elapsed_ms();
    return result;
}

}  // namespace visaccess
