#pragma once
#include <cstdint>
#include <filesystem>

#include "visaccess/core/mesh.hpp"
#include "visaccess/io/yaml_doc.hpp"

namespace visaccess {

// What one mesh file may cost: its size on disk and its triangles (n-gons count n - 2).
// The defaults, 256 MiB and 10 million triangles, are far above any scanned object or
// room; they stop a sparse 4 GB file or a billion-face header before it is read.
struct MeshLimits {
    std::uint64_t max_bytes = 256ull << 20;
    std::uint64_t max_triangles = 10'000'000;
};

// The defaults, or the environment variables VISACCESS_MAX_MESH_BYTES and
// VISACCESS_MAX_TRIANGLES (whole numbers above zero) where set. A malformed value is a
// UsageError (exit 2) naming the variable.
MeshLimits mesh_limits();
// A limit raised by the environment variable `variable` (a whole number above zero), or
// `fallback` where it is not set; a malformed value is a UsageError (exit 2).
std::uint64_t limit_from_environment(const char* variable, std::uint64_t fallback);

// Reads any mesh format assimp reads (OBJ, STL, PLY, ...), node transforms applied,
// vertices welded by position. Errors are reported at `named_at` (the key naming the file),
// or, for a malformed PLY file, at the offending line of that file (a binary body: at its
// element's header line, with the byte offset in the message). Refused: a file or triangle
// count beyond mesh_limits(), a face of fewer than 3 vertices, a vertex index out of range,
// a non-finite vertex or one beyond max_coordinate.
//
// PLY files are checked here before assimp sees them (assimp 5.2 loops forever on a header
// without end_header and crashes on truncated bodies and empty faces): the header must end
// within its first 64 KiB, declare vertex x, y and z and face lists of vertex_indices, and
// the body must hold exactly the rows declared, every face of at least 3 indices below the
// vertex count.
TriangleMesh load_mesh_file(const std::filesystem::path& path, const Field& named_at);

// As load_mesh_file, and the mesh must be closed and outward-wound.
TriangleMesh load_closed_mesh_file(const std::filesystem::path& path, const Field& named_at);

}  // namespace visaccess
