#pragma once
// Point-cloud files: PLY (ascii, binary little/big endian), PCD (ascii, binary and
// binary_compressed, as PCL writes them) and XYZ text, read strictly (a bad or truncated file
// is an InputError naming the file and the line, or the byte offset in a binary body), and
// writers: a binary PLY for clouds and octree cells, PCD in any of its encodings, XYZ.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "visaccess/core/error.hpp"
#include "visaccess/core/mesh.hpp"

namespace visaccess {

struct PointCloud {
    std::vector<Vec3> points;       // as stored in the file (the sensor frame, for a capture)
    std::optional<Pose> viewpoint;  // a PCD's VIEWPOINT: metadata, as in PCL; it does not move the points
};

// The format is chosen by the file's extension (.ply, .pcd, .xyz; case-insensitive). An
// unreadable file or unknown extension is an InputError at `named_at` (the key that named
// it); an error inside the file is an InputError at that file's line (column 1 or the
// offending token's), or, in a binary body, "byte offset N" in the message with line 0.
// Non-finite coordinates are errors, except in an organised PCD (HEIGHT > 1), where such a
// point is a pixel without a return and is skipped, as PCL's removeNaNFromPointCloud does.
// Points of other properties (normals, colours) are ignored.
PointCloud read_point_cloud(const std::filesystem::path& file, const SourceLocation& named_at);

// Extra per-vertex properties for write_ply_points: each empty, or one entry per point.
struct PlyVertexProperties {
    std::vector<float> size;                          // written as `property float size`
    std::vector<std::array<std::uint8_t, 3>> colour;  // `property uchar red/green/blue`
    std::vector<std::uint8_t> level;                  // `property uchar level`
};

// A binary little-endian PLY of vertices only (float x y z, then the extras given), written
// atomically (a temporary file in the same folder, then renamed). Throws std::runtime_error
// on an I/O failure.
void write_ply_points(const std::filesystem::path& file, const std::vector<Vec3>& points,
                      const PlyVertexProperties& extras = {});

// PCL's three DATA encodings of a PCD body.
enum class PcdEncoding { ascii, binary, binary_compressed };

// A PCD as PCL writes one: FIELDS x y z, WIDTH N HEIGHT 1, the cloud's VIEWPOINT (identity
// when it has none), the points in `encoding` (binary_compressed: LZF of the x, y and z
// columns). x y z are F 4 when every coordinate is exactly a float (a cloud read from a
// float file), else F 8: reading the file gives back the same points. Written atomically;
// throws std::invalid_argument for a non-finite point, std::runtime_error on an I/O failure.
void write_pcd_points(const std::filesystem::path& file, const PointCloud& cloud, PcdEncoding encoding);

// XYZ text, "x y z" a line, each the shortest decimal that reads back the same double;
// written atomically, with write_pcd_points' errors.
void write_xyz_points(const std::filesystem::path& file, const std::vector<Vec3>& points);

}  // namespace visaccess
