// libFuzzer target: the point-cloud reader (read_point_cloud). The extension is chosen from
// the content: "ply" first -> .ply, a PCD header keyword or comment first -> .pcd, else .xyz.
// Seeds: scenes/clouds (PLY, PCD, XYZ).
#include "fuzz_common.hpp"
#include "visaccess/io/point_cloud.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace visaccess;
    const std::string_view text = fuzz::bytes(data, size);
    const char* ext = ".xyz";
    if (text.substr(0, 3) == "ply") ext = ".ply";
    else if (text.substr(0, 1) == "#" || text.substr(0, 7) == "VERSION" || text.substr(0, 6) == "FIELDS") ext = ".pcd";
    const fuzz::fs::path cloud = fuzz::workspace().root() / (std::string("fuzz_cloud") + ext);
    fuzz::write_file(cloud, text);
    fuzz::expect_only_input_errors([&] { read_point_cloud(cloud, {"fuzz.yaml", 1, 1}); });
    return 0;
}
