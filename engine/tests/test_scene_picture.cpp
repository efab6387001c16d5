// Scene pictures (visaccess render): that the picture is the scene. On a small scene worked
// out by hand, the target, an obstacle, the table and the background are where their
// projections say, in their own colours; after an analysis the blocked direction's arrow is
// red, the free one's green, the gripper drawn at the chosen sample; GL and the ray caster
// draw the same picture; a render leaves the GL oracle's counts as they were; a captured
// scene's points are sorted as its pipeline sorted them.
#include <algorithm>
#include <cstdlib>
#include <fstream>

#include "both_oracles.hpp"
#include "check.hpp"
#include "scratch_dir.hpp"
#include "source_dir.hpp"
#include "visaccess/analysis/analysis.hpp"
#include "visaccess/io/scene_loader.hpp"
#include "visaccess/report/scene_picture.hpp"

using namespace visaccess;
namespace fs = std::filesystem;

namespace {

// A 10 cm box on a table, a wall 21 cm to its +x side. Access "down" (from above) is free;
// access "-x" (the gripper coming from +x, the box pulled out toward +x) meets the wall.
const char* scene_yaml = R"(format: visaccess/scene-1
name: picture_check
workspace: {min: [-0.3, -0.3, -0.02], max: [0.3, 0.3, 0.4]}
analysis: {resolution: 0.002}
gripper:
  format: visaccess/gripper-1
  id: jaw
  parallel_jaw: {opening: 0.12, finger: {length: 0.04, width: 0.02, thickness: 0.01}, palm: {size: [0.16, 0.04, 0.03]}}
target: box
objects:
  - id: box
    model: box.yaml
    pose: {position: [0, 0, 0.05]}
planes:
  - id: table
    polygon: [[-0.3, -0.3, 0], [0.3, -0.3, 0], [0.3, 0.3, 0], [-0.3, 0.3, 0]]
obstacles:
  - box: {size: [0.02, 0.3, 0.25]}
    pose: {position: [0.26, 0, 0.125]}
)";
const char* object_yaml = R"(format: visaccess/object-1
id: box
shape: {box: {size: [0.1, 0.1, 0.1]}}
accessibility:
  - name: down
    direction: [0, 0, -1]
    priority: 2
    contact_curve: {points: [[0, 0, 0.05]], closing: [1, 0, 0]}
  - name: "-x"
    direction: [-1, 0, 0]
    priority: 1
    contact_curve: {points: [[0.05, 0, 0]], closing: [0, 0, 1]}
)";

World picture_world(const test::ScratchDir& scratch) {
    std::ofstream(scratch.dir / "scene.yaml") << scene_yaml;
    std::ofstream(scratch.dir / "box.yaml") << object_yaml;
    return load_scene(scratch.dir / "scene.yaml");
}

Rgb8 pixel(const RgbImage& img, int x, int y) {
    const std::size_t i = (static_cast<std::size_t>(y) * img.width + x) * 3;
    return {img.rgb[i], img.rgb[i + 1], img.rgb[i + 2]};
}

// A lit face of colour `base`: base scaled by one brightness in [0.55, 1] (the picture's
// light), each channel rounded.
bool lit_as(Rgb8 p, Rgb base) {
    const int b[3] = {base.r, base.g, base.b};
    const int m = int(std::max_element(b, b + 3) - b);
    const double k = double(p[m]) / b[m];
    if (k < 0.54 || k > 1.01) return false;
    for (int c = 0; c < 3; ++c)
        if (std::abs(p[c] - b[c] * k) > 2.5) return false;
    return true;
}

// The colour of the picture where world point `w` lands.
Rgb8 at(const ScenePicture& pic, const Vec3& w) {
    const auto px = pic.pixel_of(w);
    REQUIRE(px.has_value());
    REQUIRE(px->first >= 0 && px->first < pic.image.width && px->second >= pic.view_top &&
            px->second < pic.view_top + pic.camera.height);
    return pixel(pic.image, px->first, px->second);
}

std::size_t count_exact(const RgbImage& img, Rgb c) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < img.rgb.size(); i += 3) n += img.rgb[i] == c.r && img.rgb[i + 1] == c.g && img.rgb[i + 2] == c.b;
    return n;
}

}  // namespace

