#pragma once
// A simulated range sensor: a pinhole camera that ray-casts exact geometry with Embree and
// returns the first hit of every pixel's ray as a point in the sensor frame, as a depth
// camera would (occluded surfaces have no points). Sensor frame: the optical frame of ROS
// REP-103 (z forward along the optical axis, x right, y down in the image).
#include <cstdint>
#include <vector>

#include "visaccess/core/mesh.hpp"

namespace visaccess {

struct RangeCamera {
    Pose pose = Pose::Identity();  // sensor (optical) frame in the world
    int width = 320;               // pixels
    int height = 240;
    double fov_deg = 60.0;         // horizontal field of view, degrees, in (0, 180)
    double noise = 0.0;            // depth noise sigma, metres, along each pixel's ray (Gaussian)
    std::uint64_t seed = 1;        // of the noise; the same seed gives the same cloud, bit for bit
    double max_range = 10.0;       // metres; hits beyond are dropped, as a sensor's range limit
};

// The camera's pose looking from `eye` at `target` with world z up in the image
// (a view straight up or down takes world y as up). Throws std::invalid_argument when eye == target.
Pose look_at(const Vec3& eye, const Vec3& target);

// Points (sensor frame) of every pixel whose ray hits one of `meshes_world`, row by row,
// top row first. Two-sided: both faces of every triangle are seen. Deterministic whatever
// the thread count. Throws OracleFailure when Embree fails.
std::vector<Vec3> simulate_range_capture(const std::vector<const TriangleMesh*>& meshes_world, const RangeCamera& camera);

}  // namespace visaccess
