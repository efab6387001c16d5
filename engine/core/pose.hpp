#pragma once
// Pose conventions of formats.md: ROS quaternion order (x, y, z, w), and fixed-axis
// roll-pitch-yaw as URDF, R = Rz(yaw) * Ry(pitch) * Rx(roll).
#include <Eigen/Geometry>

#include "visaccess/core/mesh.hpp"

namespace visaccess {

Eigen::Quaterniond quaternion_from_xyzw(const Eigen::Vector4d& xyzw);  // normalised
Eigen::Quaterniond quaternion_from_rpy(double roll, double pitch, double yaw);
Pose make_pose(const Vec3& position, const Eigen::Quaterniond& orientation);

}  // namespace visaccess
