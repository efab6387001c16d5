// libFuzzer target: the mesh reader (load_mesh_file), on the formats the project uses. The
// extension is chosen from the content, as a user's file would be named: "ply" first -> .ply,
// "solid" first or a NUL in the first 84 bytes (binary) -> .stl, anything else -> .obj.
// Seeds: scenes/meshes, engine/tests/data/objects (OBJ, STL), engine/tests/reliability/data (PLY).
#include <yaml-cpp/yaml.h>

#include "fuzz_common.hpp"
#include "visaccess/io/mesh_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace visaccess;
    const std::string_view text = fuzz::bytes(data, size);
    const char* ext = ".obj";
    if (text.substr(0, 3) == "ply") ext = ".ply";
    else if (text.substr(0, 5) == "solid" || text.substr(0, 84).find('\0') != std::string_view::npos) ext = ".stl";
    const fuzz::fs::path mesh = fuzz::workspace().root() / (std::string("fuzz_mesh") + ext);
    fuzz::write_file(mesh, text);
    const Field named_at{YAML::Node(), {"fuzz.yaml", 1, 1}};
    fuzz::expect_only_input_errors([&] { load_mesh_file(mesh, named_at); });
    return 0;
}
