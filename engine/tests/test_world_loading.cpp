// The world model from range data as the loader builds it (formats.md: `points`, `octree`,
// `capture`): point clouds into octree cells, captures into planes, object points and
// cells; each misuse an InputError at its key; and the per-view cell selection both oracles
// share, which may drop only cells that cannot touch the view.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "visaccess/analysis/analysis.hpp"
#include "check.hpp"
#include "visaccess/io/point_cloud.hpp"
#include "visaccess/io/scene_loader.hpp"
#include "visaccess/oracle/cell_selection.hpp"

using namespace visaccess;
namespace fs = std::filesystem;

namespace {

fs::path scratch() {
    static const fs::path dir = [] {
        const fs::path d = fs::temp_directory_path() / ("visaccess_test_world_loading_" + std::to_string(::getpid()));
        fs::remove_all(d);
        fs::create_directories(d);
        return d;
    }();
    return dir;
}

// The repository's scenes folder, absolute: objects and grippers are taken from there by
// scenes written to a temporary folder. ctest sets VISACCESS_TEST_DATA (engine/tests/data);
// __FILE__ is relative to the build folder under Ninja or a ccache build (CCACHE_BASEDIR),
// which is not where ctest runs this test, so it serves only a run by hand from there.
std::string scenes_dir() {
    const char* data = std::getenv("VISACCESS_TEST_DATA");
    const fs::path tests = data ? fs::path(data).parent_path() : fs::absolute(__FILE__).parent_path();
    return fs::absolute(tests.parent_path().parent_path() / "scenes").lexically_normal().string();
}

// A scene around the small block (|x|, |y| <= 0.03, z in [0, 0.08], accessible from the
// top) with `extra` appended; its first line is line 1.
fs::path scene(const std::string& name, const std::string& extra) {
    const fs::path path = scratch() / (name + ".yaml");
    std::ofstream(path) << "format: visaccess/scene-1\n"                                      // 1
                        << "workspace: {min: [-0.2, -0.2, -0.02], max: [0.2, 0.2, 0.3]}\n"   // 2
                        << "analysis: {resolution: 0.001}\n"                                 // 3
                        << "gripper: " << scenes_dir() << "/grippers/small_parallel.yaml\n"  // 4
                        << "target: block\n"                                                 // 5
                        << "objects:\n"                                                      // 6
                        << "  - id: block\n"                                                 // 7
                        << "    model: " << scenes_dir() << "/objects/small_block.yaml\n"    // 8
                        << "    pose: {position: [0, 0, 0.04]}\n"                            // 9
                        << extra;                                                            // 10...
    return path;
}

const char* octree_block = "octree:\n  resolution: 0.004\n  levels:\n    - {within: 0.1, cell: 0.004}\n    - {cell: 0.016}\n";

void expect_error(const fs::path& file, std::size_t line, const std::string& words) {
    try {
        load_scene(file);
        CHECK(!"the scene loaded");
    } catch (const InputError& e) {
        CHECK_EQ(e.where().line, line);
        if (e.message().find(words) == std::string::npos) CHECK_EQ(e.message(), words);
    }
}

}  // namespace

TEST_CASE(points_need_the_octree_block) {
    write_ply_points(scratch() / "one.ply", {{0.1, 0.1, 0.1}});
    expect_error(scene("no_octree", "obstacles:\n  - points: one.ply\n"), 11, "needs the scene's 'octree' block");
}

TEST_CASE(capture_needs_the_octree_block) {
    write_ply_points(scratch() / "one.ply", {{0.1, 0.1, 0.1}});
    expect_error(scene("capture_no_octree", "capture:\n  cloud: one.ply\n"), 10, "needs the scene's 'octree' block");
}

TEST_CASE(missing_cloud_is_an_error_at_its_key) {
    expect_error(scene("missing_cloud", std::string("obstacles:\n  - points: nowhere.ply\n") + octree_block), 11, "nowhere.ply");
}

TEST_CASE(octree_levels_go_nearest_first) {
    expect_error(scene("levels_order", "octree:\n  resolution: 0.004\n  levels:\n    - {within: 0.2, cell: 0.004}\n"
                                       "    - {within: 0.1, cell: 0.008}\n    - {cell: 0.016}\n"),
                 14, "nearest first");
}

