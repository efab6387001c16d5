// The environment as chunks (environment_chunks.hpp) and the view's depth limit. The scene,
// in millimetres, in a 100 mm workspace, looking down -z at 1 mm:
// - a cylinder of 600 segments (2400 triangles) wholly inside the workspace: split into
//   chunks of at most triangles_per_chunk;
// - a plate (x 80-110) crossing the workspace's x = 100 face: its face at x = 80 inside, the
//   one at x = 110 in no chunk (it cannot reach the clip region), the 8 others crossing;
// - a box wholly outside (x 120-130): in no chunk;
// - octree cells: 4 cubes of 10 mm inside (closed) and one (x -3 to 7) crossing the x = 0
//   face: its face at x = -3 in no chunk, the one at x = 7 inside (not closed), 8 crossing.
// Then the depth limit: a 10 mm cube at z 20-30 under a plate at z 80-82 (x < 50) counts
// 100 samples; a floor at z 0-2 lies beyond the cube's far side (depth 80 mm from the near
// plane at z 110 with the view's 10 mm margin, the cube's far side at 90 mm), so with the
// limit it is left out of the pass, and the count is the same.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <set>
#include <string>

#include "both_oracles.hpp"
#include "check.hpp"
#include "mm_scene.hpp"
#include "visaccess/core/splitmix64.hpp"
#include "visaccess/core/timers.hpp"
#include "visaccess/oracle/cell_selection.hpp"
#include "visaccess/oracle/environment_chunks.hpp"
#include "visaccess/oracle/gl/gl_oracle.hpp"
#include "visaccess/oracle/raycast/raycast_oracle.hpp"

using namespace visaccess;

namespace {

using test::at_mm;
using test::box_mm;
using test::mm;
AlignedBox workspace() { return test::workspace_100mm(); }

Clip clip_of(const AlignedBox& box) {
    Clip c;
    c.workspace = box;
    return c;
}

Cell cell_mm(double x, double y, double z) { return {Vec3(x, y, z) * mm, 10 * mm, 0}; }

struct ChunkScene {
    TriangleMesh cylinder = make_cylinder(0.02, 0.03, 600);
    TriangleMesh crossing = box_mm({80, 10, 10}, {110, 20, 12});
    TriangleMesh outside = box_mm({120, 10, 10}, {130, 20, 20});
    CellSet cells;
    ChunkScene() {
        cylinder = cylinder.transformed(at_mm(50, 50, 50));
        for (const double x : {20.0, 30.0, 40.0, 50.0}) cells.cells.push_back(cell_mm(x, 80, 80));
        cells.cells.push_back(cell_mm(2, 80, 80));  // reaches x = -3 mm
        cells.fingerprint = 1;
    }
    std::vector<const TriangleMesh*> meshes() const { return {&cylinder, &crossing, &outside}; }
};

}  // namespace

TEST_CASE(every_triangle_that_reaches_the_clip_lies_in_one_chunk_of_its_kind) {
    const ChunkScene s;
    const auto meshes = s.meshes();
    const ChunkedEnvironment e(meshes, &s.cells, clip_of(workspace()));
    std::size_t closed = 0, inside = 0, straddling = 0;
    std::uint32_t next = 0;
    for (const EnvironmentChunk& c : e.chunks) {
        CHECK_EQ(c.first, next);  // chunk after chunk, no index left out
        next += c.count;
        CHECK(c.count > 0 && c.count <= 3 * ChunkedEnvironment::triangles_per_chunk);
        CHECK(!c.closed || c.inside_clip);
        (c.closed ? closed : c.inside_clip ? inside : straddling) += c.count / 3;
        for (std::uint32_t i = c.first; i < c.first + c.count; ++i) {
            const std::uint32_t v = e.indices[i];
            const Vec3 p(e.positions[3 * v], e.positions[3 * v + 1], e.positions[3 * v + 2]);
            CHECK(((p.array() >= c.bounds.min.array()) && (p.array() <= c.bounds.max.array())).all());
        }
    }
    CHECK_EQ(std::size_t{next}, e.indices.size());
    CHECK_EQ(closed, 4u * 12);                           // the 4 cubes inside
    CHECK_EQ(inside, s.cylinder.triangles.size() + 2 + 2);  // the plate's face at x = 80 mm, the cube's at x = 7 mm
    CHECK_EQ(straddling, 8u + 8);  // the plate's and the crossing cube's faces across the boundary
    CHECK(e.chunks.size() >= s.cylinder.triangles.size() / ChunkedEnvironment::triangles_per_chunk);
    // Every kept triangle once: the triangles, as sets of corner positions, are distinct.
    std::set<std::vector<float>> seen;
    for (std::size_t t = 0; t < e.indices.size(); t += 3) {
        std::vector<float> corners;
        for (int k = 0; k < 3; ++k)
            for (int a = 0; a < 3; ++a) corners.push_back(e.positions[3 * e.indices[t + k] + a]);
        CHECK(seen.insert(corners).second);
    }
}

