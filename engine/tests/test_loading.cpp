// load_scene (engine/io/scene_loader.hpp) against docs/formats.md, on bad input: every
// class of bad input is an InputError naming the right file (the object or gripper file
// when that is the one that is wrong), the line (and where it matters the column) of the
// offending key, and what is wrong. Good input: test_loading_good_input.cpp.
//
// The errors are one table (error_cases below): a scene, written as the keys it changes
// in the one scene every case starts from (Scene), the file the error must name, its line
// and column, and a fragment of its message. Each row is its own case (and ctest entry).
// Object, gripper and mesh files live in engine/tests/data/ (each says at its top what it
// breaks, and marks the offending line); `$DATA` in scene text stands for that folder.

#include <algorithm>
#include <filesystem>
#include <source_location>
#include <string>
#include <utility>
#include <vector>

#include "check.hpp"
#include "scene_test_files.hpp"
#include "visaccess/io/scene_loader.hpp"

using namespace visaccess;
using namespace std::string_literals;
namespace fs = std::filesystem;
using namespace visaccess::test::scenes;

namespace {

// A scene whose whole text is `text` (none of the usual keys).
Scene only(std::string text) { return {.format = std::move(text), .workspace = "", .gripper = "", .target = "", .objects = ""}; }

// The usual scene with its one object read from data/objects/FILE, or its gripper from
// data/grippers/FILE: for the object and gripper files' cases.
Scene naming_object(const std::string& file) {
    return {.objects = "objects:\n  - {id: box, model: $DATA/objects/" + file + "}\n"};
}
Scene naming_gripper(const std::string& file) { return {.gripper = "gripper: $DATA/grippers/" + file + "\n"}; }

bool ends_with(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

constexpr std::size_t any_column = 0;

// load_scene(scene) must throw an InputError at FILE:LINE[:COLUMN] whose file ends with
// `file_suffix` and whose message contains `fragment`. Failures name the calling line.
void expect_error(const fs::path& scene, const std::string& file_suffix, std::size_t line, std::size_t column,
                  const std::string& fragment, std::source_location loc = std::source_location::current()) {
    const auto fail = [&](const std::string& what) { test::fail(loc.file_name(), static_cast<int>(loc.line()), what); };
    try {
        load_scene(scene);
    } catch (const InputError& e) {
        const SourceLocation& w = e.where();
        const std::string got = "(got " + std::string(e.what()) + ")";
        if (!ends_with(w.file, file_suffix)) fail("error file should end with '" + file_suffix + "' " + got);
        if (w.line != line) fail("error line should be " + std::to_string(line) + " " + got);
        if (column != any_column && w.column != column)
            fail("error column should be " + std::to_string(column) + " " + got);
        if (e.message().find(fragment) == std::string::npos) fail("error message should contain '" + fragment + "' " + got);
        const std::string prefix = w.file + ":" + std::to_string(w.line) + ":" + std::to_string(w.column) + ": error: ";
        if (std::string(e.what()) != prefix + e.message()) fail("what() should be FILE:LINE:COL: error: WHAT " + got);
        return;
    } catch (const std::exception& e) {
        fail(std::string("expected an InputError, got another exception: ") + e.what());
        return;
    }
    fail("expected an InputError from " + scene.string() + ", but it loaded");
}

// One row of the table: the scene is written as scratch/NAME/scene.yaml, `beside` next to
// it (relative paths in the scene find them). The error must be in `file`: the scene when
// empty, NAME/FILE when FILE is one of `beside`, else a file whose path ends with FILE
// (objects/bad_format.yaml: the data folder's).
struct ErrorCase {
    std::string name;
    Scene scene;
    std::vector<std::pair<std::string, std::string>> beside = {};
    std::string file = {};
    std::size_t line;
    std::size_t column;
    std::string message;
};

void check_error(const ErrorCase& c) {
    for (const auto& [path, text] : c.beside) write(fs::path(c.name) / path, text);
    const fs::path scene = write_scene(c.name, c.scene);
    const bool is_beside = std::any_of(c.beside.begin(), c.beside.end(), [&](const auto& b) { return b.first == c.file; });
    const std::string file = c.file.empty() ? scene.string() : is_beside ? (scratch() / c.name / c.file).string() : c.file;
    expect_error(scene, file, c.line, c.column, c.message);
}

// An object file whose one access direction is written `access` (line 7, column 5 on).
std::string object_with_access(const std::string& access) {
    return "format: visaccess/object-1\n"
           "id: box\n"
           "shape: {box: {size: [0.1, 0.1, 0.1]}}\n"
           "accessibility:\n"
           "  - name: \"-x\"\n"
           "    direction: [-1, 0, 0]\n"
           "    " + access + "\n";
}

const std::string long_value(100000, '7');

std::vector<ErrorCase> error_cases() {
    const std::string parallel_jaw = "  parallel_jaw: {opening: 0.05, finger: {length: 0.04, width: 0.01, thickness: 0.01}, "
                                     "palm: {size: [0.06, 0.02, 0.02]}}\n";
    const std::string limit_rpy = "objects:\n  - {id: box, model: $DATA/objects/box.yaml, pose: {orientation: {rpy: [0, 0, 1e6]}}}\n";
    const Scene comma = {.gripper = "gripper: comma_gripper.yaml\n"};
    return {
        // Unknown and duplicate keys
        {.name = "unknown_key_at_top_of_scene", .scene = {.rest = "colour: red\n"}, .line = 7, .column = 1,
         .message = "unknown key 'colour'"},
        {.name = "unknown_key_in_analysis", .scene = {.analysis = "analysis:\n  resolution: 0.001\n  resolutoin: 0.002\n"},
         .line = 5, .column = 3, .message = "unknown key 'resolutoin'"},
        {.name = "unknown_key_in_flow_pose",
         .scene = {.objects = "objects:\n  - id: box\n    model: $DATA/objects/box.yaml\n"
                              "    pose: {position: [0, 0, 0], orientaton: {rpy: [0, 0, 0]}}\n"},
         .line = 8, .column = 33, .message = "unknown key 'orientaton'"},
        {.name = "unknown_key_in_object_file", .scene = naming_object("bad_unknown_key.yaml"),
         .file = "objects/bad_unknown_key.yaml", .line = 4, .column = 1, .message = "unknown key 'colour'"},
        {.name = "duplicate_key", .scene = {.target = "target: box\ntarget: box\n"}, .line = 5, .column = 1,
         .message = "duplicate key 'target'"},

        // Missing required keys. A mapping that lacks its key is reported at its start: the
        // scene's is the document itself.
        {.name = "missing_required_key_of_scene", .scene = {.target = ""}, .line = 1, .column = 1,
         .message = "missing required key 'target'"},
        {.name = "missing_required_key_of_workspace", .scene = {.workspace = "workspace: {min: [-0.3, -0.3, -0.3]}\n"},
         .line = 2, .column = 1, .message = "missing required key 'max'"},
        {.name = "missing_required_key_of_object_entry", .scene = {.objects = "objects:\n  - id: box\n    pose: {position: [0, 0, 0]}\n"},
         .line = 6, .column = 5, .message = "missing required key 'model'"},
        {.name = "missing_required_key_in_object_file", .scene = naming_object("bad_missing_closing.yaml"),
         .file = "objects/bad_missing_closing.yaml", .line = 9, .column = 5, .message = "missing required key 'closing'"},
        {.name = "missing_required_key_of_inline_gripper",
         .scene = {.gripper = "gripper:\n  id: g\n  parallel_jaw: {opening: 0.05, palm: {size: [0.06, 0.02, 0.02]}}\n"},
         .line = 5, .column = 3, .message = "missing required key 'finger'"},

        // Wrong types
        {.name = "string_where_a_number_is_expected", .scene = {.analysis = "analysis:\n  resolution: fine\n"}, .line = 4,
         .column = 3, .message = "expected a number, got 'fine'"},
        {.name = "mapping_where_a_list_is_expected", .scene = {.objects = "objects: {id: box, model: $DATA/objects/box.yaml}\n"},
         .line = 5, .column = 1, .message = "expected a list"},
        {.name = "mapping_where_a_vector_is_expected",
         .scene = {.workspace = "workspace:\n  min: {x: -0.3, y: -0.3, z: -0.3}\n  max: [0.3, 0.3, 0.3]\n"}, .line = 3,
         .column = 3, .message = "expected a list of 3 numbers"},
        {.name = "quoted_number_in_scene", .scene = {.analysis = "analysis:\n  contact_tolerance: \"0.001\"\n"}, .line = 4,
         .column = 3, .message = "got the string \"0.001\""},
        {.name = "quoted_number_in_a_list_is_reported_at_the_item",
         .scene = {.objects = "objects:\n  - id: box\n    model: $DATA/objects/box.yaml\n    pose: {position: [0, '0.1', 0]}\n"},
         .line = 8, .column = 26, .message = "got the string \"0.1\""},
        {.name = "quoted_number_in_object_file", .scene = naming_object("bad_quoted_number.yaml"),
         .file = "objects/bad_quoted_number.yaml", .line = 7, .column = 5, .message = "got the string \"0.12\""},
        {.name = "quoted_integer_is_not_an_integer",
         .scene = {.objects = "objects:\n  - {id: box, model: object.yaml}\n"},
         .beside = {{"object.yaml",
                     object_with_access("contact_curve: {points: [[0.05, 0, 0]], closing: [0, 0, 1], samples: \"3\"}")}},
         .file = "object.yaml", .line = 7, .column = 65, .message = "expected an integer"},
        // formats.md: a wrong type is an error. "false" quoted is a string, as "0.1" quoted is.
        {.name = "quoted_bool_is_not_a_bool", .scene = {.analysis = "analysis:\n  quality: \"false\"\n"}, .line = 4,
         .column = 3, .message = "true or false"},
        {.name = "number_where_a_choice_is_expected", .scene = {.analysis = "analysis:\n  mode: nearest\n"}, .line = 4,
         .column = 3, .message = "expected one of near, far, got 'nearest'"},
        {.name = "counts_full_or_fast", .scene = {.analysis = "analysis:\n  counts: quick\n"}, .line = 4,
         .column = 3, .message = "expected one of full, fast, got 'quick'"},

        // Non-finite numbers (`nan` and 1e999 are what strtod reads as non-finite)
        {.name = "non_finite_inf", .scene = {.analysis = "analysis:\n  contact_tolerance: .inf\n"}, .line = 4, .column = 3,
         .message = "finite"},
        {.name = "non_finite_minus_inf_in_a_list",
         .scene = {.workspace = "workspace: {min: [-.inf, -0.3, -0.3], max: [0.3, 0.3, 0.3]}\n"}, .line = 2, .column = 19,
         .message = "finite"},
        {.name = "non_finite_nan_in_object_file", .scene = naming_object("bad_nan_priority.yaml"),
         .file = "objects/bad_nan_priority.yaml", .line = 9, .column = 5, .message = "finite"},
        {.name = "non_finite_plain_nan",
         .scene = {.objects = "objects:\n  - id: box\n    model: $DATA/objects/box.yaml\n    pose: {position: [nan, 0, 0]}\n"},
         .line = 8, .column = 23, .message = "finite"},
        {.name = "non_finite_overflow",
         .scene = {.workspace = "workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 1e999]}\n"}, .line = 2, .column = 54,
         .message = "finite"},

        // Values out of range
        {.name = "obstacle_box_size_not_above_zero",
         .scene = {.rest = "obstacles:\n  - box:\n      size: [0.1, -0.1, 0.1]\n"}, .line = 9, .column = 7,
         .message = "above zero"},
        {.name = "object_box_size_not_above_zero", .scene = naming_object("bad_box_size.yaml"),
         .file = "objects/bad_box_size.yaml", .line = 5, .column = 9, .message = "above zero"},
        {.name = "resolution_not_above_zero", .scene = {.analysis = "analysis:\n  resolution: 0\n"}, .line = 4, .column = 3,
         .message = "above zero"},
        {.name = "locality_radius_not_above_zero", .scene = {.analysis = "analysis:\n  locality_radius: -0.1\n"}, .line = 4,
         .column = 3, .message = "above zero"},
        {.name = "cylinder_radius_not_above_zero", .scene = naming_object("bad_cylinder_radius.yaml"),
         .file = "objects/bad_cylinder_radius.yaml", .line = 6, .column = 5, .message = "above zero"},
        {.name = "finger_length_not_above_zero_in_gripper_file", .scene = naming_gripper("bad_finger_length.yaml"),
         .file = "grippers/bad_finger_length.yaml", .line = 6, .column = 12, .message = "above zero"},
        {.name = "opening_not_above_zero_in_inline_gripper",
         .scene = {.gripper = "gripper:\n  id: g\n  parallel_jaw:\n    opening: 0.0\n"
                              "    finger: {length: 0.04, width: 0.01, thickness: 0.01}\n    palm: {size: [0.06, 0.02, 0.02]}\n"},
         .line = 6, .column = 5, .message = "above zero"},
        {.name = "negative_side_tolerance", .scene = {.analysis = "analysis:\n  side_tolerance: -0.0001\n"}, .line = 4,
         .column = 3, .message = "zero or more"},
        // The side tolerance erodes the bodies: past half a thickness it turns them inside
        // out, named at its key, or at `conservative` whose default (contact_tolerance) it is.
        {.name = "side_tolerance_past_the_gripper", .scene = {.analysis = "analysis:\n  side_tolerance: 0.006\n"},
         .line = 4, .column = 3, .message = "side_tolerance 0.006 m erodes the gripper 'small' inside out"},
        {.name = "side_tolerance_past_the_target",
         .scene = {.analysis = "analysis:\n  side_tolerance: 0.05\n", .gripper = "gripper:\n  format: visaccess/gripper-1\n"
                   "  id: big\n  parallel_jaw: {opening: 0.2, finger: {length: 0.04, width: 0.2, thickness: 0.2}, "
                   "palm: {size: [0.6, 0.2, 0.02]}}\n"},
         .line = 4, .column = 3, .message = "erodes the target 'box' across access '-x' inside out"},
        {.name = "conservative_default_side_tolerance_past_the_gripper",
         .scene = {.analysis = "analysis:\n  contact_tolerance: 0.006\n  conservative: true\n"},
         .line = 5, .column = 3, .message = "side_tolerance 0.006 m erodes the gripper 'small' inside out"},
        {.name = "negative_contact_tolerance", .scene = {.analysis = "analysis:\n  contact_tolerance: -0.0001\n"}, .line = 4,
         .column = 3, .message = "zero or more"},
        {.name = "samples_zero", .scene = naming_object("bad_samples_zero.yaml"), .file = "objects/bad_samples_zero.yaml",
         .line = 12, .column = 7, .message = "expected an integer from 1 to"},
        {.name = "workspace_max_not_above_min",
         .scene = {.workspace = "workspace:\n  min: [-0.3, -0.3, 0.1]\n  max: [0.3, 0.3, 0.1]\n"}, .line = 4, .column = 3,
         .message = "above min"},
        // The workspace's diagonal is 1.04 m: 0.1 mm pixels would need 10392 per edge (> 8192).
        {.name = "grid_too_large_for_the_resolution", .scene = {.analysis = "analysis:\n  resolution: 0.0001\n"}, .line = 4,
         .column = 3, .message = "the limit is 8192"},
        // No `analysis`: the default 0.5 mm over a 10.4 m diagonal; reported at the workspace.
        {.name = "grid_too_large_at_the_default_resolution", .scene = {.workspace = "workspace: {min: [-3, -3, -3], max: [3, 3, 3]}\n"},
         .line = 2, .column = 1, .message = "pixels per edge"},
        // Issue 11 defect 5: a resolution larger than the workspace gave a 1-pixel grid. The
        // workspace's smallest edge (0.2 m, along z) is the limit, and the message says so.
        {.name = "resolution_larger_than_the_workspace",
         .scene = {.workspace = "workspace: {min: [-0.3, -0.3, -0.1], max: [0.3, 0.3, 0.1]}\n", .analysis = "analysis:\n  resolution: 5\n"},
         .line = 4, .column = 3, .message = "resolution 5 m is larger than the workspace: the limit is its smallest edge, 0.2 m"},
        {.name = "resolution_just_above_the_workspace_edge",
         .scene = {.workspace = "workspace: {min: [-0.3, -0.3, -0.1], max: [0.3, 0.3, 0.1]}\n",
                   .analysis = "analysis: {resolution: 0.2001}\n"},
         .line = 3, .column = 12, .message = "the limit is its smallest edge, 0.2 m"},

        // Missing and unreadable files. The scene is what is wrong when it names a missing
        // file: reported at its key.
        {.name = "model_names_a_missing_file",
         .scene = {.objects = "objects:\n  - id: box\n    model: $DATA/objects/no_such_object.yaml\n"}, .line = 7, .column = 5,
         .message = "no_such_object.yaml' does not exist"},
        {.name = "model_names_a_folder", .scene = {.objects = "objects:\n  - id: box\n    model: $DATA/objects\n"}, .line = 7,
         .column = 5, .message = "not a regular file"},
        {.name = "gripper_names_a_missing_file", .scene = naming_gripper("no_such_gripper.yaml"), .line = 3, .column = 1,
         .message = "does not exist"},
        {.name = "shape_mesh_names_a_missing_file", .scene = naming_object("bad_missing_mesh.yaml"),
         .file = "objects/bad_missing_mesh.yaml", .line = 5, .column = 3, .message = "no_such_mesh.obj' does not exist"},
        // Relative to the scene's folder, where there is none.
        {.name = "obstacle_mesh_names_a_missing_file", .scene = {.rest = "obstacles:\n  - mesh: shelf.obj\n"}, .line = 8,
         .column = 5, .message = "does not exist"},
        // Reported in the object file, where the parser stopped: the stray `}`.
        {.name = "object_file_with_broken_yaml", .scene = naming_object("bad_yaml_syntax.yaml"),
         .file = "objects/bad_yaml_syntax.yaml", .line = 5, .column = 31, .message = "YAML: "},
        // An STL file named as an object entry: YAML reads it as one long string.
        {.name = "object_file_that_is_not_yaml_mapping", .scene = naming_object("cube.stl"), .file = "objects/cube.stl",
         .line = 1, .column = 1, .message = "expected a mapping at the top of the file"},
        {.name = "empty_scene_file", .scene = only("# nothing but a comment\n"), .line = 1, .column = 1,
         .message = "expected a mapping"},

        // Directions and orientations
        {.name = "zero_length_access_direction", .scene = naming_object("bad_zero_direction.yaml"),
         .file = "objects/bad_zero_direction.yaml", .line = 8, .column = 5, .message = "zero length"},
        {.name = "zero_quaternion",
         .scene = {.objects = "objects:\n  - id: box\n    model: $DATA/objects/box.yaml\n    pose:\n"
                              "      orientation: {xyzw: [0, 0, 0, 0]}\n"},
         .line = 9, .column = 21, .message = "quaternion must not be zero"},  // at `xyzw`
        {.name = "both_xyzw_and_rpy",
         .scene = {.objects = "objects:\n  - id: box\n    model: $DATA/objects/box.yaml\n"
                              "    pose: {orientation: {xyzw: [0, 0, 0, 1], rpy: [0, 0, 0]}}\n"},
         .line = 8, .column = 46, .message = "found 'xyzw' and 'rpy'"},  // at `rpy`
        {.name = "quaternion_with_three_numbers",
         .scene = {.objects = "objects:\n  - id: box\n    model: $DATA/objects/box.yaml\n    pose: {orientation: {xyzw: [0, 0, 1]}}\n"},
         .line = 8, .column = 26, .message = "4 numbers"},
        {.name = "closing_axis_parallel_to_direction", .scene = naming_object("bad_closing_parallel.yaml"),
         .file = "objects/bad_closing_parallel.yaml", .line = 11, .column = 7, .message = "parallel to the access direction"},

        // Polygons
        {.name = "polygon_with_collinear_points",
         .scene = {.rest = "planes:\n  - id: line\n    polygon: [[0, 0, 0], [0.1, 0.1, 0], [0.2, 0.2, 0], [0.3, 0.3, 0]]\n"},
         .line = 9, .column = 5, .message = "degenerate"},
        {.name = "polygon_not_planar",
         .scene = {.rest = "planes:\n  - id: bent\n    polygon: [[-0.3, -0.3, 0], [0.3, -0.3, 0], [0.3, 0.3, 0.05], [-0.3, 0.3, 0]]\n"},
         .line = 9, .column = 5, .message = "not planar"},
        {.name = "polygon_with_two_points", .scene = {.rest = "planes:\n  - polygon: [[0, 0, 0], [0.1, 0, 0]]\n"}, .line = 8,
         .column = 5, .message = "at least 3"},
        // Exactly collinear (steps of (0.006, 0.004, -0.004)), a few metres from the origin.
        {.name = "polygon_with_collinear_points_away_from_the_origin",
         .scene = {.rest = "planes:\n  - polygon: [[-3.115, -4.473, -0.416], [-3.109, -4.469, -0.42], [-3.103, -4.465, -0.424]]\n"},
         .line = 8, .column = 5, .message = "degenerate"},
        {.name = "self_intersecting_polygon",
         .scene = {.rest = "planes:\n  - polygon: [[-0.3, -0.3, 0], [0.3, 0.3, 0], [0.3, -0.3, 0], [-0.3, 0.1, 0]]\n"}, .line = 8,
         .column = 5, .message = "intersects itself"},
        {.name = "polygon_repeating_a_point", .scene = {.rest = "planes:\n  - polygon: [[0, 0, 0], [0.1, 0, 0], [0.1, 0, 0], [0, 0.1, 0]]\n"},
         .line = 8, .column = 5, .message = "point 2 repeats point 1"},

        // Meshes that must be closed (the open target's edge: open_target_mesh_names_an_open_edge)
        {.name = "inconsistently_wound_target_mesh", .scene = naming_object("bad_miswound_mesh.yaml"),
         .file = "objects/bad_miswound_mesh.yaml", .line = 5, .column = 3, .message = "inconsistent winding"},
        {.name = "open_gripper_mesh", .scene = naming_gripper("bad_open_mesh.yaml"), .file = "grippers/bad_open_mesh.yaml",
         .line = 5, .column = 3, .message = "open edge"},
        // A closed tetrahedron with every face turned inside out.
        {.name = "inward_wound_target_mesh",
         .scene = {.target = "target: t\n", .objects = "objects:\n  - {id: t, model: object.yaml}\n"},
         .beside = {{"tetra.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 4 2\nf 1 3 4\nf 2 4 3\n"},
                    {"object.yaml", "format: visaccess/object-1\nid: inward\nshape:\n  mesh: tetra.obj\naccessibility:\n"
                                    "  - {name: \"-x\", direction: [-1, 0, 0], contact_curve: {points: [[0, 0.2, 0.2]], closing: [0, 0, 1]}}\n"}},
         .file = "object.yaml", .line = 4, .column = 3, .message = "wound inward"},
        // The second of box | mesh | points is the one reported.
        {.name = "obstacle_with_two_kinds",
         .scene = {.rest = "obstacles:\n  - box: {size: [0.1, 0.1, 0.1]}\n    mesh: $DATA/objects/cube.obj\n"}, .line = 9,
         .column = 5, .message = "found 'box' and 'mesh'"},
        {.name = "obstacle_mesh_that_is_not_a_mesh", .scene = {.rest = "obstacles:\n  - mesh: $DATA/objects/box.yaml\n"},
         .line = 8, .column = 5, .message = "cannot read mesh"},

        // format: keys
        {.name = "scene_first_key_not_format", .scene = {.format = "name: first_key\nformat: visaccess/scene-1\n"}, .line = 1,
         .column = 1, .message = "the first key must be 'format: visaccess/scene-1'"},
        // The first key (`id`) stands on line 2, below a comment: that is the line to report.
        {.name = "object_first_key_not_format_after_a_comment", .scene = naming_object("bad_first_key.yaml"),
         .file = "objects/bad_first_key.yaml", .line = 2, .column = 1, .message = "the first key must be 'format: visaccess/object-1'"},
        {.name = "scene_wrong_format_string", .scene = {.format = "format: visaccess/scene-2\n"}, .line = 1, .column = 1,
         .message = "got 'visaccess/scene-2'"},
        {.name = "object_wrong_format_string", .scene = naming_object("bad_format.yaml"), .file = "objects/bad_format.yaml",
         .line = 1, .column = 1, .message = "expected 'format: visaccess/object-1', got 'visaccess/scene-1'"},
        {.name = "gripper_wrong_format_string", .scene = naming_gripper("bad_format.yaml"), .file = "grippers/bad_format.yaml",
         .line = 1, .column = 1, .message = "got 'visaccess/gripper-2'"},
        {.name = "inline_gripper_wrong_format_string",
         .scene = {.gripper = "gripper:\n  format: visaccess/object-1\n  id: g\n" + parallel_jaw}, .line = 4, .column = 3,
         .message = "visaccess/gripper-1"},

        // Ids
        {.name = "target_not_among_objects", .scene = {.target = "target: cereal_box\n"}, .line = 4, .column = 1,
         .message = "target 'cereal_box' is not the id of any entry of 'objects'"},
        {.name = "duplicate_object_id",
         .scene = {.objects = "objects:\n  - id: box\n    model: $DATA/objects/box.yaml\n  - id: box\n    model: $DATA/objects/box.yaml\n"},
         .line = 8, .column = 5, .message = "duplicate object id 'box'"},
        // The offending key is `direction` (line 8), not the `expect` above it.
        {.name = "expect_names_an_unknown_access", .scene = {.rest = "expect:\n  direction: \"+z\"\n"}, .line = 8, .column = 3,
         .message = "'+z'"},
        {.name = "expect_count_of_an_unknown_access", .scene = {.rest = "expect:\n  occluded_samples: {\"+z\": 3}\n"},
         .line = 8, .column = 22, .message = "expect names access '+z'"},
        {.name = "expect_count_of_a_sample_the_access_has_not",
         .scene = {.rest = "expect:\n  gripper_occluded_samples: {\"-x\": {3: 0}}\n"}, .line = 8, .column = 37,
         .message = "expect names sample 3 of access '-x', which has 3"},
        {.name = "expect_count_keyed_by_other_than_a_sample_index",
         .scene = {.rest = "expect:\n  gripper_occluded_samples: {\"-x\": {first: 0}}\n"}, .line = 8, .column = 37,
         .message = "takes sample indices as keys, not 'first'"},
        {.name = "expect_count_that_is_negative", .scene = {.rest = "expect:\n  occluded_samples: {\"-x\": -1}\n"},
         .line = 8, .column = 22, .message = "expected an integer"},
        {.name = "expect_entry_that_is_not_a_bool", .scene = {.rest = "expect:\n  retrievable:\n    \"-x\": yes\n"}, .line = 9,
         .column = 5, .message = "expected true or false, got 'yes'"},
        // Found in review: a target outside the workspace would be cut by the grid's depth range.
        {.name = "target_outside_the_workspace",
         .scene = {.objects = "objects:\n  - {id: box, model: $DATA/objects/box.yaml, pose: {position: [0, 0, 3]}}\n"}, .line = 4,
         .column = 1, .message = "does not lie inside the workspace"},

        // Point clouds, quality and expectations
        {.name = "points_obstacle_missing_cloud_at_its_key",
         .scene = {.rest = "obstacles:\n  - points: ../clouds/clutter.ply\noctree:\n  resolution: 0.004\n  levels:\n    - {cell: 0.004}\n"},
         .line = 8, .column = 5, .message = "cannot read point cloud"},
        {.name = "conservative_must_be_a_boolean", .scene = {.analysis = "analysis:\n  conservative: 1\n"}, .line = 4,
         .column = 3, .message = "expected true or false, got '1'"},
        {.name = "min_clearance_beyond_what_is_measured", .scene = {.analysis = "analysis:\n  min_clearance: 0.06\n"}, .line = 4,
         .column = 3, .message = "min_clearance must be at most 0.05 m"},
        {.name = "a_priority_that_is_not_a_number", .scene = {.analysis = "analysis:\n  priorities: {\"-x\": high}\n"}, .line = 4,
         .column = 16, .message = "expected a number"},  // at the key
        {.name = "an_expected_range_upside_down", .scene = {.rest = "expect:\n  overlap: [0.6, 0.4]\n"}, .line = 8, .column = 3,
         .message = "expected [min, max] with min <= max"},

        // Huge and tiny numbers (issue 11, defects 5 and 9). 1e-400 underflows to zero: a size
        // that is not above zero, not a non-finite number.
        {.name = "tiny_size_underflows_to_zero",
         .scene = {.objects = "objects:\n  - {id: box, model: $DATA/objects/box.yaml, pose: {orientation: {xyzw: [0, 0, 1e200, 1e200]}}}\n",
                   .rest = "obstacles:\n  - {box: {size: [0.01, 0.01, 1e-400]}, pose: {orientation: {xyzw: [1e-200, 0, 0, 0]}}}\n"},
         .line = 8, .column = 12, .message = "above zero"},
        // 1e19 made the ray caster abort (Embree's ray.valid()) and GL answer "accessible".
        {.name = "contact_point_beyond_the_coordinate_limit",
         .scene = {.objects = "objects:\n  - {id: box, model: object.yaml}\n"},
         .beside = {{"object.yaml", object_with_access("contact_curve: {points: [[1e19, 0, 0]], closing: [0, 0, 1]}")}},
         .file = "object.yaml", .line = 7, .column = 31,
         .message = "expected a coordinate of at most 10000 m (the limit on every coordinate and length) in magnitude, got 1e19"},
        {.name = "workspace_beyond_the_coordinate_limit",
         .scene = {.workspace = "workspace: {min: [-1e19, -0.3, -0.3], max: [0.3, 0.3, 0.3]}\n"}, .line = 2, .column = 19,
         .message = "at most 10000 m"},
        {.name = "resolution_beyond_the_length_limit", .scene = {.analysis = "analysis:\n  resolution: 1e308\n"}, .line = 4,
         .column = 3, .message = "expected a length of at most 10000 m (the limit on every coordinate and length), got 1e308"},
        {.name = "gripper_opening_beyond_the_length_limit",
         .scene = {.gripper = "gripper:\n  id: wide\n  parallel_jaw:\n    opening: 1e308\n"
                              "    finger: {length: 0.04, width: 0.01, thickness: 0.01}\n    palm: {size: [0.06, 0.02, 0.02]}\n"},
         .line = 6, .column = 5, .message = "expected a length of at most 10000 m"},
        // One millimetre past 1e4 m (the limit itself loads: the_coordinate_limit_itself_is_accepted).
        {.name = "the_coordinate_limit_and_a_millimetre",
         .scene = {.objects = limit_rpy,
                   .rest = "obstacles:\n  - {box: {size: [0.1, 0.1, 0.1]}, pose: {position: [10000.001, 0, 0]}}\n"},
         .line = 8, .column = 54, .message = "got 10000.001"},

        // Tags, YAML 1.2 spellings, long values, NUL bytes
        {.name = "str_tag_is_a_string_not_a_number", .scene = {.analysis = "analysis:\n  contact_tolerance: !!str 0.001\n"},
         .line = 4, .column = 3, .message = "expected a number, got the string \"0.001\""},
        {.name = "unknown_tag_is_refused", .scene = {.analysis = "analysis:\n  resolution: !metres 0.001\n"}, .line = 4,
         .column = 3, .message = "expected a number, got a value tagged '!metres'"},
        {.name = "bool_tag_on_a_number_is_refused", .scene = {.analysis = "analysis: {resolution: !!bool 0.001}\n"}, .line = 3,
         .column = 12, .message = "tagged 'tag:yaml.org,2002:bool'"},
        // YAML 1.1's yes/no/on/off are strings in 1.2's core schema, and so is tRUE.
        {.name = "yaml_1_2_mixed_case_tRUE_is_not_a_boolean", .scene = {.rest = "expect: {accessible: tRUE}\n"}, .line = 7,
         .column = 10, .message = "expected true or false, got 'tRUE'"},
        {.name = "a_long_bad_value_is_cut_in_the_message", .scene = {.analysis = "analysis:\n  mode: x" + long_value + "\n"},
         .line = 4, .column = 3, .message = "got 'x" + long_value.substr(0, 59) + "... (100001 characters)'"},
        // A long unknown key too (an explicit key: YAML caps implicit ones at 1024 characters).
        {.name = "a_long_unknown_key_is_cut_in_the_message", .scene = only("format: visaccess/scene-1\n? " + long_value + "\n: 1\n"),
         .line = 2, .column = 3, .message = "unknown key '" + long_value.substr(0, 60) + "... (100000 characters)'"},
        // The NUL stands on line 3 (column 20), with whatever column YAML gives it.
        {.name = "a_nul_byte_is_reported_as_such_where_it_stands",
         .scene = only("format: visaccess/scene-1\n"
                       "workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}\n"
                       "gripper: $DATA/grip\0pers/small.yaml\n"
                       "target: box\n"s),
         .line = 3, .column = any_column, .message = "a NUL byte: YAML text cannot contain one"},
        // A "\0" escape is legal YAML, but a NUL in a name or a path would cut it short.
        {.name = "a_nul_escape_in_a_string_is_refused", .scene = {.format = "format: visaccess/scene-1\nname: \"paper\\0cereal\"\n"},
         .line = 2, .column = 1, .message = "a string must not contain a NUL character, got \"paper\\x00cereal\""},
        // Found by fuzz_gripper: yaml-cpp 0.7 never ends LoadAll on a file that is just ",".
        {.name = "a_comma_where_a_document_starts_is_an_error_not_a_hang", .scene = comma,
         .beside = {{"comma_gripper.yaml", ","}}, .file = "comma_gripper.yaml", .line = 1, .column = 1,
         .message = "YAML: unexpected ',' where a document should start"},
        {.name = "a_comma_after_the_document_marker", .scene = comma, .beside = {{"comma_gripper.yaml", "--- ,"}},
         .file = "comma_gripper.yaml", .line = 1, .column = 5, .message = "YAML: unexpected ','"},
        {.name = "a_second_document", .scene = comma,
         .beside = {{"comma_gripper.yaml", "format: visaccess/gripper-1\n---\nformat: visaccess/gripper-1\n"}},
         .file = "comma_gripper.yaml", .line = 2, .column = 1, .message = "expected one YAML document, found a second one here"},
    };
}

// Each row its own case: ctest runs them one by one, by name.
const bool error_cases_registered = [] {
    for (ErrorCase& c : error_cases()) {
        std::string name = c.name;
        test::add_case(std::move(name), [c = std::move(c)] { check_error(c); });
    }
    return true;
}();

}  // namespace

// ---------------------------------------------------------------------------------------
// Errors the table cannot say

TEST_CASE(error_text_is_file_line_col_error_what) {
    const fs::path s = write_scene("what", {.rest = "colour: red\n"});
    try {
        load_scene(s);
        CHECK(false && "it loaded");
    } catch (const InputError& e) {
        const std::string what = e.what();
        CHECK_EQ(what.rfind(s.string() + ":7:1: error: unknown key 'colour'", 0), 0u);
    }
}

TEST_CASE(missing_scene_file) {
    expect_error(scratch() / "no_such_scene.yaml", "no_such_scene.yaml", 1, 1, "does not exist");
}

TEST_CASE(open_target_mesh_names_an_open_edge) {
    try {
        load_scene(write_scene("open_mesh", naming_object("bad_open_mesh.yaml")));
        CHECK(false && "it loaded");
    } catch (const InputError& e) {
        CHECK(ends_with(e.where().file, "objects/bad_open_mesh.yaml"));
        CHECK_EQ(e.where().line, 5u);
        CHECK_EQ(e.where().column, 3u);
        const std::string& m = e.message();
        CHECK(m.find("open_cube.obj' must be closed") != std::string::npos);
        CHECK(m.find("not closed: open edge (") != std::string::npos);
        // The edge named is one of the missing top face's: both of its ends at z = 0.05.
        CHECK(m.find(", 0.05) - (") != std::string::npos);
        CHECK(ends_with(m, ", 0.05)"));
    }
}

TEST_CASE(a_long_bad_value_gives_a_short_message) {
    try {
        load_scene(write_scene("long_value_short", {.analysis = "analysis:\n  mode: x" + long_value + "\n"}));
        CHECK(false && "it loaded");
    } catch (const InputError& e) {
        CHECK(e.message().size() < 200);
    }
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
