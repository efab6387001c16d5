#pragma once
// Internal (not installed): one reader per cloud format, each given the whole file's bytes
// and its name for messages; read_point_cloud (io/point_cloud.cpp) picks one by extension.
#include <string>
#include <string_view>

#include "visaccess/io/point_cloud.hpp"

namespace visaccess::detail {

PointCloud read_ply(const std::string& name, std::string_view bytes);  // ply_reader.cpp
PointCloud read_pcd(const std::string& name, std::string_view bytes);  // pcd_reader.cpp
PointCloud read_xyz(const std::string& name, std::string_view bytes);  // xyz_reader.cpp

}  // namespace visaccess::detail