TEST_CASE(octree_cells_are_at_most_the_tree_depth) {
    expect_error(scene("too_coarse", "octree:\n  resolution: 0.001\n  levels:\n    - {cell: 131.072}\n"), 13,
                 "at most resolution * 2^16");
}

TEST_CASE(points_become_cells_of_their_level) {
    // One point 5 cm from the block's centre (fine level), one 15 cm away (coarse level).
    write_ply_points(scratch() / "two.ply", {{0.05, 0.001, 0.041}, {0.15, 0.001, 0.041}});
    const World w = load_scene(scene("two_points", std::string("obstacles:\n  - points: two.ply\n") + octree_block));
    REQUIRE(w.cells.has_value());
    CHECK_EQ(w.cells->points, 2u);
    REQUIRE(w.cells->cells.size() == 2u);
    CHECK_EQ(w.cells->cells[0].edge + w.cells->cells[1].edge, 0.004 + 0.016);
    const Environment env = object_test_environment(w);
    CHECK(env.cells == &*w.cells);
}

TEST_CASE(points_obstacle_pose_moves_the_points) {
    write_ply_points(scratch() / "origin.ply", {{0.0, 0.0, 0.0}});
    const World w = load_scene(scene("moved", std::string("obstacles:\n  - points: origin.ply\n"
                                                          "    pose: {position: [0.05, 0.001, 0.041]}\n") + octree_block));
    REQUIRE(w.cells && w.cells->cells.size() == 1u);
    const Cell& c = w.cells->cells[0];
    CHECK((c.centre - Vec3(0.05, 0.001, 0.041)).cwiseAbs().maxCoeff() <= 0.002);
}

TEST_CASE(capture_takes_planes_object_points_and_obstacles) {
    // A table z = 0 (2500 points on a 5 mm grid), 20 points on the block's top face, and
    // 3 points of an obstacle 10 cm from it.
    std::vector<Vec3> cloud;
    for (int i = 0; i < 50; ++i)
        for (int j = 0; j < 50; ++j) cloud.emplace_back(-0.125 + 0.005 * i, -0.125 + 0.005 * j, 0.0);
    for (int i = 0; i < 20; ++i) cloud.emplace_back(-0.02 + 0.002 * i, 0.0, 0.0805);
    for (int i = 0; i < 3; ++i) cloud.emplace_back(0.1, 0.1, 0.05 + 0.01 * i);
    write_ply_points(scratch() / "capture.ply", cloud);
    const World w = load_scene(scene("capture", std::string("capture:\n  cloud: capture.ply\n"
                                                            "  planes: {max: 2, distance: 0.002, min_points: 1000}\n"
                                                            "  object_margin: 0.002\n") + octree_block));
    REQUIRE(w.capture.has_value());
    CHECK_EQ(w.capture->points, cloud.size());
    REQUIRE(w.capture->planes.size() == 1u);
    CHECK_EQ(w.capture->planes[0].inliers, 2500u);
    CHECK(std::abs(w.capture->planes[0].normal.z() - 1.0) < 1e-9);
    CHECK_EQ(w.planes.size(), 1u);  // the extracted table joined the planes
    CHECK_EQ(w.capture->object_points, 20u);
    CHECK_EQ(w.capture->octree_points, 3u);
    REQUIRE(w.cells.has_value());
    CHECK_EQ(w.cells->points, 3u);
}

TEST_CASE(cell_selection_drops_only_what_cannot_touch_the_view) {
    write_ply_points(scratch() / "none.ply", {{0.05, 0.0, 0.02}});
    const World w = load_scene(scene("selection", std::string("obstacles:\n  - points: none.ply\n") + octree_block));
    CellSet cells;
    // In the top view's region (over the block), beside it, and straddling the workspace's top.
    cells.cells = {{Vec3(0.0, 0.0, 0.15), 0.004, 0}, {Vec3(0.15, 0.15, 0.15), 0.004, 0}, {Vec3(0.0, 0.0, 0.3), 0.016, 1}};
    cells.fingerprint = 42;
    const CellSelector selector(cells);
    const View view = access_view(w, w.target_object().access[0]);
    const CellSelection s = selector.select(view, world_clip(w));
    CHECK_EQ(s.inside_clip.size(), 1u);
    CHECK_EQ(s.inside_clip[0], 0u);
    CHECK_EQ(s.straddling.size(), 1u);
    CHECK_EQ(s.straddling[0], 2u);
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