TEST_CASE(the_picture_shows_each_part_where_its_projection_says) {
    const test::ScratchDir scratch("scene_picture_parts");
    const World world = picture_world(scratch);
    for (auto& oracle : test::both_oracles()) {
        const ScenePicture pic = render_scene_picture(world, nullptr, *oracle, {640, 480});
        CHECK_EQ(pic.image.width, 640);
        CHECK(lit_as(at(pic, {-0.03, 0.03, 0.1}), scene_colours::target));       // the box's top face
        CHECK(lit_as(at(pic, {0.26, 0.0, 0.25}), scene_colours::obstacle));      // the wall's top
        CHECK(lit_as(at(pic, {-0.15, 0.15, 0.0}), scene_colours::plane));        // the table, behind the box
        CHECK(!lit_as(at(pic, {-0.15, 0.15, 0.0}), scene_colours::target));
        const Rgb8 corner = pixel(pic.image, 0, pic.view_top);                   // nothing drawn there
        CHECK(corner == Rgb8({scene_colours::background.r, scene_colours::background.g, scene_colours::background.b}));
        CHECK_EQ(pic.caption[0], std::string("picture_check | target box | no analysis"));
        CHECK(pic.caption[1].find(" | drawn by " + oracle->renderer().substr(0, oracle->renderer().find(" ("))) !=
              std::string::npos);
        // The workspace's edges are drawn: its near bottom corner's pixel is workspace grey.
        const Rgb8 edge = at(pic, {0.3, -0.3, 0.4});
        CHECK(edge == Rgb8({scene_colours::workspace.r, scene_colours::workspace.g, scene_colours::workspace.b}));
    }
}

TEST_CASE(after_an_analysis_the_arrows_say_the_verdicts_and_the_gripper_is_at_its_sample) {
    const test::ScratchDir scratch("scene_picture_verdicts");
    const World world = picture_world(scratch);
    for (auto& oracle : test::both_oracles()) {
        const AnalysisResult r = analyse(world, *oracle);
        REQUIRE(r.choice.has_value());
        CHECK_EQ(r.directions[r.choice->direction].name, std::string("down"));
        CHECK(!r.directions[1].retrievable);  // -x: the wall
        const ScenePicture pic = render_scene_picture(world, &r, *oracle, {640, 480});
        CHECK_EQ(pic.caption[0], std::string("picture_check | target box | accessible along down (sample 0)"));
        // Arrow midpoints: the box's half-diagonal 0.0866 m, arrows 0.104 m long from 0.0156 m off it.
        const double mid = 0.0866 + 0.0156 + 0.052;
        CHECK(lit_as(at(pic, {mid, 0, 0.05}), scene_colours::blocked));
        CHECK(lit_as(at(pic, {0, 0, 0.05 + mid}), scene_colours::accessible));
        // The gripper at the top face's centre: its palm's front face (y = -0.02), 1.5 cm above.
        CHECK(lit_as(at(pic, {0.0, -0.02, 0.115}), scene_colours::gripper));
        CHECK(!lit_as(at(pic, {0.0, -0.02, 0.115}), scene_colours::target));
    }
}

TEST_CASE(gl_and_the_ray_caster_draw_the_same_picture) {
    const test::ScratchDir scratch("scene_picture_oracles");
    const World world = picture_world(scratch);
    auto oracles = test::both_oracles();
    if (oracles.size() < 2) SKIP("no GL context");
    const ScenePicture a = render_scene_picture(world, nullptr, *oracles[0], {480, 360});
    const ScenePicture b = render_scene_picture(world, nullptr, *oracles[1], {480, 360});
    REQUIRE(a.image.rgb.size() == b.image.rgb.size());
    std::size_t differ = 0, view = 0;
    for (int y = a.view_top; y < a.view_top + 360; ++y)
        for (int x = 0; x < 480; ++x, ++view) differ += pixel(a.image, x, y) != pixel(b.image, x, y);
    std::printf("GL and ray-cast pictures differ in %zu of %zu pixels\n", differ, view);
    CHECK(differ < view / 50);  // edges only: a pixel centre on either side of a triangle's edge
    CHECK(differ > 0 || a.image.rgb == b.image.rgb);
}

