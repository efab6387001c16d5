#include "visaccess/world/polygon.hpp"

#include <cmath>

namespace visaccess {

static double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

static bool inside_triangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                            const Eigen::Vector2d& c) {
    return cross2(b - a, p - a) >= 0 && cross2(c - b, p - b) >= 0 && cross2(a - c, p - c) >= 0;
}

static bool segments_cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                           const Eigen::Vector2d& d) {
    const double d1 = cross2(b - a, c - a), d2 = cross2(b - a, d - a), d3 = cross2(d - c, a - c), d4 = cross2(d - c, b - c);
    if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
    // Touching or overlapping (collinear cases) counts too: a simple polygon's edges meet only at shared ends.
    const auto on = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r, double side) {
        return side == 0 && std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) &&
               std::min(p.y(), q.y()) <= r.y() && r.y() <= std::max(p.y(), q.y());
    };
    return on(a, b, c, d1) || on(a, b, d, d2) || on(c, d, a, d3) || on(c, d, b, d4);
}

PolygonResult triangulate_polygon(const std::vector<Vec3>& input) {
    PolygonResult out;
    // A ring written closed (last point = first) is the same polygon.
    std::vector<Vec3> points = input;
    if (points.size() > 3 && points.front() == points.back()) points.pop_back();
    const std::size_t n = points.size();
    if (n < 3) {
        out.error = "a polygon needs at least 3 points, got " + std::to_string(n);
        return out;
    }
    for (std::size_t i = 0; i < n; ++i)
        if (points[i] == points[(i + 1) % n]) {
            out.error = "point " + std::to_string((i + 1) % n) + " repeats point " + std::to_string(i);
            return out;
        }
    // Newell's normal, relative to the first point (no cancellation far from the origin):
    // robust for non-convex polygons; its length is twice the area.
    Vec3 normal = Vec3::Zero();
    for (std::size_t i = 1; i + 1 < n; ++i) normal += (points[i] - points[0]).cross(points[i + 1] - points[0]);
    double extent = 0.0;
    for (const auto& p : points) extent = std::max(extent, (p - points[0]).norm());
    if (normal.norm() <= 1e-12 * std::max(extent * extent, 1e-12)) {
        out.error = "the polygon is degenerate (its points are collinear or it has no area)";
        return out;
    }
    normal.normalize();
    for (std::size_t i = 0; i < n; ++i) {
        const double off = std::abs((points[i] - points[0]).dot(normal));
        if (off > 1e-6 + 1e-9 * extent) {
            out.error = "the polygon is not planar: point " + std::to_string(i) + " lies " + std::to_string(off) +
                        " m off the plane of the others";
            return out;
        }
    }
    // 2D coordinates in the plane, counter-clockwise about the normal.
    const Vec3 a = (std::abs(normal.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(normal).normalized();
    const Vec3 b = normal.cross(a);
    std::vector<Eigen::Vector2d> q;
    for (const auto& p : points) q.emplace_back((p - points[0]).dot(a), (p - points[0]).dot(b));
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
            if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // neighbours share an end
            if (segments_cross(q[i], q[(i + 1) % n], q[j], q[(j + 1) % n])) {
                out.error = "the polygon intersects itself (edges " + std::to_string(i) + " and " + std::to_string(j) + ")";
                return out;
            }
        }
    out.mesh.vertices = points;
    std::vector<std::uint32_t> ring(n);
    for (std::size_t i = 0; i < n; ++i) ring[i] = static_cast<std::uint32_t>(i);
    while (ring.size() > 3) {
        bool clipped = false;
        for (std::size_t k = 0; k < ring.size() && !clipped; ++k) {
            const std::uint32_t i0 = ring[(k + ring.size() - 1) % ring.size()], i1 = ring[k], i2 = ring[(k + 1) % ring.size()];
            if (cross2(q[i1] - q[i0], q[i2] - q[i1]) <= 0) continue;  // reflex or flat corner
            bool ear = true;
            for (std::uint32_t j : ring)
                if (j != i0 && j != i1 && j != i2 && inside_triangle(q[j], q[i0], q[i1], q[i2])) ear = false;
            if (!ear) continue;
            out.mesh.triangles.push_back({i0, i1, i2});
            ring.erase(ring.begin() + static_cast<long>(k));
            clipped = true;
        }
        if (!clipped) {
            out.error = "the polygon intersects itself";
            return out;
        }
    }
    out.mesh.triangles.push_back({ring[0], ring[1], ring[2]});
    return out;
}

}  // namespace visaccess
