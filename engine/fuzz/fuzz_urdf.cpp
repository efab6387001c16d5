// libFuzzer target: the URDF gripper reader (io/urdf_gripper.cpp: TinyXML, urdfdom, the
// joints, the meshes), through a fixed scene (the box of the loading tests) whose gripper
// names the fuzzed file as its URDF (scenes/urdf/fuzz.urdf). The gripper's root is the
// input's first <link name="...">, so that mutations reach past the root check.
// Seeds: engine/fuzz/seeds/urdf (the unit tests' URDF, the shipped Panda's, the reliability
// cases').
#include <cctype>
#include <string>

#include "fuzz_common.hpp"
#include "visaccess/io/scene_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace visaccess;
    const fuzz::fs::path dir = fuzz::workspace().scenes();
    static const fuzz::fs::path scene = [&] {
        fuzz::fs::create_directories(dir / "urdf");
        const fuzz::fs::path s = dir / "fuzz_urdf_scene.yaml";
        fuzz::write_file(s, "format: visaccess/scene-1\n"
                            "workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}\n"
                            "gripper: urdf/fuzz_gripper.yaml\n"
                            "target: box\n"
                            "objects:\n"
                            "  - id: box\n"
                            "    model: objects/box.yaml\n");
        return s;
    }();
    const std::string_view text = fuzz::bytes(data, size);
    std::string root = "palm";
    const std::string_view marker = "<link name=\"";
    if (const std::size_t at = text.find(marker); at != std::string_view::npos) {
        const std::size_t end = text.find('"', at + marker.size());
        if (end != std::string_view::npos && end - at - marker.size() < 64) {
            root.clear();
            for (const char c : text.substr(at + marker.size(), end - at - marker.size()))
                root += (std::isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '_';
        }
    }
    const fuzz::fs::path source = VISACCESS_SOURCE_DIR;
    fuzz::write_file(dir / "urdf" / "fuzz_gripper.yaml",
                     "format: visaccess/gripper-1\n"
                     "id: fuzz\n"
                     "urdf:\n"
                     "  file: fuzz.urdf\n"
                     "  packages: {test_meshes: ../objects, pkg: ../objects, moveit_resources_panda_description: " +
                         (source / "scenes/robots/panda_description").string() + "}\n"
                     "  root: \"" + root + "\"\n"
                     "  frame: {origin: [0, 0, 0], approach: [0, 0, 1], closing: [1, 0, 0]}\n"
                     "  finger_length: 0.04\n");
    fuzz::write_file(dir / "urdf" / "fuzz.urdf", text);
    fuzz::expect_only_input_errors([&] { load_scene(scene); });
    return 0;
}
