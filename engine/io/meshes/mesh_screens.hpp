#pragma once
// Internal to load_mesh_file (not installed): one screen per mesh format that assimp 5.2
// does not read safely, run on the file as it is before assimp opens it. A screen returns
// when assimp can read the file and throws InputError at the offending line (or, in a
// binary body, the element's header line) when it cannot; load_mesh_file
// (io/mesh_file.cpp) picks one by the file's name (a PLY also by its first bytes).
#include <cstdint>
#include <filesystem>
#include <string>

#include "visaccess/io/mesh_file.hpp"

namespace visaccess::detail {

void screen_ply_mesh(const std::filesystem::path& path, std::uint64_t size, const MeshLimits& limits);  // ply_screen.cpp
void screen_stl_mesh(const std::filesystem::path& path, std::uint64_t size, const MeshLimits& limits);  // stl_screen.cpp
void screen_obj_mesh(const std::filesystem::path& path, const MeshLimits& limits);                      // obj_screen.cpp

// "the limit is N triangles (raise it with ...)": the end of every message about too many
// triangles, the screens' and load_mesh_file's (mesh_file.cpp).
std::string triangle_limit_text(std::uint64_t limit);

}  // namespace visaccess::detail