// A cell's face carries its outward normal's axis (the blocked proof reads it instead of the
// vertices): exactly the direction of its corners' cross product, for the closed cubes and
// for the one crossing the clip alike; a mesh's triangle carries none.
TEST_CASE(a_cells_face_carries_its_normals_axis_and_a_meshs_triangle_none) {
    const ChunkScene s;
    const auto meshes = s.meshes();
    const ChunkedEnvironment e(meshes, &s.cells, clip_of(workspace()));
    CHECK_EQ(e.cube_axis.size(), e.indices.size() / 3);
    std::size_t tagged = 0;
    std::set<int> axes;
    for (std::size_t t = 0; t < e.cube_axis.size(); ++t) {
        Vec3 p[3];
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = e.indices[3 * t + k];
            p[k] = Vec3(e.positions[3 * v], e.positions[3 * v + 1], e.positions[3 * v + 2]);
        }
        const Vec3 n = (p[1] - p[0]).cross(p[2] - p[0]);
        const int axis = e.cube_axis[t];
        if (axis == 0) continue;
        ++tagged;
        axes.insert(axis);
        const int k = std::abs(axis) - 1;
        CHECK(n[k] * axis > 0);  // the sign of the normal along its axis
        CHECK_EQ(n[(k + 1) % 3], 0.0);
        CHECK_EQ(n[(k + 2) % 3], 0.0);
    }
    CHECK_EQ(tagged, 4u * 12 + 2 + 8);  // the cubes inside, and the kept faces of the crossing one
    CHECK_EQ(axes.size(), 6u);          // all six directions
}

// A floor's faces are wider than two cells of the grid: each lies in a chunk of its own, so
// that the small boxes standing on it are culled by their own bounds, not the floor's.
TEST_CASE(a_triangle_wider_than_two_cells_makes_a_chunk_of_its_own) {
    const TriangleMesh floor = box_mm({0, 0, 0}, {100, 100, 2});
    std::vector<TriangleMesh> boxes;
    for (int k = 0; k < 5; ++k) boxes.push_back(box_mm({10.0 + 18 * k, 40, 2}, {15.0 + 18 * k, 45, 7}));
    std::vector<const TriangleMesh*> meshes{&floor};
    for (const TriangleMesh& b : boxes) meshes.push_back(&b);
    const ChunkedEnvironment e(meshes, nullptr, clip_of(workspace()));
    std::size_t wide = 0;
    for (const EnvironmentChunk& c : e.chunks) {
        const Vec3 size = c.bounds.max - c.bounds.min;
        if (size.x() < 0.05 && size.y() < 0.05) continue;  // the boxes' chunks
        CHECK_EQ(c.count, 3u);  // one of the floor's triangles
        ++wide;
    }
    CHECK_EQ(wide, 12u);  // all of them: each is 100 mm long along some axis
}

