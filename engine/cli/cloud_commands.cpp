#include "cli/cloud_commands.hpp"

#include <cstdio>
#include <filesystem>
#include <optional>

#include "visaccess/core/error.hpp"
#include "visaccess/io/point_cloud.hpp"

namespace visaccess {

const char* const convert_cloud_description = R"(Reads the point cloud IN (PLY, PCD or XYZ, by extension, as a scene's `points` reads it:
x y z only, an organised PCD's NaN points dropped) and writes its points to OUT, whose
extension picks the format:
  .pcd  FIELDS x y z (F 4 when every coordinate is a float, else F 8), the input PCD's
        VIEWPOINT, DATA as --data says (default binary; binary_compressed is PCL's LZF)
  .ply  binary little-endian PLY, float x y z
  .xyz  "x y z" a line, exact decimals)";

void add_convert_cloud_options(CLI::App& c, ConvertCloudArguments& a) {
    c.footer(convert_cloud_description);
    c.add_option("IN", a.in, "the cloud to read (.ply, .pcd, .xyz)")->required();
    c.add_option("OUT", a.out, "the cloud to write (.pcd, .ply, .xyz)")->required();
    c.add_option("--data", a.data, "a .pcd OUT's DATA (default binary)")->type_name("ascii|binary|binary_compressed");
}

namespace {

std::string lowercase_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext)
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return ext;
}

PcdEncoding parse_encoding(const std::string& text) {
    if (text == "ascii") return PcdEncoding::ascii;
    if (text == "binary") return PcdEncoding::binary;
    if (text == "binary_compressed") return PcdEncoding::binary_compressed;
    throw UsageError("--data must be ascii, binary or binary_compressed, got '" + text + "'");
}

const char* encoding_name(PcdEncoding e) {
    switch (e) {
        case PcdEncoding::ascii: return "ascii";
        case PcdEncoding::binary: return "binary";
        case PcdEncoding::binary_compressed: return "binary_compressed";
    }
    return "?";
}

}  // namespace

int cmd_convert_cloud(const ConvertCloudArguments& a) {
    const std::string& in = a.in;
    const std::string& out = a.out;
    const std::optional<std::string>& data = a.data;
    const std::string ext = lowercase_extension(out);
    if (ext != ".pcd" && ext != ".ply" && ext != ".xyz")
        throw UsageError("convert-cloud writes .pcd, .ply or .xyz, not '" + out + "'");
    if (data && ext != ".pcd") throw UsageError("--data is for a .pcd OUT, not '" + out + "'");
    const PcdEncoding encoding = data ? parse_encoding(*data) : PcdEncoding::binary;

    // A file named on the command line: its errors point at it (line 1 when it cannot be read).
    const PointCloud cloud = read_point_cloud(in, SourceLocation{in, 1, 1});
    std::string format;
    if (ext == ".pcd") {
        write_pcd_points(out, cloud, encoding);
        format = std::string("PCD ") + encoding_name(encoding);
    } else if (ext == ".ply") {
        write_ply_points(out, cloud.points);
        format = "binary PLY";
    } else {
        write_xyz_points(out, cloud.points);
        format = "XYZ";
    }
    std::printf("%s: %zu points; wrote %s (%s)\n", in.c_str(), cloud.points.size(), out.c_str(), format.c_str());
    return 0;
}

}  // namespace visaccess
