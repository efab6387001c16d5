// A batch of queries answers what the same queries answer one by one, in every oracle and
// mode: GL issuing them all before reading any, the ray caster side by side on any number
// of threads. The scene, looking down -z at 1 mm over a 10 cm workspace: a plate over half
// the workspace (x < 50 mm) at z 80-82 mm, and 10 x 10 x 10 mm cubes below it at x from
// 20 mm (under the plate: 100 samples) through 45 mm (half under it: 50) to 70 mm (free:
// 0), one asked twice, an empty body (0), and one whose edge lies on a column of pixel
// centres (whatever the rasterizer's tie rule gives, the batch must give the same).
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "check.hpp"
#include "mm_scene.hpp"
#include "visaccess/core/timers.hpp"
#include "visaccess/oracle/gl/gl_oracle.hpp"
#include "visaccess/oracle/raycast/raycast_oracle.hpp"

using namespace visaccess;

namespace {

using test::at_mm;
using test::box_mm;
using test::mm;
using Factory = std::function<std::unique_ptr<Oracle>()>;

struct Scene {
    AlignedBox workspace;
    TriangleMesh plate = box_mm({0, 0, 80}, {50, 100, 82});
    TriangleMesh cube = box_mm({0, 0, 0}, {10, 10, 10});
    TriangleMesh empty;
    std::vector<BodyQuery> queries;
    Scene() {
        workspace.min = Vec3::Zero();
        workspace.max = Vec3(0.1, 0.1, 0.1);
        for (const double x : {20.0, 45.0, 70.0, 30.0, 45.0}) queries.push_back({&cube, at_mm(x, 40, 20)});
        queries.push_back({&empty, Pose::Identity()});
        queries.push_back({&cube, at_mm(44.5, 10, 30)});  // a column of pixel centres on its edge x = 54.5
    }
    View view() const { return View(-Vec3::UnitZ(), workspace, mm, 0.05); }
    void prepare(Oracle& oracle) const {
        Environment env;
        env.clip.workspace = workspace;
        env.meshes = {&plate};
        oracle.prepare(view(), env, 0.5 * mm);
    }
};

std::vector<std::uint64_t> one_by_one(Oracle& oracle, const Scene& s) {
    std::vector<std::uint64_t> counts;
    for (const BodyQuery& q : s.queries) counts.push_back(oracle.occluded_samples(*q.body, q.pose));
    return counts;
}

void run(const char* name, const Factory& make) {
    const Scene s;
    for (const bool conservative : {false, true}) {
        std::unique_ptr<Oracle> single = make(), batched = make();
        single->set_conservative(conservative);
        batched->set_conservative(conservative);
        s.prepare(*single);
        s.prepare(*batched);
        const StatsSnapshot before_single = StatsSnapshot::now();
        const std::vector<std::uint64_t> expected = one_by_one(*single, s);
        const StatsSnapshot single_work = StatsSnapshot::now().since(before_single);
        const StatsSnapshot before_batch = StatsSnapshot::now();
        const std::vector<std::uint64_t> counts = batched->batch_occluded_samples(s.queries);
        const StatsSnapshot batch_work = StatsSnapshot::now().since(before_batch);
        std::printf("  %-8s %-12s", name, conservative ? "conservative" : "plain");
        for (const std::uint64_t n : counts) std::printf(" %llu", static_cast<unsigned long long>(n));
        std::printf("\n");
        CHECK_EQ(counts.size(), s.queries.size());
        CHECK(counts == expected);
        // The hand counts at pixel centres: under the plate, half under it, free, under it,
        // the repeat, empty. The conservative rule counts per triangle and pixel square, so
        // there only the verdicts are known by hand.
        if (!conservative) {
            CHECK_EQ(counts[0], 100u);
            CHECK_EQ(counts[1], 50u);
            CHECK_EQ(counts[3], 100u);
        }
        CHECK(counts[0] > 0 && counts[1] > 0 && counts[3] > 0);
        CHECK_EQ(counts[2], 0u);
        CHECK_EQ(counts[4], counts[1]);
        CHECK_EQ(counts[5], 0u);
        // The same work as one by one: rays cast and triangles drawn.
        CHECK_EQ(batch_work.counter("raycast.rays_cast"), single_work.counter("raycast.rays_cast"));
        CHECK_EQ(batch_work.counter("gl.triangles_drawn"), single_work.counter("gl.triangles_drawn"));
        // A second batch on the same environment (the ray caster's depths memoised) agrees too.
        CHECK(batched->batch_occluded_samples(s.queries) == expected);
    }
}

// A batch with one query outside the view's region is refused whole, never read as 0.
void run_refusal(const Factory& make) {
    const Scene s;
    std::unique_ptr<Oracle> oracle = make();
    View narrowed = s.view();
    AlignedBox corner;
    corner.min = Vec3::Zero();
    corner.max = Vec3(0.03, 0.03, 0.03);
    narrowed.narrow_region(narrowed.footprint(corner));
    Environment env;
    env.clip.workspace = s.workspace;
    oracle->prepare(narrowed, env, 0.5 * mm);
    const std::vector<BodyQuery> batch{{&s.cube, at_mm(5, 5, 5)}, {&s.cube, at_mm(70, 40, 20)}};
    CHECK_THROWS(OracleFailure, oracle->batch_occluded_samples(batch));
}

// The OSMesa oracle; on a machine without that context, a skip with the reason.
std::unique_ptr<Oracle> osmesa_or_skip() {
    try {
        return make_gl_oracle(GlBackend::osmesa);
    } catch (const ContextUnavailable& e) {
        SKIP(std::string("no osmesa context: ") + e.what());
    }
}

// Queries submitted on one view and collected after another view (another grid, another
// environment) was prepared and asked: each counts against the environment it was asked
// on, as batches on each alone do; and an empty collect() after it.
void run_submitted_across_views(const Factory& make) {
    const Scene s;
    std::unique_ptr<Oracle> reference = make(), deferred = make();
    s.prepare(*reference);
    const std::vector<std::uint64_t> plate = reference->batch_occluded_samples(s.queries);
    // The second view: 2 mm pixels, no plate (every cube free).
    const View coarse = View(-Vec3::UnitZ(), s.workspace, 2 * mm, 0.05);
    Environment empty;
    empty.clip.workspace = s.workspace;
    reference->prepare(coarse, empty, 0.5 * mm);
    const std::vector<std::uint64_t> none = reference->batch_occluded_samples(s.queries);

    s.prepare(*deferred);
    deferred->submit(s.queries);
    deferred->prepare(coarse, empty, 0.5 * mm);
    deferred->submit(s.queries);
    const std::vector<std::uint64_t> counts = deferred->collect();
    REQUIRE(counts.size() == 2 * s.queries.size());
    CHECK(std::vector<std::uint64_t>(counts.begin(), counts.begin() + s.queries.size()) == plate);
    CHECK(std::vector<std::uint64_t>(counts.begin() + s.queries.size(), counts.end()) == none);
    CHECK_EQ(plate[0], 100u);
    CHECK_EQ(none[0], 0u);
    CHECK(deferred->collect().empty());
}

}  // namespace

// The ray caster's cases and GL's apart: a machine without OSMesa skips GL's alone, and
// the ray caster's checks are never hidden behind that skip.
TEST_CASE(raycast_queries_submitted_on_one_view_count_there_after_another_is_prepared) {
    run_submitted_across_views([] { return make_raycast_oracle(2); });
}

TEST_CASE(gl_queries_submitted_on_one_view_count_there_after_another_is_prepared) {
    run_submitted_across_views(osmesa_or_skip);
}

TEST_CASE(raycast_batches_match_queries_one_by_one_on_any_thread_count) {
    for (const unsigned threads : {1u, 2u}) {
        const std::string name = "raycast" + std::to_string(threads);
        run(name.c_str(), [threads] { return make_raycast_oracle(threads); });
    }
    run_refusal([] { return make_raycast_oracle(2); });
}

TEST_CASE(gl_batches_match_queries_one_by_one) {
    run("osmesa", osmesa_or_skip);
    run_refusal(osmesa_or_skip);
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