TEST_CASE(a_picture_is_the_same_every_time_and_leaves_the_gl_counts_alone) {
    const test::ScratchDir scratch("scene_picture_repeat");
    const World world = picture_world(scratch);
    auto oracles = test::both_oracles();
    if (oracles.size() < 2) SKIP("no GL context");
    Oracle& gl = *oracles[1];
    const AnalysisResult before = analyse(world, gl);
    const ScenePicture one = render_scene_picture(world, &before, gl, {320, 240});
    const AnalysisResult after = analyse(world, gl);
    const ScenePicture two = render_scene_picture(world, &after, gl, {320, 240});
    CHECK(one.image.rgb == two.image.rgb);
    REQUIRE(before.directions.size() == after.directions.size());
    for (std::size_t i = 0; i < before.directions.size(); ++i)
        CHECK_EQ(before.directions[i].object_occluded_samples, after.directions[i].object_occluded_samples);
    CHECK(before.directions[1].object_occluded_samples > 0);
    // A picture between prepare() and a query: the query counts as without it.
    const AccessInstance& blocked = world.target_object().access[1];
    const View view = access_view(world, blocked);
    const Environment env = object_test_environment(world);
    gl.prepare(view, env, world.settings.contact_tolerance);
    const std::uint64_t plain = gl.occluded_samples(world.target_object().world, Pose::Identity());
    gl.prepare(view, env, world.settings.contact_tolerance);
    (void)render_scene_picture(world, nullptr, gl, {64, 48});
    CHECK_EQ(gl.occluded_samples(world.target_object().world, Pose::Identity()), plain);
    CHECK(plain > 0);
}

TEST_CASE(a_captured_scene_s_points_are_sorted_as_its_pipeline_sorted_them) {
    for (const char* name : {"captured_shelf.yaml", "real_milk_carton.yaml"}) {
        const World world = load_scene(test::source_dir() / "scenes" / name);
        REQUIRE(world.captured_cloud.has_value() && world.capture.has_value());
        const CapturedCloud& cloud = *world.captured_cloud;
        std::size_t by_role[3] = {0, 0, 0};
        for (CapturedPointRole r : cloud.roles) ++by_role[static_cast<int>(r)];
        std::size_t inliers = 0;
        for (const ExtractedPlane& p : world.capture->planes) inliers += p.inliers;
        CHECK_EQ(cloud.points.size(), world.capture->points);
        CHECK_EQ(by_role[0], inliers);
        CHECK_EQ(by_role[1], world.capture->object_points);
        CHECK_EQ(by_role[2], world.capture->octree_points);
        CHECK(by_role[0] > 0 && by_role[1] > 0 && by_role[2] > 0);
    }
}

TEST_CASE(a_captured_scene_shows_its_points_and_its_sensor) {
    const World world = load_scene(test::source_dir() / "scenes" / "captured_shelf.yaml");
    auto oracles = test::both_oracles();
    const ScenePicture pic = render_scene_picture(world, nullptr, *oracles[0], {640, 480});
    // Points and the frustum are whole pixels of their own colour (never blended).
    CHECK(count_exact(pic.image, scene_colours::obstacle_point) > 50);
    CHECK(count_exact(pic.image, scene_colours::plane_point) > 50);
    CHECK(count_exact(pic.image, scene_colours::frustum) > 100);
    // Octree cells are drawn in their levels' colours (the finest lie by the target, out of sight).
    std::size_t cells = 0;
    for (int y = pic.view_top; y < pic.view_top + 480; ++y)
        for (int x = 0; x < 640; ++x)
            for (std::size_t level = 1; level < world.octree->levels.size(); ++level)
                cells += lit_as(pixel(pic.image, x, y), scene_colours::cell(level));
    CHECK(cells > 1000);
}

TEST_CASE(verdict_colours_and_nice_lengths) {
    DirectionResult d;
    CHECK(verdict_colour(d).r == scene_colours::not_evaluated.r);
    d.evaluated = true;
    CHECK(verdict_colour(d).r == scene_colours::blocked.r);
    d.retrievable = true;
    CHECK(verdict_colour(d).r == scene_colours::gripper_blocked.r);
    d.accessible = true;
    CHECK(verdict_colour(d).g == scene_colours::accessible.g);
    CHECK_EQ(nice_length(0.18), 0.1);
    CHECK_EQ(nice_length(0.25), 0.2);
    CHECK_EQ(nice_length(0.07), 0.05);
    CHECK_EQ(nice_length(1.0), 1.0);
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