// The chunk tree culls whole runs of chunks at once; it must never cull one that the view
// may draw. 1000 small boxes scattered through the workspace, seen from six directions
// with regions and depth limits drawn at random: the selection is exactly the chunks that
// pass the test one by one, in order, and most views leave most of them out.
TEST_CASE(the_chunk_tree_culls_no_chunk_a_view_may_draw) {
    SplitMix64 random{7};
    std::vector<TriangleMesh> boxes;
    for (int i = 0; i < 1000; ++i) {
        const Vec3 lo(random.uniform(0, 95), random.uniform(0, 95), random.uniform(0, 95));
        boxes.push_back(box_mm(lo, lo + Vec3::Constant(random.uniform(1, 5))));
    }
    std::vector<const TriangleMesh*> meshes;
    for (const TriangleMesh& b : boxes) meshes.push_back(&b);
    const ChunkedEnvironment e(meshes, nullptr, clip_of(workspace()));
    CHECK(e.chunks.size() > 100u);
    int views = 0, culling = 0, drawing = 0;
    for (const Vec3& d : std::vector<Vec3>{Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitY(), Vec3::UnitZ(), -Vec3::UnitZ()}) {
        for (int k = 0; k < 20; ++k, ++views) {
            View view(d, workspace(), mm, 0.01);
            const int x0 = int(random.below(90)), y0 = int(random.below(90));
            view.narrow_region({x0, y0, x0 + 1 + int(random.below(40)), y0 + 1 + int(random.below(40))});
            view.narrow_depth(random.uniform(0.01, 0.12));
            const double tolerance = 0.5 * mm, cutoff = view.environment_cutoff(tolerance);
            ChunkSelection expected;
            for (std::uint32_t c = 0; c < e.chunks.size(); ++c)
                if (may_reach_region_before(view, e.chunks[c].bounds, cutoff)) expected.inside_clip.push_back(c);
            const ChunkSelection got = e.select(view, tolerance);
            CHECK(got.closed.empty() && got.straddling.empty());  // boxes inside the workspace
            CHECK(got.inside_clip == expected.inside_clip);
            culling += expected.inside_clip.size() * 4 < e.chunks.size();
            drawing += !expected.inside_clip.empty();
        }
    }
    std::printf("%zu chunks; of %d views, %d draw some, %d leave out three quarters or more\n", e.chunks.size(), views,
                drawing, culling);
    CHECK(culling > views / 2);
    CHECK(drawing > views / 2);
}

TEST_CASE(the_same_environment_and_clip_give_the_same_key) {
    const ChunkScene s;
    const auto meshes = s.meshes();
    const Clip clip = clip_of(workspace());
    CHECK_EQ(ChunkedEnvironment::key(meshes, &s.cells, clip), ChunkedEnvironment(meshes, &s.cells, clip).key());
    Clip sphere = clip;
    sphere.sphere_centre = Vec3(0.05, 0.05, 0.05);
    sphere.sphere_radius = 0.04;
    CHECK(ChunkedEnvironment::key(meshes, &s.cells, clip) != ChunkedEnvironment::key(meshes, &s.cells, sphere));
    CHECK(ChunkedEnvironment::key(meshes, &s.cells, clip) != ChunkedEnvironment::key(meshes, nullptr, clip));
}

TEST_CASE(a_view_selects_no_chunk_beyond_its_depth_limit) {
    const TriangleMesh plate = box_mm({0, 0, 80}, {50, 100, 82}), floor = box_mm({0, 0, 0}, {100, 100, 2});
    const std::vector<const TriangleMesh*> meshes{&plate, &floor};
    const ChunkedEnvironment e(meshes, nullptr, clip_of(workspace()));
    View view(-Vec3::UnitZ(), workspace(), mm, 0.01);
    CHECK_EQ(e.select(view, 0.0).triangles, 24u);
    const TriangleMesh cube = box_mm({0, 0, 0}, {10, 10, 10});
    view.narrow_depth(view.depth_span(cube.bounds(), at_mm(20, 40, 20)).second);
    CHECK_NEAR(view.depth_limit(), 0.09, 1e-12);  // z 20 mm, from the near plane at z 110 mm
    CHECK_EQ(e.select(view, 0.0).triangles, 12u);      // the plate alone
    // A query reaching past the limit is a logic error, never a silent count.
    CHECK_THROWS(OracleFailure, view.query_footprint(cube.bounds(), at_mm(20, 40, 10)));
    CHECK_EQ(view.query_footprint(cube.bounds(), at_mm(20, 40, 20)).area(), view.footprint(cube.bounds(), at_mm(20, 40, 20)).area());
}

