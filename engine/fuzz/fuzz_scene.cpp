// libFuzzer target: the scene loader (load_scene) on a scene file, with every file it names
// resolved in the fuzz workspace (fuzz_common.hpp). Seeds: scenes/*.yaml, engine/tests/data/scenes.
#include "fuzz_common.hpp"
#include "visaccess/io/scene_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace visaccess;
    const fuzz::fs::path scene = fuzz::workspace().scenes() / "fuzz_scene.yaml";
    fuzz::write_file(scene, fuzz::bytes(data, size));
    fuzz::expect_only_input_errors([&] { load_scene(scene); });
    return 0;
}
