#include "visaccess/core/pose.hpp"

namespace visaccess {

Eigen::Quaterniond quaternion_from_xyzw(const Eigen::Vector4d& xyzw) {
    // Eigen's constructor takes (w, x, y, z).
    return Eigen::Quaterniond(xyzw[3], xyzw[0], xyzw[1], xyzw[2]).normalized();
}

Eigen::Quaterniond quaternion_from_rpy(double roll, double pitch, double yaw) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
                              Eigen::AngleAxisd(roll, Vec3::UnitX()));
}

Pose make_pose(const Vec3& position, const Eigen::Quaterniond& orientation) {
    Pose pose = Pose::Identity();
    pose.linear() = orientation.toRotationMatrix();
    pose.translation() = position;
    return pose;
}

}  // namespace visaccess
