#pragma once
// Internal to the URDF gripper reader (not installed): a gripper's geometries as one mesh in
// the root link's frame. URDF primitives become closed meshes no smaller than the shape;
// mesh files are found by their URI (package://, file://, a path) and read, each once, as
// closed meshes; the triangles of all of them stay within mesh_limits().
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <urdf_model/link.h>

#include "visaccess/core/error.hpp"
#include "visaccess/core/mesh.hpp"
#include "visaccess/core/pose.hpp"

namespace visaccess::detail {

class GripperBuilder {
public:
    GripperBuilder(const std::filesystem::path& urdf_path, std::vector<std::pair<std::string, std::filesystem::path>> packages);

    // One geometry of link `link`, placed in the root frame by `link_pose`.
    void add(const urdf::Geometry& g, const Pose& placed, const SourceLocation& where, const std::string& link);

    TriangleMesh& mesh() { return gripper_; }
    std::size_t parts() const { return parts_; }

private:
    // The file a mesh's filename names: package://NAME/PATH through the gripper's `packages`,
    // then ROS_PACKAGE_PATH; file:///PATH; any other name relative to the URDF's folder.
    std::filesystem::path resolve(const std::string& uri, const SourceLocation& where, const std::string& of) const;
    TriangleMesh mesh_part(const urdf::Mesh& m, const SourceLocation& where, const std::string& of);

    std::filesystem::path urdf_path_;
    std::vector<std::pair<std::string, std::filesystem::path>> packages_;
    std::uint64_t budget_;
    std::map<std::string, TriangleMesh> meshes_;
    TriangleMesh gripper_;
    std::size_t parts_ = 0;
};

}  // namespace visaccess::detail
