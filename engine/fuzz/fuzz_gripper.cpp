// libFuzzer target: the gripper loader, through a fixed scene (the box of the loading tests)
// whose gripper is the fuzzed file (grippers/fuzz_gripper.yaml, beside the bundled grippers).
// Seeds: scenes/grippers, engine/tests/data/grippers.
#include "fuzz_common.hpp"
#include "visaccess/io/scene_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace visaccess;
    const fuzz::fs::path dir = fuzz::workspace().scenes();
    static const fuzz::fs::path scene = [&] {
        const fuzz::fs::path s = dir / "fuzz_gripper_scene.yaml";
        fuzz::write_file(s, "format: visaccess/scene-1\n"
                            "workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}\n"
                            "gripper: grippers/fuzz_gripper.yaml\n"
                            "target: box\n"
                            "objects:\n"
                            "  - id: box\n"
                            "    model: objects/box.yaml\n");
        return s;
    }();
    fuzz::write_file(dir / "grippers" / "fuzz_gripper.yaml", fuzz::bytes(data, size));
    fuzz::expect_only_input_errors([&] { load_scene(scene); });
    return 0;
}