// Both oracles count the same with the limit as without it; GL draws fewer triangles.
TEST_CASE(the_depth_limit_changes_no_count) {
    const TriangleMesh plate = box_mm({0, 0, 80}, {50, 100, 82}), floor = box_mm({0, 0, 0}, {100, 100, 2});
    const TriangleMesh cube = box_mm({0, 0, 0}, {10, 10, 10});
    Environment env;
    env.clip = clip_of(workspace());
    env.meshes = {&plate, &floor};
    const View full(-Vec3::UnitZ(), workspace(), mm, 0.01);
    View limited = full;
    limited.narrow_depth(full.depth_span(cube.bounds(), at_mm(45, 40, 20)).second);
    for (const auto& oracle : test::both_oracles()) {
        std::uint64_t counts[2], drawn[2];
        for (int k = 0; k < 2; ++k) {
            const StatsSnapshot before = StatsSnapshot::now();
            oracle->prepare(k == 0 ? full : limited, env, 0.5 * mm);
            counts[k] = oracle->occluded_samples(cube, at_mm(20, 40, 20));
            const std::uint64_t half = oracle->occluded_samples(cube, at_mm(45, 40, 20));
            CHECK_EQ(half, 50u);
            drawn[k] = StatsSnapshot::now().since(before).counter("gl.triangles_drawn");
        }
        CHECK_EQ(counts[0], 100u);
        CHECK_EQ(counts[1], counts[0]);
        if (oracle->name() == "gl") CHECK_EQ(drawn[0] - drawn[1], 12u);  // the floor's
    }
}

// Environment lying less than the contact tolerance nearer than the bodies' far side
// (View::environment_cutoff) cannot make a sample pass: a support under the target, as a
// table under a box seen from above, is left out of the pass, and a pass left with nothing
// to draw clears nothing and issues no query. A 10 mm cube rests on a floor (z 0-2) with
// its bottom at z 2, depth 108 mm; tolerance 0.5 mm, so the cut-off lies at 107.75 mm.
TEST_CASE(a_support_behind_the_bodies_is_left_out_and_changes_no_count) {
    const TriangleMesh cube = box_mm({0, 0, 0}, {10, 10, 10});
    const Pose resting = at_mm(20, 40, 2);  // x 20-30, y 40-50, z 2-12 (the box's corner at its origin)
    const TriangleMesh floor = box_mm({0, 0, 0}, {100, 100, 2});
    const TriangleMesh sunk_within = box_mm({0, 0, 0}, {100, 100, 2.3});   // 0.3 mm into the cube: within the tolerance
    const TriangleMesh sunk_beyond = box_mm({0, 0, 0}, {100, 100, 2.8});   // 0.8 mm: beyond it
    const View full(-Vec3::UnitZ(), workspace(), mm, 0.01);
    View limited = full;
    limited.narrow_region(full.footprint(cube.bounds(), resting));
    limited.narrow_depth(full.depth_span(cube.bounds(), resting).second);
    CHECK_NEAR(limited.environment_cutoff(0.5 * mm), 0.10775, 1e-12);
    const struct {
        const TriangleMesh* support;
        std::uint64_t count;
        std::uint64_t limited_triangles;  // GL's in the limited view: the support's top face (its only
                                          // chunk in the region and before the cut-off), the cube's 12
    } cases[] = {{&floor, 0, 0}, {&sunk_within, 0, 2 + 12}, {&sunk_beyond, 100, 2 + 12}};
    for (const auto& oracle : test::both_oracles())
        for (const auto& c : cases) {
            Environment env;
            env.clip = clip_of(workspace());
            env.meshes = {c.support};
            const View* views[] = {&full, &limited};
            for (const View* view : views) {
                const StatsSnapshot before = StatsSnapshot::now();
                oracle->prepare(*view, env, 0.5 * mm);
                CHECK_EQ(oracle->occluded_samples(cube, resting), c.count);
                const StatsSnapshot work = StatsSnapshot::now().since(before);
                if (oracle->name() != "gl" || view != &limited) continue;
                CHECK_EQ(work.counter("gl.triangles_drawn"), c.limited_triangles);
                if (c.support == &floor) {  // nothing to draw: nothing cleared, no query run
                    CHECK_EQ(work.counter("gl.depth_pixels_cleared"), 0u);
                    CHECK_EQ(work.counter("gl.queries_issued"), 0u);
                }
            }
        }
}

