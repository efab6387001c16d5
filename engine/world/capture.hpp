#pragma once
// The captured-scene pipeline of paper III (formats.md, `capture`): planes found by RANSAC
// one after the other, largest first, refined by least squares, bounded by the convex hull
// of their inliers; then the points of recognised objects removed; the rest are obstacles
// for the octree. Deterministic, bit for bit: a fixed seed and our own generator (not
// std::uniform_int_distribution, whose output the standard leaves to the library).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "visaccess/core/mesh.hpp"

namespace visaccess {

struct PlaneExtractionSettings {
    int max = 0;                     // at most this many planes
    double distance = 0.0;           // inlier distance, metres
    std::size_t min_points = 0;      // a plane is kept when it has at least this many inliers
    std::uint64_t seed = 0x5eed'0f'9a9e'11ULL;  // documented in the README; the same for every scene
    int iterations = 0;              // RANSAC hypotheses per plane; 0: the documented default
    Vec3 sensor = Vec3::Zero();      // the sensor's origin (world): each normal points to its side
};

struct ExtractedPlane {
    Vec3 normal;                     // unit, toward the sensor's side (formats.md); for a plane
                                     // through the sensor: z non-negative, or y where z is 0 (then x)
    double offset = 0.0;             // the plane n.x = offset
    std::size_t inliers = 0;
    std::vector<Vec3> polygon;       // convex hull of the inliers projected on the plane, counter-clockwise about normal
};

// Extracts planes from `points` (world frame) and removes their inliers from it, keeping
// the order of the rest. Per plane: RANSAC hypotheses through 3 distinct points drawn by
// splitmix64 (seeded from `seed` and the plane's index), each scored by its inliers among
// at most 8192 points drawn likewise (every point of a smaller cloud); the first of equal
// scores wins. `iterations` 0 is adaptive: after each better hypothesis, the least N with
// (1 - w^3)^N <= 0.001 (99.9 % that one hypothesis was all inliers; w its sampled inlier
// share), clamped to [50, 1000]. The best is refined by least squares (PCA of its inliers
// over all points); the refined plane's inliers, counted exactly over all points, are the
// plane's. Its polygon is their convex hull on the plane (snapped to extent / 2^30 for exact
// orientation tests; vertices within 0.1 um of their neighbours' line dropped).
std::vector<ExtractedPlane> extract_planes(std::vector<Vec3>& points, const PlaneExtractionSettings& settings);

// Removes every point inside any of the closed meshes (world frame) or within `margin` of
// its surface (exact point-triangle distance); returns how many were removed. Inside is the
// parity of a ray's crossings, along fixed directions off every axis and coordinate plane,
// the first ray that passes clear of edges and vertices deciding. The rest keep their order.
std::size_t remove_object_points(std::vector<Vec3>& points, const std::vector<const TriangleMesh*>& objects_world,
                                 double margin);

}  // namespace visaccess
