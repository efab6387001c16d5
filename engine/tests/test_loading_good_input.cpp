// load_scene (engine/io/scene_loader.hpp) against docs/formats.md, on good input: each
// scene loads into the world it describes (its settings, poses, meshes, paths, defaults).
// Bad input: test_loading.cpp.
// Object, gripper and mesh files live in engine/tests/data/; `$DATA` in scene text stands
// for that folder.

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>

#include "check.hpp"
#include "scene_test_files.hpp"
#include "visaccess/io/scene_loader.hpp"
#include "visaccess/world/query_bodies.hpp"

using namespace visaccess;
namespace fs = std::filesystem;
using namespace visaccess::test::scenes;

// ---------------------------------------------------------------------------------------
// Good input

TEST_CASE(resolution_at_the_workspace_edge_loads) {
    // The workspace's smallest edge itself is not refused (0.2001 is: test_loading.cpp's table).
    const Scene s = {.workspace = "workspace: {min: [-0.3, -0.3, -0.1], max: [0.3, 0.3, 0.1]}\n",
                     .analysis = "analysis: {resolution: 0.2}\n"};
    CHECK_EQ(load_scene(write_scene("resolution_at_workspace_edge", s)).settings.resolution, 0.2);
}

TEST_CASE(quality_clearance_and_priorities_are_read) {
    const World w = load_scene(write_scene("quality", {.analysis = "analysis:\n"
                                                                   "  quality: true\n"
                                                                   "  min_overlap: 0.25\n"
                                                                   "  priorities: {\"-x\": 7.5}\n"
                                                                   "  clearance: true\n"
                                                                   "  min_clearance: 0.004\n"}));
    CHECK(w.settings.quality);
    CHECK_NEAR(w.settings.min_overlap, 0.25, 0.0);
    CHECK(w.settings.clearance);
    CHECK_NEAR(w.settings.min_clearance, 0.004, 0.0);
    REQUIRE(w.settings.priorities.size() == 1u);
    CHECK_EQ(w.settings.priorities[0].first, std::string("-x"));
    CHECK_NEAR(w.target_object().access[0].priority, 7.5, 0.0);  // replaced, stored 1
    CHECK_EQ(w.gripper.sideways.size(), w.gripper.mesh.vertices.size());
}

TEST_CASE(side_tolerance_is_read_and_defaults_by_mode) {
    const World plain = load_scene(write_scene("side_default", {}));
    CHECK(!plain.settings.side_tolerance);
    CHECK_EQ(side_tolerance(plain.settings), 0.0);
    const World given = load_scene(write_scene("side_given", {.analysis = "analysis:\n  side_tolerance: 0.002\n"}));
    CHECK_EQ(side_tolerance(given.settings), 0.002);
    const World cons = load_scene(write_scene("side_conservative", {.analysis = "analysis:\n  contact_tolerance: 0.001\n"
                                                                              "  conservative: true\n"}));
    CHECK_EQ(side_tolerance(cons.settings), 0.001);
}

TEST_CASE(conservative_is_read) {
    // (and a warning on stderr, at 4:3; a value that is not a boolean: the table above)
    CHECK(load_scene(write_scene("conservative", {.analysis = "analysis:\n  conservative: true\n"})).settings.conservative);
}

TEST_CASE(xyzw_and_rpy_give_the_same_pose) {
    // rpy (90, 0, 90 degrees) = Rz(90) Rx(90): x -> y, y -> z, z -> x, which is the
    // quaternion (0.5, 0.5, 0.5, 0.5); given unnormalised as (1, 1, 1, 1).
    const World w = load_scene(write_scene(
        "xyzw_rpy",
        {.target = "target: by_rpy\n",
         .objects = "objects:\n"
                    "  - id: by_rpy\n"
                    "    model: $DATA/objects/box.yaml\n"
                    "    pose: {position: [0.1, 0.2, 0.05], orientation: {rpy: [1.5707963267948966, 0, 1.5707963267948966]}}\n"
                    "  - id: by_xyzw\n"
                    "    model: $DATA/objects/box.yaml\n"
                    "    pose: {position: [0.1, 0.2, 0.05], orientation: {xyzw: [1, 1, 1, 1]}}\n"}));
    REQUIRE(w.objects.size() == 2u);
    const Pose& a = w.objects[0].pose;
    const Pose& b = w.objects[1].pose;
    CHECK_MATRIX_NEAR(a.matrix(), b.matrix(), 1e-12);
    Eigen::Matrix3d expected;
    expected.col(0) = Vec3::UnitY();
    expected.col(1) = Vec3::UnitZ();
    expected.col(2) = Vec3::UnitX();
    CHECK_MATRIX_NEAR(a.linear(), expected, 1e-12);
    CHECK_MATRIX_NEAR(b.linear(), expected, 1e-12);
    CHECK_MATRIX_NEAR(b.translation(), Vec3(0.1, 0.2, 0.05), 0.0);
    CHECK_EQ(w.target, 0u);
}

