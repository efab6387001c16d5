// load_scene (engine/io/scene_loader.hpp) against docs/formats.md: every class of bad input
// is an InputError naming the right file (the object or gripper file when that is the one
// that is wrong), the line (and where it matters the column) of the offending key, and
// what is wrong; and good input loads into the world it describes.
//
// Object, gripper and mesh files live in engine/tests/data/ (each says at its top what it
// breaks, and marks the offending line). Scenes are mostly written from here to a scratch
// folder: each is a raw string whose first line is line 1 of the file, and the offending
// line is marked `# <- line N`. `$DATA` in them stands for the data folder.
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <source_location>
#include <string>

#include "check.hpp"
#include "visaccess/io/scene_loader.hpp"

using namespace visaccess;
namespace fs = std::filesystem;

namespace {

fs::path data_dir() {
    // ctest sets VISACCESS_TEST_DATA; run by hand, the data lies beside this source file.
    if (const char* d = std::getenv("VISACCESS_TEST_DATA")) return d;
    return fs::path(__FILE__).parent_path() / "data";
}

fs::path data(const std::string& relative) { return data_dir() / relative; }

// A folder of its own for this run's scene files, removed at exit.
struct Scratch {
    fs::path dir;
    Scratch() {
        dir = fs::temp_directory_path() / ("visaccess_test_loading_" + std::to_string(::getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    ~Scratch() {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
};

const fs::path& scratch() {
    static const Scratch s;
    return s.dir;
}

// Writes `text` (with $DATA replaced by the data folder) to the scratch folder.
fs::path write(const std::string& name, std::string text) {
    const std::string dir = data_dir().string();
    for (std::size_t at = text.find("$DATA"); at != std::string::npos; at = text.find("$DATA", at + dir.size()))
        text.replace(at, 5, dir);
    const fs::path path = scratch() / name;
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
    return path;
}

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

// A scene naming one object file (and the small gripper): for the object files' cases.
fs::path scene_naming_object(const std::string& object_file) {
    return write("object_" + fs::path(object_file).stem().string() + ".yaml",
                 "format: visaccess/scene-1\n"
                 "workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}\n"
                 "gripper: $DATA/grippers/small.yaml\n"
                 "target: it\n"
                 "objects:\n"
                 "  - id: it\n"
                 "    model: $DATA/objects/" + object_file + "\n");
}

// A scene naming one gripper file: for the gripper files' cases.
fs::path scene_naming_gripper(const std::string& gripper_file) {
    return write("gripper_" + fs::path(gripper_file).stem().string() + ".yaml",
                 "format: visaccess/scene-1\n"
                 "workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}\n"
                 "gripper: $DATA/grippers/" + gripper_file + "\n"
                 "target: box\n"
                 "objects:\n"
                 "  - id: box\n"
                 "    model: $DATA/objects/box.yaml\n");
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Error format

TEST_CASE(error_text_is_file_line_col_error_what) {
    const fs::path s = write("what.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
colour: red    # <- line 4
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    try {
        load_scene(s);
        CHECK(false && "it loaded");
    } catch (const InputError& e) {
        const std::string what = e.what();
        CHECK_EQ(what.rfind(s.string() + ":4:1: error: unknown key 'colour'", 0), 0u);
    }
}

// ---------------------------------------------------------------------------------------
// Unknown keys

TEST_CASE(unknown_key_at_top_of_scene) {
    const fs::path s = write("unknown_top.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
colour: red    # <- line 4
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "unknown_top.yaml", 4, 1, "unknown key 'colour'");
}

TEST_CASE(unknown_key_in_analysis) {
    const fs::path s = write("unknown_analysis.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
analysis:
  resolution: 0.001
  resolutoin: 0.002    # <- line 5, column 3
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "unknown_analysis.yaml", 5, 3, "unknown key 'resolutoin'");
}

TEST_CASE(unknown_key_in_flow_pose) {
    const fs::path s = write("unknown_pose.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - id: box
    model: $DATA/objects/box.yaml
    pose: {position: [0, 0, 0], orientaton: {rpy: [0, 0, 0]}}    # <- line 8, column 33
)");
    expect_error(s, "unknown_pose.yaml", 8, 33, "unknown key 'orientaton'");
}

TEST_CASE(unknown_key_in_object_file) {
    expect_error(scene_naming_object("bad_unknown_key.yaml"), "objects/bad_unknown_key.yaml", 4, 1,
                 "unknown key 'colour'");
}

TEST_CASE(duplicate_key) {
    const fs::path s = write("duplicate_key.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
target: box    # <- line 5
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "duplicate_key.yaml", 5, 1, "duplicate key 'target'");
}

// ---------------------------------------------------------------------------------------
// Missing required keys

TEST_CASE(missing_required_key_of_scene) {
    // The mapping that lacks the key is the document itself: reported at its start.
    const fs::path s = write("missing_target.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "missing_target.yaml", 1, 1, "missing required key 'target'");
}

TEST_CASE(missing_required_key_of_workspace) {
    const fs::path s = write("missing_max.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3]}    # <- line 2: no max
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "missing_max.yaml", 2, 1, "missing required key 'max'");
}

TEST_CASE(missing_required_key_of_object_entry) {
    const fs::path s = write("missing_model.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - id: box    # <- line 6, column 5: this entry has no model
    pose: {position: [0, 0, 0]}
)");
    expect_error(s, "missing_model.yaml", 6, 5, "missing required key 'model'");
}

TEST_CASE(missing_required_key_in_object_file) {
    expect_error(scene_naming_object("bad_missing_closing.yaml"), "objects/bad_missing_closing.yaml", 9, 5,
                 "missing required key 'closing'");
}

TEST_CASE(missing_required_key_of_inline_gripper) {
    const fs::path s = write("missing_finger.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper:
  id: g
  parallel_jaw: {opening: 0.05, palm: {size: [0.06, 0.02, 0.02]}}    # <- line 5, column 3: no finger
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "missing_finger.yaml", 5, 3, "missing required key 'finger'");
}

// ---------------------------------------------------------------------------------------
// Wrong types

TEST_CASE(string_where_a_number_is_expected) {
    const fs::path s = write("string_number.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
analysis:
  resolution: fine    # <- line 4
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "string_number.yaml", 4, 3, "expected a number, got 'fine'");
}

TEST_CASE(mapping_where_a_list_is_expected) {
    const fs::path s = write("map_for_list.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects: {id: box, model: $DATA/objects/box.yaml}    # <- line 5
)");
    expect_error(s, "map_for_list.yaml", 5, 1, "expected a list");
}

TEST_CASE(mapping_where_a_vector_is_expected) {
    const fs::path s = write("map_for_vec3.yaml", R"(format: visaccess/scene-1
workspace:
  min: {x: -0.3, y: -0.3, z: -0.3}    # <- line 3
  max: [0.3, 0.3, 0.3]
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "map_for_vec3.yaml", 3, 3, "expected a list of 3 numbers");
}

TEST_CASE(quoted_number_in_scene) {
    const fs::path s = write("quoted_number.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
analysis:
  contact_tolerance: "0.001"    # <- line 4
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "quoted_number.yaml", 4, 3, "got the string \"0.001\"");
}

TEST_CASE(quoted_number_in_a_list_is_reported_at_the_item) {
    const fs::path s = write("quoted_item.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - id: box
    model: $DATA/objects/box.yaml
    pose: {position: [0, '0.1', 0]}    # <- line 8, column 26 (the item)
)");
    expect_error(s, "quoted_item.yaml", 8, 26, "got the string \"0.1\"");
}

TEST_CASE(quoted_number_in_object_file) {
    expect_error(scene_naming_object("bad_quoted_number.yaml"), "objects/bad_quoted_number.yaml", 7, 5,
                 "got the string \"0.12\"");
}

TEST_CASE(quoted_integer_is_not_an_integer) {
    const fs::path o = write("quoted_samples/object.yaml", R"(format: visaccess/object-1
id: box
shape: {box: {size: [0.1, 0.1, 0.1]}}
accessibility:
  - name: "-x"
    direction: [-1, 0, 0]
    contact_curve: {points: [[0.05, 0, 0]], closing: [0, 0, 1], samples: "3"}    # <- line 7, column 65
)");
    const fs::path s = write("quoted_samples/scene.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: object.yaml}
)");
    expect_error(s, "quoted_samples/object.yaml", 7, 65, "expected an integer");
}

TEST_CASE(quoted_bool_is_not_a_bool) {
    // formats.md: a wrong type is an error. "false" quoted is a string, as "0.1" quoted is
    // (the loader refuses quoted numbers and quoted integers; a quoted bool must go too).
    const fs::path s = write("quoted_bool.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
analysis:
  quality: "false"    # <- line 4
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "quoted_bool.yaml", 4, 3, "true or false");
}

TEST_CASE(number_where_a_choice_is_expected) {
    const fs::path s = write("bad_mode.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
analysis:
  mode: nearest    # <- line 4
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "bad_mode.yaml", 4, 3, "expected one of near, far, got 'nearest'");
}

// ---------------------------------------------------------------------------------------
// Non-finite numbers

TEST_CASE(non_finite_inf) {
    const fs::path s = write("inf.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
analysis:
  contact_tolerance: .inf    # <- line 4
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "inf.yaml", 4, 3, "finite");
}

TEST_CASE(non_finite_minus_inf_in_a_list) {
    const fs::path s = write("minus_inf.yaml", R"(format: visaccess/scene-1
workspace: {min: [-.inf, -0.3, -0.3], max: [0.3, 0.3, 0.3]}    # <- line 2, column 19 (the item)
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "minus_inf.yaml", 2, 19, "finite");
}

TEST_CASE(non_finite_nan_in_object_file) {
    expect_error(scene_naming_object("bad_nan_priority.yaml"), "objects/bad_nan_priority.yaml", 9, 5, "finite");
}

TEST_CASE(non_finite_plain_nan_and_overflow) {
    // `nan` and 1e999 are what strtod reads as non-finite: refused as such.
    const fs::path s = write("plain_nan.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - id: box
    model: $DATA/objects/box.yaml
    pose: {position: [nan, 0, 0]}    # <- line 8, column 23
)");
    expect_error(s, "plain_nan.yaml", 8, 23, "finite");
    const fs::path s2 = write("overflow.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 1e999]}    # <- line 2, column 54
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s2, "overflow.yaml", 2, 54, "finite");
}

// ---------------------------------------------------------------------------------------
// Values out of range

TEST_CASE(obstacle_box_size_not_above_zero) {
    const fs::path s = write("obstacle_size.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
obstacles:
  - box:
      size: [0.1, -0.1, 0.1]    # <- line 9
)");
    expect_error(s, "obstacle_size.yaml", 9, 7, "above zero");
}

TEST_CASE(object_box_size_not_above_zero) {
    expect_error(scene_naming_object("bad_box_size.yaml"), "objects/bad_box_size.yaml", 5, 9, "above zero");
}

TEST_CASE(resolution_not_above_zero) {
    const fs::path s = write("resolution_zero.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
analysis:
  resolution: 0    # <- line 4
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "resolution_zero.yaml", 4, 3, "above zero");
}

TEST_CASE(locality_radius_not_above_zero) {
    const fs::path s = write("radius_zero.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
analysis:
  locality_radius: -0.1    # <- line 4
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "radius_zero.yaml", 4, 3, "above zero");
}

TEST_CASE(cylinder_radius_not_above_zero) {
    expect_error(scene_naming_object("bad_cylinder_radius.yaml"), "objects/bad_cylinder_radius.yaml", 6, 5,
                 "above zero");
}

TEST_CASE(finger_length_not_above_zero_in_gripper_file) {
    expect_error(scene_naming_gripper("bad_finger_length.yaml"), "grippers/bad_finger_length.yaml", 6, 12,
                 "above zero");
}

TEST_CASE(opening_not_above_zero_in_inline_gripper) {
    const fs::path s = write("opening_zero.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper:
  id: g
  parallel_jaw:
    opening: 0.0    # <- line 6
    finger: {length: 0.04, width: 0.01, thickness: 0.01}
    palm: {size: [0.06, 0.02, 0.02]}
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "opening_zero.yaml", 6, 5, "above zero");
}

TEST_CASE(negative_contact_tolerance) {
    const fs::path s = write("tolerance_negative.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
analysis:
  contact_tolerance: -0.0001    # <- line 4
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "tolerance_negative.yaml", 4, 3, "zero or more");
}

TEST_CASE(samples_zero) {
    expect_error(scene_naming_object("bad_samples_zero.yaml"), "objects/bad_samples_zero.yaml", 12, 7,
                 "expected an integer from 1 to");
}

TEST_CASE(workspace_max_not_above_min) {
    const fs::path s = write("workspace_flat.yaml", R"(format: visaccess/scene-1
workspace:
  min: [-0.3, -0.3, 0.1]
  max: [0.3, 0.3, 0.1]    # <- line 4
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "workspace_flat.yaml", 4, 3, "above min");
}

TEST_CASE(grid_too_large_for_the_resolution) {
    // The workspace's diagonal is 1.04 m: 0.1 mm pixels would need 10392 per edge (> 8192).
    const fs::path s = write("grid_too_large.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
analysis:
  resolution: 0.0001    # <- line 4
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "grid_too_large.yaml", 4, 3, "the limit is 8192");
}

TEST_CASE(grid_too_large_at_the_default_resolution) {
    // No `analysis`: the default 0.5 mm over a 10.4 m diagonal; reported at the workspace.
    const fs::path s = write("grid_too_large_default.yaml", R"(format: visaccess/scene-1
workspace: {min: [-3, -3, -3], max: [3, 3, 3]}    # <- line 2
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "grid_too_large_default.yaml", 2, 1, "pixels per edge");
}

TEST_CASE(resolution_larger_than_the_workspace) {
    // Issue 11 defect 5: a resolution larger than the workspace gave a 1-pixel grid (1e308
    // is now refused as a length; 5 m is not). The workspace's smallest edge (0.2 m, along
    // z) is the limit, and the message says so.
    const fs::path s = write("resolution_beyond_workspace.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.1], max: [0.3, 0.3, 0.1]}
analysis:
  resolution: 5    # <- line 4
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "resolution_beyond_workspace.yaml", 4, 3,
                 "resolution 5 m is larger than the workspace: the limit is its smallest edge, 0.2 m");
    // Just above the smallest edge is refused, the edge itself is not.
    const fs::path above = write("resolution_above_workspace_edge.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.1], max: [0.3, 0.3, 0.1]}
analysis: {resolution: 0.2001}    # <- line 3
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(above, "resolution_above_workspace_edge.yaml", 3, 12, "the limit is its smallest edge, 0.2 m");
    const fs::path at = write("resolution_at_workspace_edge.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.1], max: [0.3, 0.3, 0.1]}
analysis: {resolution: 0.2}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    CHECK_EQ(load_scene(at).settings.resolution, 0.2);
}

// ---------------------------------------------------------------------------------------
// Missing and unreadable files

TEST_CASE(missing_scene_file) {
    expect_error(scratch() / "no_such_scene.yaml", "no_such_scene.yaml", 1, 1, "does not exist");
}

TEST_CASE(model_names_a_missing_file) {
    // The scene is what is wrong: reported at its `model` key.
    const fs::path s = write("missing_model_file.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - id: box
    model: $DATA/objects/no_such_object.yaml    # <- line 7
)");
    expect_error(s, "missing_model_file.yaml", 7, 5, "no_such_object.yaml' does not exist");
}

TEST_CASE(model_names_a_folder) {
    const fs::path s = write("model_is_folder.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - id: box
    model: $DATA/objects    # <- line 7
)");
    expect_error(s, "model_is_folder.yaml", 7, 5, "not a regular file");
}

TEST_CASE(gripper_names_a_missing_file) {
    expect_error(scene_naming_gripper("no_such_gripper.yaml"), "gripper_no_such_gripper.yaml", 3, 1,
                 "does not exist");
}

TEST_CASE(shape_mesh_names_a_missing_file) {
    expect_error(scene_naming_object("bad_missing_mesh.yaml"), "objects/bad_missing_mesh.yaml", 5, 3,
                 "no_such_mesh.obj' does not exist");
}

TEST_CASE(obstacle_mesh_names_a_missing_file) {
    const fs::path s = write("missing_obstacle_mesh.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
obstacles:
  - mesh: shelf.obj    # <- line 8 (relative to the scene's folder, where there is none)
)");
    expect_error(s, "missing_obstacle_mesh.yaml", 8, 5, "does not exist");
}

TEST_CASE(object_file_with_broken_yaml) {
    // Reported in the object file, where the parser stopped: the stray `}`.
    expect_error(scene_naming_object("bad_yaml_syntax.yaml"), "objects/bad_yaml_syntax.yaml", 5, 31, "YAML: ");
}

TEST_CASE(object_file_that_is_not_yaml_mapping) {
    // An STL file named as an object entry: YAML reads it as one long string.
    const fs::path s = write("model_is_stl.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/cube.stl}
)");
    expect_error(s, "objects/cube.stl", 1, 1, "expected a mapping at the top of the file");
}

TEST_CASE(empty_scene_file) {
    const fs::path s = write("empty.yaml", "# nothing but a comment\n");
    expect_error(s, "empty.yaml", 1, 1, "expected a mapping");
}

// ---------------------------------------------------------------------------------------
// Directions and orientations

TEST_CASE(zero_length_access_direction) {
    expect_error(scene_naming_object("bad_zero_direction.yaml"), "objects/bad_zero_direction.yaml", 8, 5,
                 "zero length");
}

TEST_CASE(zero_quaternion) {
    const fs::path s = write("zero_quaternion.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - id: box
    model: $DATA/objects/box.yaml
    pose:
      orientation: {xyzw: [0, 0, 0, 0]}    # <- line 9, column 21 (`xyzw`)
)");
    expect_error(s, "zero_quaternion.yaml", 9, 21, "quaternion must not be zero");
}

TEST_CASE(both_xyzw_and_rpy) {
    const fs::path s = write("xyzw_and_rpy.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - id: box
    model: $DATA/objects/box.yaml
    pose: {orientation: {xyzw: [0, 0, 0, 1], rpy: [0, 0, 0]}}    # <- line 8, column 46 (`rpy`)
)");
    expect_error(s, "xyzw_and_rpy.yaml", 8, 46, "found 'xyzw' and 'rpy'");
}

TEST_CASE(quaternion_with_three_numbers) {
    const fs::path s = write("xyzw_three.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - id: box
    model: $DATA/objects/box.yaml
    pose: {orientation: {xyzw: [0, 0, 1]}}    # <- line 8, column 26
)");
    expect_error(s, "xyzw_three.yaml", 8, 26, "4 numbers");
}

TEST_CASE(closing_axis_parallel_to_direction) {
    expect_error(scene_naming_object("bad_closing_parallel.yaml"), "objects/bad_closing_parallel.yaml", 11, 7,
                 "parallel to the access direction");
}

// ---------------------------------------------------------------------------------------
// Polygons

TEST_CASE(polygon_with_collinear_points) {
    const fs::path s = write("polygon_collinear.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
planes:
  - id: line
    polygon: [[0, 0, 0], [0.1, 0.1, 0], [0.2, 0.2, 0], [0.3, 0.3, 0]]    # <- line 9
)");
    expect_error(s, "polygon_collinear.yaml", 9, 5, "degenerate");
}

TEST_CASE(polygon_not_planar) {
    const fs::path s = write("polygon_bent.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
planes:
  - id: bent
    polygon: [[-0.3, -0.3, 0], [0.3, -0.3, 0], [0.3, 0.3, 0.05], [-0.3, 0.3, 0]]    # <- line 9
)");
    expect_error(s, "polygon_bent.yaml", 9, 5, "not planar");
}

TEST_CASE(polygon_with_two_points) {
    const fs::path s = write("polygon_two.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
planes:
  - polygon: [[0, 0, 0], [0.1, 0, 0]]    # <- line 8, column 5
)");
    expect_error(s, "polygon_two.yaml", 8, 5, "at least 3");
}

TEST_CASE(polygon_with_collinear_points_away_from_the_origin) {
    // Exactly collinear (steps of (0.006, 0.004, -0.004)), a few metres from the origin.
    const fs::path s = write("polygon_collinear_far.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
planes:
  - polygon: [[-3.115, -4.473, -0.416], [-3.109, -4.469, -0.42], [-3.103, -4.465, -0.424]]    # <- line 8
)");
    expect_error(s, "polygon_collinear_far.yaml", 8, 5, "degenerate");
}

// ---------------------------------------------------------------------------------------
// Meshes that must be closed

TEST_CASE(open_target_mesh_names_an_open_edge) {
    try {
        load_scene(scene_naming_object("bad_open_mesh.yaml"));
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

TEST_CASE(inconsistently_wound_target_mesh) {
    expect_error(scene_naming_object("bad_miswound_mesh.yaml"), "objects/bad_miswound_mesh.yaml", 5, 3,
                 "inconsistent winding");
}

TEST_CASE(open_gripper_mesh) {
    expect_error(scene_naming_gripper("bad_open_mesh.yaml"), "grippers/bad_open_mesh.yaml", 5, 3, "open edge");
}

TEST_CASE(inward_wound_target_mesh) {
    // A closed tetrahedron with every face turned inside out.
    write("inward/tetra.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 4 2\nf 1 3 4\nf 2 4 3\n");
    write("inward/object.yaml", R"(format: visaccess/object-1
id: inward
shape:
  mesh: tetra.obj    # <- line 4
accessibility:
  - {name: "-x", direction: [-1, 0, 0], contact_curve: {points: [[0, 0.2, 0.2]], closing: [0, 0, 1]}}
)");
    const fs::path s = write("inward/scene.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: t
objects:
  - {id: t, model: object.yaml}
)");
    expect_error(s, "inward/object.yaml", 4, 3, "wound inward");
}

TEST_CASE(obstacle_with_two_kinds) {
    const fs::path s = write("obstacle_two_kinds.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
obstacles:
  - box: {size: [0.1, 0.1, 0.1]}
    mesh: $DATA/objects/cube.obj    # <- line 9: the second of box | mesh | points
)");
    expect_error(s, "obstacle_two_kinds.yaml", 9, 5, "found 'box' and 'mesh'");
}

TEST_CASE(obstacle_mesh_that_is_not_a_mesh) {
    const fs::path s = write("obstacle_not_mesh.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
obstacles:
  - mesh: $DATA/objects/box.yaml    # <- line 8: YAML, not a mesh
)");
    expect_error(s, "obstacle_not_mesh.yaml", 8, 5, "cannot read mesh");
}

// ---------------------------------------------------------------------------------------
// format: keys

TEST_CASE(scene_first_key_not_format) {
    const fs::path s = write("first_key.yaml", R"(name: first_key    # <- line 1
format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "first_key.yaml", 1, 1, "the first key must be 'format: visaccess/scene-1'");
}

TEST_CASE(object_first_key_not_format_after_a_comment) {
    // The first key (`id`) stands on line 2, below a comment: that is the line to report.
    expect_error(scene_naming_object("bad_first_key.yaml"), "objects/bad_first_key.yaml", 2, 1,
                 "the first key must be 'format: visaccess/object-1'");
}

TEST_CASE(scene_wrong_format_string) {
    const fs::path s = write("format_version.yaml", R"(format: visaccess/scene-2    # <- line 1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "format_version.yaml", 1, 1, "got 'visaccess/scene-2'");
}

TEST_CASE(object_wrong_format_string) {
    expect_error(scene_naming_object("bad_format.yaml"), "objects/bad_format.yaml", 1, 1,
                 "expected 'format: visaccess/object-1', got 'visaccess/scene-1'");
}

TEST_CASE(gripper_wrong_format_string) {
    expect_error(scene_naming_gripper("bad_format.yaml"), "grippers/bad_format.yaml", 1, 1,
                 "got 'visaccess/gripper-2'");
}

TEST_CASE(inline_gripper_wrong_format_string) {
    const fs::path s = write("inline_gripper_format.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper:
  format: visaccess/object-1    # <- line 4
  id: g
  parallel_jaw: {opening: 0.05, finger: {length: 0.04, width: 0.01, thickness: 0.01}, palm: {size: [0.06, 0.02, 0.02]}}
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "inline_gripper_format.yaml", 4, 3, "visaccess/gripper-1");
}

// ---------------------------------------------------------------------------------------
// Ids

TEST_CASE(target_not_among_objects) {
    const fs::path s = write("target_unknown.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: cereal_box    # <- line 4
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "target_unknown.yaml", 4, 1, "target 'cereal_box' is not the id of any entry of 'objects'");
}

TEST_CASE(duplicate_object_id) {
    const fs::path s = write("duplicate_id.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - id: box
    model: $DATA/objects/box.yaml
  - id: box    # <- line 8, column 5
    model: $DATA/objects/box.yaml
)");
    expect_error(s, "duplicate_id.yaml", 8, 5, "duplicate object id 'box'");
}

TEST_CASE(expect_names_an_unknown_access) {
    // The offending key is `direction` (line 8), not the `expect` above it.
    const fs::path s = write("expect_unknown.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
expect:
  direction: "+z"    # <- line 8
)");
    expect_error(s, "expect_unknown.yaml", 8, 3, "'+z'");
}

TEST_CASE(expect_entry_that_is_not_a_bool) {
    const fs::path s = write("expect_not_bool.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
expect:
  retrievable:
    "-x": yes    # <- line 9
)");
    expect_error(s, "expect_not_bool.yaml", 9, 5, "expected true or false, got 'yes'");
}

// ---------------------------------------------------------------------------------------
// Not yet supported

TEST_CASE(points_obstacle_missing_cloud_at_its_key) {
    const fs::path s = write("points.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
obstacles:
  - points: ../clouds/clutter.ply    # <- line 8, column 5
octree:
  resolution: 0.004
  levels:
    - {cell: 0.004}
)");
    expect_error(s, "points.yaml", 8, 5, "cannot read point cloud");
}

TEST_CASE(quality_clearance_and_priorities_are_read) {
    const fs::path s = write("quality.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
analysis:
  quality: true
  min_overlap: 0.25
  priorities: {"-x": 7.5}
  clearance: true
  min_clearance: 0.004
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    const World w = load_scene(s);
    CHECK(w.settings.quality);
    CHECK_NEAR(w.settings.min_overlap, 0.25, 0.0);
    CHECK(w.settings.clearance);
    CHECK_NEAR(w.settings.min_clearance, 0.004, 0.0);
    REQUIRE(w.settings.priorities.size() == 1u);
    CHECK_EQ(w.settings.priorities[0].first, std::string("-x"));
    CHECK_NEAR(w.target_object().access[0].priority, 7.5, 0.0);  // replaced, stored 1
    CHECK_EQ(w.gripper.sideways.size(), w.gripper.mesh.vertices.size());
}

TEST_CASE(conservative_is_read_and_must_be_a_boolean) {
    const fs::path s = write("conservative.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
analysis:
  conservative: true
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    CHECK(load_scene(s).settings.conservative);  // and a warning on stderr, at 4:3
    const fs::path bad = write("conservative_bad.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
analysis:
  conservative: 1    # <- line 4
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(bad, "conservative_bad.yaml", 4, 3, "expected true or false, got '1'");
}

TEST_CASE(min_clearance_beyond_what_is_measured) {
    const fs::path s = write("min_clearance.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
analysis:
  min_clearance: 0.06    # <- line 4
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "min_clearance.yaml", 4, 3, "min_clearance must be at most 0.05 m");
}

TEST_CASE(a_priority_that_is_not_a_number) {
    const fs::path s = write("priority_text.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
analysis:
  priorities: {"-x": high}    # <- line 4, column 16 (the key)
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "priority_text.yaml", 4, 16, "expected a number");
}

TEST_CASE(an_expected_range_upside_down) {
    const fs::path s = write("range.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
expect:
  overlap: [0.6, 0.4]    # <- line 8
)");
    expect_error(s, "range.yaml", 8, 3, "expected [min, max] with min <= max");
}

// ---------------------------------------------------------------------------------------
// Good input

TEST_CASE(xyzw_and_rpy_give_the_same_pose) {
    // rpy (90, 0, 90 degrees) = Rz(90) Rx(90): x -> y, y -> z, z -> x, which is the
    // quaternion (0.5, 0.5, 0.5, 0.5); given unnormalised as (1, 1, 1, 1).
    const fs::path s = write("xyzw_rpy.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: by_rpy
objects:
  - id: by_rpy
    model: $DATA/objects/box.yaml
    pose: {position: [0.1, 0.2, 0.05], orientation: {rpy: [1.5707963267948966, 0, 1.5707963267948966]}}
  - id: by_xyzw
    model: $DATA/objects/box.yaml
    pose: {position: [0.1, 0.2, 0.05], orientation: {xyzw: [1, 1, 1, 1]}}
)");
    const World w = load_scene(s);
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
    const fs::path s = write("pose_optional.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: c
objects:
  - {id: a, model: $DATA/objects/box.yaml}
  - {id: b, model: $DATA/objects/box.yaml, pose: {}}
  - {id: c, model: $DATA/objects/box.yaml, pose: {orientation: {rpy: [0, 0, 1.5707963267948966]}}}
)");
    const World w = load_scene(s);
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
    const fs::path s = write("relative/scene.yaml", R"(format: visaccess/scene-1
workspace: {min: [-1.1, -1.1, -1.1], max: [1.1, 1.1, 1.1]}
gripper: $DATA/grippers/small.yaml
target: t
objects:
  - {id: t, model: sub/thing.yaml}
)");
    const World w = load_scene(s);
    REQUIRE(w.objects.size() == 1u);
    CHECK_EQ(w.objects[0].local.triangles.size(), 4u);
    CHECK_EQ(w.objects[0].local.vertices.size(), 4u);
    CHECK_NEAR(w.objects[0].local.signed_volume(), 1.0 / 6.0, 1e-12);
}

TEST_CASE(inline_gripper_mapping) {
    const fs::path s = write("inline_gripper.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper:
  id: inline
  parallel_jaw:
    opening: 0.05
    finger: {length: 0.04, width: 0.01, thickness: 0.01}
    palm: {size: [0.06, 0.02, 0.02]}
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    const World w = load_scene(s);
    CHECK_EQ(w.gripper.id, std::string("inline"));
    CHECK_EQ(w.gripper.finger_length, 0.04);
    CHECK_EQ(w.gripper.mesh.triangles.size(), 36u);  // two fingers and a palm
    // Fingers' inner faces at x = +-0.025, 1 cm thick; palm from z = -0.02 to 0.
    const AlignedBox b = w.gripper.mesh.bounds();
    CHECK_MATRIX_NEAR(b.min, Vec3(-0.035, -0.01, -0.02), 1e-12);
    CHECK_MATRIX_NEAR(b.max, Vec3(0.035, 0.01, 0.04), 1e-12);
    // The same gripper from a file (data/grippers/small.yaml) is the same mesh.
    const World f = load_scene(scene_naming_gripper("small.yaml"));
    CHECK_EQ(f.gripper.id, std::string("small"));
    REQUIRE(f.gripper.mesh.vertices.size() == w.gripper.mesh.vertices.size());
    for (std::size_t i = 0; i < f.gripper.mesh.vertices.size(); ++i)
        CHECK_MATRIX_NEAR(f.gripper.mesh.vertices[i], w.gripper.mesh.vertices[i], 0.0);
    CHECK(f.gripper.mesh.triangles == w.gripper.mesh.triangles);
}

TEST_CASE(analysis_defaults_as_formats_md_lists_them) {
    const auto check_defaults = [](const World& w) {
        CHECK_EQ(w.settings.resolution, 0.0005);
        CHECK_EQ(w.settings.contact_tolerance, 0.0005);
        CHECK(!w.settings.locality_radius);  // global
        CHECK(w.settings.mode == Mode::near);
        CHECK(w.settings.contact_order == ContactOrder::center);
        CHECK(!w.settings.quality);
        CHECK_EQ(w.settings.min_overlap, 0.0);
    };
    check_defaults(load_scene(scene_naming_gripper("small.yaml")));  // no `analysis`
    const fs::path s = write("analysis_empty.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
analysis: {}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    check_defaults(load_scene(s));
    const fs::path g = write("analysis_global.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
analysis: {locality_radius: global, quality: false}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    check_defaults(load_scene(g));
}

TEST_CASE(analysis_keys_are_read) {
    const fs::path s = write("analysis_set.yaml", R"(format: visaccess/scene-1
name: custom
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
analysis:
  resolution: 0.001
  contact_tolerance: 0
  locality_radius: 0.2
  mode: far
  contact_order: top
  min_overlap: 0.25
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    const World w = load_scene(s);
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
    const fs::path s = write("samples_world.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - id: box
    model: $DATA/objects/box.yaml
    pose: {position: [0.1, 0.2, 0.05], orientation: {rpy: [1.5707963267948966, 0, 1.5707963267948966]}}
)");
    const World w = load_scene(s);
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
    const fs::path s = write("planes_boxes.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
planes:
  - id: table
    polygon: [[-0.3, -0.3, 0], [0.3, -0.3, 0], [0.3, 0.3, 0], [-0.3, 0.3, 0]]
obstacles:
  - box: {size: [0.05, 0.30, 0.40]}
    pose: {position: [0.16, 0, 0.20]}
)");
    const World w = load_scene(s);
    REQUIRE(w.planes.size() == 1u);
    CHECK_EQ(w.planes[0].triangles.size(), 2u);
    REQUIRE(w.obstacles.size() == 1u);
    CHECK_EQ(w.obstacles[0].triangles.size(), 12u);
    CHECK_MATRIX_NEAR(w.obstacles[0].bounds().min, Vec3(0.135, -0.15, 0.0), 1e-12);
    CHECK(!w.expect);
}

// Found in review: a target outside the workspace would be cut by the grid's depth range.
TEST_CASE(target_outside_the_workspace) {
    const fs::path s = write("target_outside.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box    # <- line 4
objects:
  - {id: box, model: $DATA/objects/box.yaml, pose: {position: [0, 0, 3]}}
)");
    expect_error(s, "target_outside.yaml", 4, 1, "does not lie inside the workspace");
}

static fs::path scene_with_polygon(const std::string& name, const std::string& polygon) {
    return write(name, "format: visaccess/scene-1\n"
                       "workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}\n"
                       "gripper: $DATA/grippers/small.yaml\n"
                       "target: box\n"
                       "objects:\n"
                       "  - {id: box, model: $DATA/objects/box.yaml}\n"
                       "planes:\n"
                       "  - polygon: " + polygon + "    # <- line 8\n");
}

TEST_CASE(self_intersecting_polygon) {
    expect_error(scene_with_polygon("bowtie.yaml", "[[-0.3, -0.3, 0], [0.3, 0.3, 0], [0.3, -0.3, 0], [-0.3, 0.1, 0]]"),
                 "bowtie.yaml", 8, 5, "intersects itself");
}

TEST_CASE(polygon_repeating_a_point) {
    expect_error(scene_with_polygon("repeat.yaml", "[[0, 0, 0], [0.1, 0, 0], [0.1, 0, 0], [0, 0.1, 0]]"), "repeat.yaml",
                 8, 5, "point 2 repeats point 1");
}

TEST_CASE(polygon_written_as_a_closed_ring_is_the_same_polygon) {
    const World w = load_scene(scene_with_polygon("ring.yaml", "[[0, 0, 0], [0.1, 0, 0], [0.1, 0.1, 0], [0, 0.1, 0], [0, 0, 0]]"));
    REQUIRE(w.planes.size() == 1u);
    CHECK_EQ(w.planes[0].triangles.size(), 2u);
}

TEST_CASE(huge_and_tiny_vectors_normalise) {
    const fs::path s = write("huge.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml, pose: {orientation: {xyzw: [0, 0, 1e200, 1e200]}}}
obstacles:
  - {box: {size: [0.01, 0.01, 1e-400]}, pose: {orientation: {xyzw: [1e-200, 0, 0, 0]}}}    # <- line 8
)");
    // 1e-400 underflows to zero: a size that is not above zero, not a non-finite number.
    expect_error(s, "huge.yaml", 8, 12, "above zero");
    const fs::path ok = write("huge_ok.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml, pose: {orientation: {xyzw: [0, 0, 1e200, 1e200]}}}
)");
    const World w = load_scene(ok);
    // 90 degrees about z, whatever the scale.
    CHECK_MATRIX_NEAR(w.objects[0].pose.linear() * Vec3::UnitX(), Vec3::UnitY(), 1e-12);
}

// ---------------------------------------------------------------------------------------
// Huge numbers, tags, YAML 1.2 spellings, long values, NUL bytes (issue 11, defects 5 and 9)

TEST_CASE(contact_point_beyond_the_coordinate_limit) {
    // 1e19 made the ray caster abort (Embree's ray.valid()) and GL answer "accessible".
    const fs::path o = write("huge_point/object.yaml", R"(format: visaccess/object-1
id: box
shape: {box: {size: [0.1, 0.1, 0.1]}}
accessibility:
  - name: "-x"
    direction: [-1, 0, 0]
    contact_curve: {points: [[1e19, 0, 0]], closing: [0, 0, 1]}    # <- line 7, column 31
)");
    const fs::path s = write("huge_point/scene.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: object.yaml}
)");
    expect_error(s, "huge_point/object.yaml", 7, 31,
                 "expected a coordinate of at most 10000 m (the limit on every coordinate and length) in magnitude, got 1e19");
}

TEST_CASE(workspace_beyond_the_coordinate_limit) {
    const fs::path s = write("huge_workspace.yaml", R"(format: visaccess/scene-1
workspace: {min: [-1e19, -0.3, -0.3], max: [0.3, 0.3, 0.3]}    # <- line 2, column 19
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "huge_workspace.yaml", 2, 19, "at most 10000 m");
}

TEST_CASE(resolution_beyond_the_length_limit) {
    const fs::path s = write("huge_resolution.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
analysis:
  resolution: 1e308    # <- line 4
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "huge_resolution.yaml", 4, 3, "expected a length of at most 10000 m (the limit on every coordinate and length), got 1e308");
}

TEST_CASE(gripper_opening_beyond_the_length_limit) {
    const fs::path s = write("huge_opening.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper:
  id: wide
  parallel_jaw:
    opening: 1e308    # <- line 6
    finger: {length: 0.04, width: 0.01, thickness: 0.01}
    palm: {size: [0.06, 0.02, 0.02]}
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "huge_opening.yaml", 6, 5, "expected a length of at most 10000 m");
}

TEST_CASE(the_coordinate_limit_itself_is_accepted) {
    // Exactly 1e4 m loads (an obstacle far outside the workspace takes no part); one
    // millimetre more does not. Directions and angles are not lengths: any finite scale.
    const std::string head = R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml, pose: {orientation: {rpy: [0, 0, 1e6]}}}
obstacles:
)";
    const World w = load_scene(write("limit_ok.yaml", head + "  - {box: {size: [0.1, 0.1, 0.1]}, pose: {position: [10000, -1e4, 0]}}\n"));
    CHECK_EQ(w.obstacles.size(), 1u);
    expect_error(write("limit_past.yaml", head + "  - {box: {size: [0.1, 0.1, 0.1]}, pose: {position: [10000.001, 0, 0]}}    # <- line 8\n"),
                 "limit_past.yaml", 8, 54, "got 10000.001");
}

TEST_CASE(str_tag_is_a_string_not_a_number) {
    const fs::path s = write("str_tag.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
analysis:
  contact_tolerance: !!str 0.001    # <- line 4
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "str_tag.yaml", 4, 3, "expected a number, got the string \"0.001\"");
}

TEST_CASE(unknown_tag_is_refused_and_own_type_tags_are_read) {
    const fs::path s = write("custom_tag.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
analysis:
  resolution: !metres 0.001    # <- line 4
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)");
    expect_error(s, "custom_tag.yaml", 4, 3, "expected a number, got a value tagged '!metres'");
    const World w = load_scene(write("own_tags.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
analysis: {resolution: !!float 0.001, contact_tolerance: !!int 0, mode: far, quality: !!bool false}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)"));
    CHECK_EQ(w.settings.resolution, 0.001);
    CHECK_EQ(w.settings.contact_tolerance, 0.0);
    expect_error(write("bool_tag_on_a_number.yaml", R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
analysis: {resolution: !!bool 0.001}    # <- line 3
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)"),
                 "bool_tag_on_a_number.yaml", 3, 12, "tagged 'tag:yaml.org,2002:bool'");
}

TEST_CASE(yaml_1_2_capitalised_booleans_are_booleans) {
    const std::string head = R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)";
    for (const auto& [text, value] : {std::pair{"True", true}, {"TRUE", true}, {"False", false}, {"FALSE", false}}) {
        const World w = load_scene(write(std::string("bool_") + text + ".yaml", head + "expect: {accessible: " + text + "}\n"));
        REQUIRE(w.expect.has_value());
        CHECK(w.expect->accessible == std::optional<bool>(value));
    }
    // YAML 1.1's yes/no/on/off are strings in 1.2's core schema, and so is tRUE.
    expect_error(write("bool_tRUE.yaml", head + "expect: {accessible: tRUE}    # <- line 7\n"), "bool_tRUE.yaml", 7, 10,
                 "expected true or false, got 'tRUE'");
}

TEST_CASE(a_long_bad_value_is_cut_in_the_message) {
    const std::string value(100000, '7');
    const fs::path s = write("long_value.yaml", "format: visaccess/scene-1\n"
                                                "workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}\n"
                                                "analysis:\n"
                                                "  mode: x" + value + "    # <- line 4\n"
                                                "gripper: $DATA/grippers/small.yaml\n"
                                                "target: box\n"
                                                "objects:\n"
                                                "  - {id: box, model: $DATA/objects/box.yaml}\n");
    expect_error(s, "long_value.yaml", 4, 3, "got 'x" + value.substr(0, 59) + "... (100001 characters)'");
    try {
        load_scene(s);
    } catch (const InputError& e) {
        CHECK(e.message().size() < 200);
    }
    // A long unknown key too (an explicit key: YAML caps implicit ones at 1024 characters).
    expect_error(write("long_key.yaml", "format: visaccess/scene-1\n? " + value + "    # <- line 2, column 3\n: 1\n"),
                 "long_key.yaml", 2, 3, "unknown key '" + value.substr(0, 60) + "... (100000 characters)'");
}

TEST_CASE(a_nul_byte_is_reported_as_such_where_it_stands) {
    const fs::path s = write("nul.yaml", std::string("format: visaccess/scene-1\n"
                                                     "workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}\n"
                                                     "gripper: $DATA/grip\0pers/small.yaml    # <- line 3, column 20\n",
                                                     static_cast<std::size_t>(129)) +
                                             "target: box\n");
    expect_error(s, "nul.yaml", 3, any_column, "a NUL byte: YAML text cannot contain one");
    // A "\0" escape is legal YAML, but a NUL in a name or a path would cut it short.
    expect_error(write("nul_escape.yaml", R"(format: visaccess/scene-1
name: "paper\0cereal"    # <- line 2
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: $DATA/grippers/small.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)"),
                 "nul_escape.yaml", 2, 1, "a string must not contain a NUL character, got \"paper\\x00cereal\"");
}

TEST_CASE(a_comma_where_a_document_starts_is_an_error_not_a_hang) {
    // Found by fuzz_gripper: yaml-cpp 0.7 never ends LoadAll on a file that is just ",".
    const std::string head = R"(format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: comma_gripper.yaml
target: box
objects:
  - {id: box, model: $DATA/objects/box.yaml}
)";
    write("comma_gripper.yaml", ",");
    expect_error(write("comma.yaml", head), "comma_gripper.yaml", 1, 1, "YAML: unexpected ',' where a document should start");
    write("comma_gripper.yaml", "--- ,");
    expect_error(write("comma.yaml", head), "comma_gripper.yaml", 1, 5, "YAML: unexpected ','");
    write("comma_gripper.yaml", "format: visaccess/gripper-1\n---\nformat: visaccess/gripper-1\n");
    expect_error(write("comma.yaml", head), "comma_gripper.yaml", 2, 1, "expected one YAML document, found a second one here");
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
