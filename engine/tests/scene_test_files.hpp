#pragma once
// For the scene-loading tests (test_loading.cpp, test_loading_good_input.cpp): scenes
// written into a scratch folder, as the keys they change in the one scene every case
// starts from (Scene), with `$DATA` in their text standing for engine/tests/data/.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "scratch_dir.hpp"

namespace visaccess::test::scenes {

inline std::filesystem::path data_dir() {
    // ctest sets VISACCESS_TEST_DATA; run by hand, the data lies beside this source file.
    if (const char* d = std::getenv("VISACCESS_TEST_DATA")) return d;
    return std::filesystem::path(__FILE__).parent_path() / "data";
}

inline std::filesystem::path data(const std::string& relative) { return data_dir() / relative; }

// A folder of its own for this run's files, removed at exit.
inline const std::filesystem::path& scratch() {
    static const visaccess::test::ScratchDir s("scene_tests");
    return s.dir;
}

// Writes `text` (with $DATA replaced by the data folder) to `relative` in the scratch folder.
inline std::filesystem::path write(const std::filesystem::path& relative, std::string text) {
    const std::string dir = data_dir().string();
    for (std::size_t at = text.find("$DATA"); at != std::string::npos; at = text.find("$DATA", at + dir.size()))
        text.replace(at, 5, dir);
    const std::filesystem::path path = scratch() / relative;
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path) << text;
    return path;
}

// The scene every case starts from, key by key; a case replaces the keys it is about. Its
// lines: `format` 1, `workspace` 2, then `analysis` (none unless given), `gripper`,
// `target`, `objects` with one line per entry, and `rest` (planes, obstacles, expect).
// Without `analysis`: gripper on line 3, target 4, objects 5, the entry 6, rest from 7.
struct Scene {
    std::string format = "format: visaccess/scene-1\n";
    std::string workspace = "workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}\n";
    std::string analysis = {};
    std::string gripper = "gripper: $DATA/grippers/small.yaml\n";
    std::string target = "target: box\n";
    std::string objects = "objects:\n  - {id: box, model: $DATA/objects/box.yaml}\n";
    std::string rest = {};
    std::string text() const { return format + workspace + analysis + gripper + target + objects + rest; }
};

// The scene written as NAME/scene.yaml in the scratch folder.
inline std::filesystem::path write_scene(const std::string& name, const Scene& scene) {
    return write(std::filesystem::path(name) / "scene.yaml", scene.text());
}

}  // namespace visaccess::test::scenes