TEST_CASE(pose_keys_are_optional) {
    const World w = load_scene(write_scene(
        "pose_optional",
        {.target = "target: c\n",
         .objects = "objects:\n"
                    "  - {id: a, model: $DATA/objects/box.yaml}\n"
                    "  - {id: b, model: $DATA/objects/box.yaml, pose: {}}\n"
                    "  - {id: c, model: $DATA/objects/box.yaml, pose: {orientation: {rpy: [0, 0, 1.5707963267948966]}}}\n"}));
    REQUIRE(w.objects.size() == 3u);
    CHECK(w.objects[0].pose.isApprox(Pose::Identity()));
    CHECK(w.objects[1].pose.isApprox(Pose::Identity()));
    CHECK_MATRIX_NEAR(w.objects[2].pose.translation(), Vec3::Zero(), 0.0);
    CHECK_MATRIX_NEAR((w.objects[2].pose.linear() * Vec3::UnitX()), Vec3::UnitY(), 1e-12);
    CHECK_EQ(w.target, 2u);
}

TEST_CASE(mesh_targets_from_obj_and_stl_with_relative_paths) {
    // data/scenes/cube_meshes.yaml names ../grippers/..., ../objects/... (relative to the
    // scene's folder), and the object files name cube.obj / cube.stl beside them.
    const World w = load_scene(data("scenes/cube_meshes.yaml"));
    const double float_eps = 1e-8;  // assimp reads vertices as float: 0.05f is 0.05 + 7e-10
    CHECK_EQ(w.name, std::string("cube_meshes"));  // no `name`: the file's stem
    REQUIRE(w.objects.size() == 2u);
    for (const Object& o : w.objects) {
        CHECK_EQ(o.local.vertices.size(), 8u);  // welded: 24 (OBJ) or 36 (STL) before
        CHECK_EQ(o.local.triangles.size(), 12u);
        CHECK(!closed_mesh_defect(o.local));
        CHECK_NEAR(o.local.signed_volume(), 0.001, 1e-9);
        CHECK_MATRIX_NEAR(o.local.bounds().min, Vec3::Constant(-0.05), float_eps);
        CHECK_MATRIX_NEAR(o.local.bounds().max, Vec3::Constant(0.05), float_eps);
    }
    CHECK_EQ(w.objects[0].id, std::string("from_obj"));
    CHECK_EQ(w.objects[1].id, std::string("from_stl"));
    CHECK_MATRIX_NEAR(w.objects[1].world.bounds().min, Vec3(0.15, -0.05, -0.05), float_eps);
    CHECK_MATRIX_NEAR(w.objects[1].centre, Vec3(0.2, 0, 0), float_eps);
    // The obstacle mesh need not be closed: the open cube, 10 triangles, placed by its pose.
    REQUIRE(w.obstacles.size() == 1u);
    CHECK_EQ(w.obstacles[0].triangles.size(), 10u);
    CHECK_EQ(w.obstacles[0].vertices.size(), 8u);
    CHECK_MATRIX_NEAR(w.obstacles[0].bounds().max, Vec3(-0.15, 0.05, 0.05), float_eps);
    // The mesh gripper (../grippers/mesh_cube.yaml names ../objects/cube.stl).
    CHECK_EQ(w.gripper.id, std::string("cube_gripper"));
    CHECK_EQ(w.gripper.mesh.triangles.size(), 12u);
    CHECK_EQ(w.gripper.finger_length, 0.05);
}