// GL clears and queries only over what it drew since prepare(): elsewhere the depth stays at
// the far plane, where no sample can pass. A 20 mm plate at z 60-62 over x, y 10-30; a cube
// half under it (50 samples) and one far from it (0, without a query), then a block added
// to the environment over the second: the same counts as the ray caster's.
TEST_CASE(queries_count_only_over_what_was_drawn) {
    const TriangleMesh plate = box_mm({10, 10, 60}, {30, 30, 62}), block = box_mm({60, 60, 40}, {80, 80, 45});
    const TriangleMesh cube = box_mm({0, 0, 0}, {10, 10, 10});
    const BodyQuery queries[] = {{&cube, at_mm(25, 15, 20)}, {&cube, at_mm(65, 65, 20)}};  // x 25-35; 65-75
    Environment env;
    env.clip = clip_of(workspace());
    env.meshes = {&plate};
    const View view(-Vec3::UnitZ(), workspace(), mm, 0.01);
    for (const auto& oracle : test::both_oracles()) {
        const bool gl = oracle->name() == "gl";
        StatsSnapshot before = StatsSnapshot::now();
        oracle->prepare(view, env, 0.5 * mm);
        const auto counts = oracle->batch_occluded_samples(queries);
        StatsSnapshot work = StatsSnapshot::now().since(before);
        CHECK_EQ(counts[0], 50u);
        CHECK_EQ(counts[1], 0u);
        // Pinned, not taken from View::footprint (which GL itself uses): the plate's 20 x 20 mm
        // at 1 mm, grown by a pixel each side (22 x 22; the comment here said 24 x 24, which
        // nothing checked), of the region's 100 x 100.
        const std::uint64_t plate_pixels = 22 * 22;
        CHECK_EQ(static_cast<std::uint64_t>(view.footprint(plate.bounds()).area()), plate_pixels);
        if (gl) {
            CHECK_EQ(work.counter("gl.depth_pixels_cleared"), plate_pixels);
            CHECK_EQ(work.counter("gl.queries_issued"), 1u);
        }
        before = StatsSnapshot::now();
        oracle->add_to_environment(block);
        CHECK_EQ(oracle->occluded_samples(*queries[1].body, queries[1].pose), 100u);
        CHECK_EQ(oracle->occluded_samples(*queries[0].body, queries[0].pose), 50u);
        work = StatsSnapshot::now().since(before);
        if (gl) {  // the rect around both, less the plate's already cleared
            // The plate (x, y 9-31 px) and the block (59-81 px) together: 72 x 72 pixels.
            const PixelRect both = bounding_rect(view.footprint(plate.bounds()), view.footprint(block.bounds()));
            CHECK_EQ(both.area(), 72 * 72);
            CHECK_EQ(work.counter("gl.depth_pixels_cleared"), std::uint64_t{72 * 72} - plate_pixels);
            CHECK_EQ(work.counter("gl.queries_issued"), 2u);
        }
    }
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
