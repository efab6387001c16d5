#pragma once
#include <filesystem>

#include "core/mesh.hpp"
#include "io/yaml_doc.hpp"

namespace visaccess {

// Reads any mesh format assimp reads (OBJ, STL, PLY, ...), node transforms applied,
// vertices welded by position. Errors are reported at `named_at` (the key naming the file).
TriangleMesh load_mesh_file(const std::filesystem::path& path, const Field& named_at);

// As load_mesh_file, and the mesh must be closed and outward-wound.
TriangleMesh load_closed_mesh_file(const std::filesystem::path& path, const Field& named_at);

}  // namespace visaccess
