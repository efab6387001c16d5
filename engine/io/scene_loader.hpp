#pragma once
#include <filesystem>

#include "visaccess/world/world.hpp"

namespace visaccess {

// Reads a visaccess/scene-1 file and everything it names (objects, gripper, meshes) into
// a World. Throws InputError ("FILE:LINE:COL: error: ...") for any bad input.
World load_scene(const std::filesystem::path& scene_file);

}  // namespace visaccess
