// The exact-geometry sweep on hand-made worlds, both methods: a 10 cm cube at the origin
// retreating along -x (access direction +x), contact tolerance 0.5 mm.
#include "check.hpp"
#include "visaccess/world/clip_geometry.hpp"
#include "visaccess/exact/exact_sweep.hpp"

using namespace visaccess;

namespace {

constexpr double kTolerance = 0.0005;
const Vec3 kAccess = Vec3::UnitX();

Clip workspace_clip(double half = 0.4) {
    Clip c;
    c.workspace.min = Vec3::Constant(-half);
    c.workspace.max = Vec3::Constant(half);
    return c;
}

// A plate across the retreat, `thickness` along x, its near face at x = `x`.
TriangleMesh plate(double x, double thickness) { return make_box({thickness, 0.3, 0.3}, {x - thickness / 2, 0, 0}); }

SweepVerdict sweep(const std::vector<NamedMesh>& pieces, const Clip& clip, SweepMethod method) {
    ExactEnvironment env(pieces, nullptr, clip, 0.0005);
    return env.sweep(make_box({0.1, 0.1, 0.1}), Pose::Identity(), kAccess, kTolerance, method, 0.0005);
}

void for_both_methods(const std::function<void(SweepMethod)>& body) {
    body(SweepMethod::continuous);
    body(SweepMethod::discrete);
}

}  // namespace

TEST_CASE(a_thin_plate_across_the_retreat_blocks) {
    const TriangleMesh p = plate(-0.2, 0.0001);
    for_both_methods([&](SweepMethod m) {
        const SweepVerdict v = sweep({{"plate", &p}}, workspace_clip(), m);
        CHECK(v.collides);
        CHECK_EQ(v.obstacle, std::string("plate"));
        // Discrete: the cube's sides first cut the plate; continuous: its back face passes it.
        if (m == SweepMethod::discrete) CHECK_NEAR(v.distance, 0.15, 0.0006);
        else CHECK_NEAR(v.distance, 0.25, 2e-5);
    });
}

TEST_CASE(a_needle_inside_the_footprint_blocks_the_continuous_sweep) {
    // 25 um thick, 2 cm long, wholly inside the cube's silhouette: no side of the cube cuts
    // it, only a back face sweeps over it.
    const TriangleMesh needle = make_box({0.000025, 0.02, 0.000025}, {-0.2, 0.01, -0.02});
    const SweepVerdict v = sweep({{"needle", &needle}}, workspace_clip(), SweepMethod::continuous);
    CHECK(v.collides);
    CHECK_NEAR(v.distance, 0.25, 2e-5);
}

TEST_CASE(the_nearest_of_two_obstacles_is_reported) {
    const TriangleMesh far = plate(-0.3, 0.01), near = plate(-0.1, 0.01);
    for_both_methods([&](SweepMethod m) {
        const SweepVerdict v = sweep({{"far", &far}, {"near", &near}}, workspace_clip(), m);
        CHECK(v.collides);
        CHECK_EQ(v.obstacle, std::string("near"));
    });
}

TEST_CASE(an_obstacle_behind_the_body_leaves_it_free) {
    const TriangleMesh p = plate(0.2, 0.01);
    for_both_methods([&](SweepMethod m) { CHECK(!sweep({{"behind", &p}}, workspace_clip(), m).collides); });
}

TEST_CASE(resting_and_sliding_contacts_stay_free) {
    // A wall against the back face, overlapping it by less than the tolerance, and a table
    // the cube slides along.
    const TriangleMesh wall = make_box({0.05, 0.3, 0.3}, {0.05 - 0.0003 + 0.025, 0, 0});
    const TriangleMesh table = make_box({0.8, 0.8, 0.02}, {0, 0, -0.06});
    for_both_methods([&](SweepMethod m) {
        CHECK(!sweep({{"wall", &wall}, {"table", &table}}, workspace_clip(), m).collides);
    });
}

TEST_CASE(a_wall_overlapping_the_back_by_more_than_the_tolerance_blocks) {
    const TriangleMesh wall = make_box({0.05, 0.3, 0.3}, {0.05 - 0.0008 + 0.025, 0, 0});
    for_both_methods([&](SweepMethod m) {
        const SweepVerdict v = sweep({{"wall", &wall}}, workspace_clip(), m);
        CHECK(v.collides);
        if (m == SweepMethod::discrete) CHECK_NEAR(v.distance, kTolerance, 1e-9);
        else CHECK_NEAR(v.distance, 0.0008, 2e-5);
    });
}

TEST_CASE(a_table_intruding_sideways_blocks) {
    // The cube sunk 0.1 mm into the table: sliding out scrapes it.
    const TriangleMesh table = make_box({0.8, 0.8, 0.02}, {0, 0, -0.06 + 0.0001});
    for_both_methods([&](SweepMethod m) { CHECK(sweep({{"table", &table}}, workspace_clip(), m).collides); });
}

TEST_CASE(an_obstacle_outside_the_workspace_is_free) {
    const TriangleMesh p = plate(-0.45, 0.01);
    for_both_methods([&](SweepMethod m) {
        CHECK(!sweep({{"outside", &p}}, workspace_clip(0.4), m).collides);
        CHECK(sweep({{"outside", &p}}, workspace_clip(0.46), m).collides);
    });
}

TEST_CASE(the_locality_sphere_clips) {
    const TriangleMesh p = plate(-0.2, 0.001);
    for_both_methods([&](SweepMethod m) {
        Clip c = workspace_clip();
        c.sphere_centre = Vec3::Zero();
        c.sphere_radius = 0.18;
        CHECK(!sweep({{"plate", &p}}, c, m).collides);
        c.sphere_radius = 0.25;
        CHECK(sweep({{"plate", &p}}, c, m).collides);
    });
}

TEST_CASE(octree_cells_are_one_piece_named_cell) {
    CellSet cells;
    cells.cells.push_back({Vec3(-0.2, 0.0, 0.0), 0.004, 0});
    cells.cells.push_back({Vec3(0.3, 0.3, 0.3), 0.004, 0});
    cells.bounds.extend(Vec3::Constant(-1));
    for_both_methods([&](SweepMethod m) {
        ExactEnvironment env({}, &cells, workspace_clip(), 0.0005);
        const SweepVerdict v = env.sweep(make_box({0.1, 0.1, 0.1}), Pose::Identity(), kAccess, kTolerance, m, 0.0005);
        CHECK(v.collides);
        CHECK_EQ(v.obstacle, std::string("cell"));
    });
}

TEST_CASE(clipping_keeps_the_part_inside) {
    const TriangleMesh p = make_box({1.0, 0.1, 0.1});
    const TriangleMesh cut = clip_to_region(p, workspace_clip(0.2), 0.001);
    const AlignedBox b = cut.bounds();
    CHECK_NEAR(b.min.x(), -0.2 - Clip::slack, 1e-12);
    CHECK_NEAR(b.max.x(), 0.2 + Clip::slack, 1e-12);
    CHECK_NEAR(b.max.y(), 0.05, 1e-12);
}

TEST_CASE(shrinking_moves_every_face_by_the_margin) {
    const TriangleMesh s = shrink_body(make_box({0.1, 0.2, 0.3}), 0.001);
    const AlignedBox b = s.bounds();
    CHECK_MATRIX_NEAR(b.max, Vec3(0.049, 0.099, 0.149), 1e-12);
    CHECK_MATRIX_NEAR(b.min, Vec3(-0.049, -0.099, -0.149), 1e-12);
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
