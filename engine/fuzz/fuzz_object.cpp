// libFuzzer target: the object loader, through a fixed scene whose only object is the fuzzed
// object file (objects/fuzz_object.yaml, beside the bundled objects and their meshes).
// Seeds: scenes/objects, engine/tests/data/objects.
#include "fuzz_common.hpp"
#include "visaccess/io/scene_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace visaccess;
    const fuzz::fs::path dir = fuzz::workspace().scenes();
    static const fuzz::fs::path scene = [&] {
        const fuzz::fs::path s = dir / "fuzz_object_scene.yaml";
        fuzz::write_file(s, "format: visaccess/scene-1\n"
                            "workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}\n"
                            "gripper: grippers/small_parallel.yaml\n"
                            "target: it\n"
                            "objects:\n"
                            "  - id: it\n"
                            "    model: objects/fuzz_object.yaml\n");
        return s;
    }();
    fuzz::write_file(dir / "objects" / "fuzz_object.yaml", fuzz::bytes(data, size));
    fuzz::expect_only_input_errors([&] { load_scene(scene); });
    return 0;
}