TEST_CASE(ply_cubes_load_as_the_cube_they_hold_in_every_encoding) {
    // The reliability fixtures' PLY cubes (ascii, binary little and big endian: six quads of
    // a 10 cm cube) as a target: its geometry, not only that it loads. A big-endian cube
    // read with the wrong byte order, or shrunk, fails here.
    for (const char* file : {"cube_ascii.ply", "cube_binary_le.ply", "cube_binary_be.ply"}) {
        const std::string model = std::string("format: visaccess/object-1\nid: cube\nshape:\n  mesh: $DATA/../reliability/data/") +
                                  file + "\naccessibility:\n  - {name: \"-x\", direction: [-1, 0, 0], contact_curve: {points: [[0.05, 0, 0]], closing: [0, 0, 1]}}\n";
        write(fs::path("ply_cubes") / (std::string(file) + ".yaml"), model);
        const World w = load_scene(write_scene(std::string("ply_cubes_") + file,
                                               {.objects = "objects:\n  - {id: box, model: " +
                                                           (scratch() / "ply_cubes" / (std::string(file) + ".yaml")).string() +
                                                           ", pose: {position: [0.1, 0, 0]}}\n"}));
        const TriangleMesh& m = w.objects[0].local;
        CHECK_EQ(m.vertices.size(), 8u);
        CHECK_EQ(m.triangles.size(), 12u);  // each quad split in two
        CHECK(!closed_mesh_defect(m));
        CHECK_NEAR(m.signed_volume(), 0.001, 1e-9);
        CHECK_MATRIX_NEAR(m.bounds().min, Vec3::Constant(-0.05), 1e-8);
        CHECK_MATRIX_NEAR(m.bounds().max, Vec3::Constant(0.05), 1e-8);
        CHECK_MATRIX_NEAR(w.objects[0].world.bounds().max, Vec3(0.15, 0.05, 0.05), 1e-8);
    }
}

TEST_CASE(a_mesh_at_its_raised_limits_is_the_same_mesh) {
    // mesh_limit_raised's case (436 bytes, 12 triangles: exactly cube_ascii.ply) read here, and
    // one byte or one triangle less refused.
    const std::string model = "format: visaccess/object-1\nid: cube\nshape:\n  mesh: $DATA/../reliability/data/cube_ascii.ply\n"
                              "accessibility:\n  - {name: \"-x\", direction: [-1, 0, 0], contact_curve: {points: [[0.05, 0, 0]], closing: [0, 0, 1]}}\n";
    const fs::path object = write(fs::path("limits") / "cube.yaml", model);
    const fs::path scene = write_scene("limits_scene", {.objects = "objects:\n  - {id: box, model: " + object.string() + "}\n"});
    ::setenv("VISACCESS_MAX_MESH_BYTES", "436", 1);
    ::setenv("VISACCESS_MAX_TRIANGLES", "12", 1);
    const World w = load_scene(scene);
    CHECK_EQ(w.objects[0].local.triangles.size(), 12u);
    CHECK_NEAR(w.objects[0].local.signed_volume(), 0.001, 1e-9);
    ::setenv("VISACCESS_MAX_MESH_BYTES", "435", 1);
    CHECK_THROWS(InputError, load_scene(scene));
    ::setenv("VISACCESS_MAX_MESH_BYTES", "436", 1);
    ::setenv("VISACCESS_MAX_TRIANGLES", "11", 1);
    CHECK_THROWS(InputError, load_scene(scene));
    ::unsetenv("VISACCESS_MAX_MESH_BYTES");
    ::unsetenv("VISACCESS_MAX_TRIANGLES");
}

