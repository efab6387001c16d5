// The work an analysis may cost, counted before any rendering (analysis/work_bound.hpp), on
// a world whose views and footprints can be counted by hand.
#include "visaccess/analysis/work_bound.hpp"
#include "check.hpp"

using namespace visaccess;

namespace {

// A 10 cm workspace at 1 mm, a 20 mm cube target at its centre, seen from above (-z): the
// grid's x and y are the world's, so the cube covers grid x and y in [40, 60] and its
// footprint (covered centres and one pixel of slack each side) is 22 x 22 pixels. The
// gripper, a 10 mm cube, at the middle of the target's top covers [45, 55]: 12 x 12.
World counted_world(std::size_t samples_a, std::size_t samples_b) {
    World w;
    w.workspace.min = Vec3::Zero();
    w.workspace.max = Vec3::Constant(0.1);
    w.settings.resolution = 0.001;
    Object cube;
    cube.id = "cube";
    cube.local = make_box({0.02, 0.02, 0.02});
    cube.pose = Pose(Eigen::Translation3d(0.05, 0.05, 0.05));
    cube.world = cube.local.transformed(cube.pose);
    const ContactSample top{Vec3(0.05, 0.05, 0.06), Vec3::UnitX()};
    for (const auto& [name, n] : {std::pair{"a", samples_a}, std::pair{"b", samples_b}}) {
        AccessInstance a;
        a.name = name;
        a.direction = -Vec3::UnitZ();
        a.samples.assign(n, top);
        cube.access.push_back(a);
    }
    w.objects = {cube};
    w.gripper.mesh = make_box({0.01, 0.01, 0.01}, {0, 0, 0.005});
    w.gripper.finger_length = 0.06;
    return w;
}

}  // namespace

TEST_CASE(queries_are_one_per_access_and_one_per_sample) {
    const World w = counted_world(1, 3);
    CHECK_EQ(queries_per_sample(w), 1u);
    const WorkBound b = analysis_work_bound(w);
    CHECK_EQ(b.access, 2u);
    CHECK_EQ(b.samples, 4u);
    CHECK_EQ(b.queries, 6u);  // 2 object queries + 4 gripper queries
    // The cheap count agrees, and makes no view.
    const WorkBound q = query_bound(w);
    CHECK_EQ(q.queries, b.queries);
    CHECK_EQ(q.samples, b.samples);
    CHECK_EQ(q.pixels, 0u);
}

TEST_CASE(pixels_are_two_passes_over_the_region_and_every_footprint) {
    // Each region is the target's 22 x 22 (the gripper's 12 x 12 lies inside it):
    // a: 2 * 484 + 484 + 144 = 1596; b: 2 * 484 + 484 + 3 * 144 = 1884.
    CHECK_EQ(analysis_work_bound(counted_world(1, 3)).pixels, 1596u + 1884u);
}

TEST_CASE(quality_counts_the_stand_off_bisection) {
    // The final pose, a finger length (60 mm) back, and the stand-off bisected to 1 mm:
    // ceil(log2 60) = 6 halvings: 8 queries a sample, each over the same footprint (a
    // stand-off moves along the view's axis).
    World w = counted_world(1, 3);
    w.settings.quality = true;
    CHECK_EQ(queries_per_sample(w), 8u);
    const WorkBound b = analysis_work_bound(w);
    CHECK_EQ(b.queries, 2u + 4u * 8u);
    CHECK_EQ(b.pixels, 2u * 3u * 484u + 4u * 8u * 144u);
    // A finger shorter than a pixel has nothing to bisect: the final pose and one back.
    w.gripper.finger_length = 0.0005;
    CHECK_EQ(queries_per_sample(w), 2u);
}

TEST_CASE(clearance_counts_the_growth_bisection) {
    // Growth in [0, 50 mm] bisected to 1 mm: ceil(log2 50) = 6 halvings and 50 mm itself,
    // 1 + 7 = 8 queries a sample; with quality too, 1 + 7 + 7 = 15. Every footprint is the
    // gripper's grown by 50 mm on x and y (a 110 mm square, 112 pixels with the slack)
    // clamped to the 100-pixel grid.
    World w = counted_world(1, 3);
    w.gripper.sideways = sideways_offsets(w.gripper.mesh);
    w.settings.clearance = true;
    CHECK_EQ(queries_per_sample(w), 8u);
    const WorkBound b = analysis_work_bound(w);
    CHECK_EQ(b.queries, 2u + 4u * 8u);
    CHECK_EQ(b.pixels, 2u * (2u * 10000u + 484u) + 4u * 8u * 10000u);
    w.settings.quality = true;
    CHECK_EQ(queries_per_sample(w), 15u);
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
