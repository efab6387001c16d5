#pragma once
#include <optional>
#include <string>
#include <vector>

#include "visaccess/core/mesh.hpp"

namespace visaccess {

// Triangulates a simple planar polygon (convex or not) by ear clipping. Returns the
// reason instead when it has fewer than 3 points, no area, or points off its plane.
struct PolygonResult {
    TriangleMesh mesh;
    std::optional<std::string> error;
};
PolygonResult triangulate_polygon(const std::vector<Vec3>& points);

}  // namespace visaccess