TEST_CASE(relative_paths_from_a_scene_in_another_folder) {
    // The scene names `model: sub/thing.yaml`; that object file names `mesh: cube.obj`,
    // which must be found beside it in sub/ (not beside the scene).
    write("relative/sub/cube.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
    write("relative/sub/thing.yaml", R"(format: visaccess/object-1
id: tetra
shape: {mesh: cube.obj}
accessibility:
  - {name: "-x", direction: [-1, 0, 0], contact_curve: {points: [[0, 0.2, 0.2]], closing: [0, 0, 1]}}
)");
    const World w = load_scene(write_scene("relative", {.workspace = "workspace: {min: [-1.1, -1.1, -1.1], max: [1.1, 1.1, 1.1]}\n",
                                                        .target = "target: t\n",
                                                        .objects = "objects:\n  - {id: t, model: sub/thing.yaml}\n"}));
    REQUIRE(w.objects.size() == 1u);
    CHECK_EQ(w.objects[0].local.triangles.size(), 4u);
    CHECK_EQ(w.objects[0].local.vertices.size(), 4u);
    CHECK_NEAR(w.objects[0].local.signed_volume(), 1.0 / 6.0, 1e-12);
}

TEST_CASE(inline_gripper_mapping) {
    const World w = load_scene(write_scene("inline_gripper", {.gripper = "gripper:\n"
                                                                         "  id: inline\n"
                                                                         "  parallel_jaw:\n"
                                                                         "    opening: 0.05\n"
                                                                         "    finger: {length: 0.04, width: 0.01, thickness: 0.01}\n"
                                                                         "    palm: {size: [0.06, 0.02, 0.02]}\n"}));
    CHECK_EQ(w.gripper.id, std::string("inline"));
    CHECK_EQ(w.gripper.finger_length, 0.04);
    CHECK_EQ(w.gripper.mesh.triangles.size(), 3u * 12u);  // two fingers and a palm, boxes of 12
    // Fingers' inner faces at x = +-0.025, 1 cm thick; palm from z = -0.02 to 0.
    const AlignedBox b = w.gripper.mesh.bounds();
    CHECK_MATRIX_NEAR(b.min, Vec3(-0.035, -0.01, -0.02), 1e-12);
    CHECK_MATRIX_NEAR(b.max, Vec3(0.035, 0.01, 0.04), 1e-12);
    // The same gripper from a file (data/grippers/small.yaml) is the same mesh.
    const World f = load_scene(write_scene("small_gripper", {}));
    CHECK_EQ(f.gripper.id, std::string("small"));
    REQUIRE(f.gripper.mesh.vertices.size() == w.gripper.mesh.vertices.size());
    for (std::size_t i = 0; i < f.gripper.mesh.vertices.size(); ++i)
        CHECK_MATRIX_NEAR(f.gripper.mesh.vertices[i], w.gripper.mesh.vertices[i], 0.0);
    CHECK(f.gripper.mesh.triangles == w.gripper.mesh.triangles);
}

TEST_CASE(analysis_defaults_as_formats_md_lists_them) {
    // No `analysis`, an empty one, and one that spells two defaults out.
    for (const char* analysis : {"", "analysis: {}\n", "analysis: {locality_radius: global, quality: false}\n"}) {
        const World w = load_scene(write_scene("analysis_defaults", {.analysis = analysis}));
        CHECK_EQ(w.settings.resolution, 0.0005);
        CHECK_EQ(w.settings.contact_tolerance, 0.0005);
        CHECK(!w.settings.locality_radius);  // global
        CHECK(w.settings.mode == Mode::near);
        CHECK(w.settings.contact_order == ContactOrder::center);
        CHECK(!w.settings.quality);
        CHECK_EQ(w.settings.min_overlap, 0.0);
    }
}

TEST_CASE(analysis_keys_are_read) {
    const World w = load_scene(write_scene("analysis_set", {.format = "format: visaccess/scene-1\nname: custom\n",
                                                            .analysis = "analysis:\n"
                                                                        "  resolution: 0.001\n"
                                                                        "  contact_tolerance: 0\n"
                                                                        "  locality_radius: 0.2\n"
                                                                        "  mode: far\n"
                                                                        "  contact_order: top\n"
                                                                        "  min_overlap: 0.25\n"}));
    CHECK_EQ(w.name, std::string("custom"));
    CHECK_EQ(w.settings.resolution, 0.001);
    CHECK_EQ(w.settings.contact_tolerance, 0.0);
    REQUIRE(w.settings.locality_radius.has_value());
    CHECK_EQ(*w.settings.locality_radius, 0.2);
    CHECK(w.settings.mode == Mode::far);
    CHECK(w.settings.contact_order == ContactOrder::top);
    CHECK_EQ(w.settings.min_overlap, 0.25);
}

TEST_CASE(contact_samples_are_placed_in_the_world_by_the_pose) {
    // box.yaml's "-x": direction -x, closing +z, 3 samples from (0.05, -0.04, 0) to
    // (0.05, 0.04, 0). The pose rotates x -> y, y -> z, z -> x and moves by (0.1, 0.2, 0.05).
    const World w = load_scene(write_scene(
        "samples_world",
        {.objects = "objects:\n"
                    "  - id: box\n"
                    "    model: $DATA/objects/box.yaml\n"
                    "    pose: {position: [0.1, 0.2, 0.05], orientation: {rpy: [1.5707963267948966, 0, 1.5707963267948966]}}\n"}));
    const Object& o = w.target_object();
    REQUIRE(o.access.size() == 1u);
    const AccessInstance& a = o.access[0];
    CHECK_EQ(a.name, std::string("-x"));
    CHECK_EQ(a.priority, 1.0);
    CHECK_MATRIX_NEAR(a.direction, Vec3(0, -1, 0), 1e-12);
    REQUIRE(a.samples.size() == 3u);
    CHECK_MATRIX_NEAR(a.samples[0].point, Vec3(0.1, 0.25, 0.01), 1e-12);
    CHECK_MATRIX_NEAR(a.samples[1].point, Vec3(0.1, 0.25, 0.05), 1e-12);
    CHECK_MATRIX_NEAR(a.samples[2].point, Vec3(0.1, 0.25, 0.09), 1e-12);
    for (const ContactSample& c : a.samples) CHECK_MATRIX_NEAR(c.closing, Vec3(1, 0, 0), 1e-12);
    CHECK_MATRIX_NEAR(o.centre, Vec3(0.1, 0.2, 0.05), 1e-12);
    // The world mesh is the local one placed by the same pose.
    CHECK_MATRIX_NEAR(o.world.bounds().min, Vec3(0.05, 0.15, 0.0), 1e-12);
    CHECK_MATRIX_NEAR(o.world.bounds().max, Vec3(0.15, 0.25, 0.1), 1e-12);
}

TEST_CASE(planes_and_box_obstacles_load) {
    const World w = load_scene(write_scene("planes_boxes", {.rest = "planes:\n"
                                                                    "  - id: table\n"
                                                                    "    polygon: [[-0.3, -0.3, 0], [0.3, -0.3, 0], [0.3, 0.3, 0], [-0.3, 0.3, 0]]\n"
                                                                    "obstacles:\n"
                                                                    "  - box: {size: [0.05, 0.30, 0.40]}\n"
                                                                    "    pose: {position: [0.16, 0, 0.20]}\n"}));
    REQUIRE(w.planes.size() == 1u);
    CHECK_EQ(w.planes[0].triangles.size(), 2u);
    REQUIRE(w.obstacles.size() == 1u);
    CHECK_EQ(w.obstacles[0].triangles.size(), 12u);
    CHECK_MATRIX_NEAR(w.obstacles[0].bounds().min, Vec3(0.135, -0.15, 0.0), 1e-12);
    CHECK(!w.expect);
}

TEST_CASE(polygon_written_as_a_closed_ring_is_the_same_polygon) {
    const World w = load_scene(
        write_scene("ring", {.rest = "planes:\n  - polygon: [[0, 0, 0], [0.1, 0, 0], [0.1, 0.1, 0], [0, 0.1, 0], [0, 0, 0]]\n"}));
    REQUIRE(w.planes.size() == 1u);
    CHECK_EQ(w.planes[0].triangles.size(), 2u);
}

TEST_CASE(huge_and_tiny_vectors_normalise) {
    const World w = load_scene(write_scene(
        "huge_ok", {.objects = "objects:\n  - {id: box, model: $DATA/objects/box.yaml, pose: {orientation: {xyzw: [0, 0, 1e200, 1e200]}}}\n"}));
    // 90 degrees about z, whatever the scale.
    CHECK_MATRIX_NEAR(w.objects[0].pose.linear() * Vec3::UnitX(), Vec3::UnitY(), 1e-12);
}

TEST_CASE(the_coordinate_limit_itself_is_accepted) {
    // Exactly 1e4 m loads (an obstacle far outside the workspace takes no part); a
    // millimetre more does not (the table above). Directions and angles are not lengths:
    // any finite scale.
    const World w = load_scene(write_scene(
        "limit_ok", {.objects = "objects:\n  - {id: box, model: $DATA/objects/box.yaml, pose: {orientation: {rpy: [0, 0, 1e6]}}}\n",
                     .rest = "obstacles:\n  - {box: {size: [0.1, 0.1, 0.1]}, pose: {position: [10000, -1e4, 0]}}\n"}));
    CHECK_EQ(w.obstacles.size(), 1u);
}

TEST_CASE(own_type_tags_are_read) {
    const World w = load_scene(write_scene(
        "own_tags", {.analysis = "analysis: {resolution: !!float 0.001, contact_tolerance: !!int 0, mode: far, quality: !!bool true}\n"}));
    CHECK_EQ(w.settings.resolution, 0.001);
    CHECK_EQ(w.settings.contact_tolerance, 0.0);
    CHECK(w.settings.mode == Mode::far);  // not the default near
    CHECK(w.settings.quality);            // not the default false
}

TEST_CASE(counts_are_full_unless_fast_is_asked) {
    CHECK_EQ(load_scene(write_scene("counts_default", {})).settings.counts, Counts::full);
    for (const auto& [text, value] : {std::pair{"full", Counts::full}, {"fast", Counts::fast}}) {
        const World w = load_scene(write_scene(std::string("counts_") + text, {.analysis = std::string("analysis:\n  counts: ") + text + "\n"}));
        CHECK_EQ(w.settings.counts, value);
    }
}

TEST_CASE(yaml_1_2_capitalised_booleans_are_booleans) {
    for (const auto& [text, value] : {std::pair{"True", true}, {"TRUE", true}, {"False", false}, {"FALSE", false}}) {
        const World w = load_scene(write_scene(std::string("bool_") + text, {.rest = std::string("expect: {accessible: ") + text + "}\n"}));
        REQUIRE(w.expect.has_value());
        CHECK(w.expect->accessible == std::optional<bool>(value));
    }
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
