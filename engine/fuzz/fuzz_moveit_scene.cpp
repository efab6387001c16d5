// libFuzzer target: the MoveIt .scene reader (parse_moveit_scene) on the bytes as a file's
// text. Seeds: scenes/moveit/*.scene. Anything but an InputError is a finding.
#include <string>

#include "fuzz_common.hpp"
#include "visaccess/io/moveit_scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace visaccess;
    fuzz::expect_only_input_errors([&] {
        const MoveItScene scene = parse_moveit_scene(fuzz::bytes(data, size), "fuzz.scene");
        // What the loader does next: every shape's mesh is whole (indices checked).
        for (const MoveItObject& o : scene.objects)
            for (const MoveItShape& s : o.shapes)
                for (const auto& t : s.mesh.triangles)
                    for (const std::uint32_t i : t)
                        if (i >= s.mesh.vertices.size()) std::abort();
    });
    return 0;
}
