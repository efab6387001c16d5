#pragma once
// A grid triangle (conservative_rule.hpp's GridTriangle: x, y in pixels, depth in metres)
// at one pixel centre, with margins, for the CPU proofs (query_proof.hpp): the plain pixel
// rule samples only there, and what a rasterizer or a ray caster may round is left as room.
#include <algorithm>
#include <cmath>

#include "visaccess/oracle/conservative_rule.hpp"

namespace visaccess::centre {

// How far (x, y) lies outside the triangle, in pixels (<= 0 inside): the largest distance
// past one of its edges' lines, which the true distance is no less than; for an edge-on
// triangle, the distance to its nearest edge.
inline double outside(const conservative::GridTriangle& t, double x, double y) {
    if (t.edge_on()) {
        double d = INFINITY;
        for (int k = 0; k < 3; ++k) {
            const int l = (k + 1) % 3;
            const double ex = t.x[l] - t.x[k], ey = t.y[l] - t.y[k], len2 = ex * ex + ey * ey;
            const double s = len2 > 0 ? std::clamp(((x - t.x[k]) * ex + (y - t.y[k]) * ey) / len2, 0.0, 1.0) : 0.0;
            d = std::min(d, std::hypot(x - (t.x[k] + s * ex), y - (t.y[k] + s * ey)));
        }
        return d;
    }
    const double area2 = (t.x[1] - t.x[0]) * (t.y[2] - t.y[0]) - (t.y[1] - t.y[0]) * (t.x[2] - t.x[0]);
    const double side = area2 > 0 ? 1.0 : -1.0;  // the interior lies left of each edge when counter-clockwise
    double out = -INFINITY;
    for (int k = 0; k < 3; ++k) {
        const int l = (k + 1) % 3;
        const double ex = t.x[l] - t.x[k], ey = t.y[l] - t.y[k];
        out = std::max(out, -side * (ex * (y - t.y[k]) - ey * (x - t.x[k])) / std::sqrt(ex * ex + ey * ey));
    }
    return out;
}

// A triangle's edges as lines with unit normals pointing inside, for testing it at many
// pixel centres: a point's distance inside each is a multiply-add (an edge-on triangle has
// no inside).
struct Edges {
    double nx[3] = {}, ny[3] = {}, c[3] = {};
    bool inside_exists = false;
    explicit Edges(const conservative::GridTriangle& t) {
        if (t.edge_on()) return;
        inside_exists = true;
        const double area2 = (t.x[1] - t.x[0]) * (t.y[2] - t.y[0]) - (t.y[1] - t.y[0]) * (t.x[2] - t.x[0]);
        const double side = area2 > 0 ? 1.0 : -1.0;  // the interior lies left of each edge when counter-clockwise
        for (int k = 0; k < 3; ++k) {
            const int l = (k + 1) % 3;
            const double ex = t.x[l] - t.x[k], ey = t.y[l] - t.y[k], s = side / std::sqrt(ex * ex + ey * ey);
            nx[k] = -ey * s, ny[k] = ex * s, c[k] = (ey * t.x[k] - ex * t.y[k]) * s;
        }
    }
    // Whether (x, y) lies inside with `margin` pixels to spare from each edge.
    bool covers(double x, double y, double margin) const {
        return inside_exists && nx[0] * x + ny[0] * y + c[0] >= margin && nx[1] * x + ny[1] * y + c[1] >= margin &&
               nx[2] * x + ny[2] * y + c[2] >= margin;
    }
};

// Whether the triangle covers (x, y) with `margin` pixels to spare from each edge (never
// an edge-on one).
inline bool covers(const conservative::GridTriangle& t, double x, double y, double margin) {
    return Edges(t).covers(x, y, margin);
}

// The triangle's depth at (x, y) as a bound over every point within `reach` pixels of it:
// its plane there, less (nearest) or plus its change over `reach`, clamped to its vertices'
// depths; an edge-on triangle's nearest or farthest vertex.
inline double depth_bound(const conservative::GridTriangle& t, double x, double y, double reach, bool nearest) {
    const double zmin = std::min({t.z[0], t.z[1], t.z[2]}), zmax = std::max({t.z[0], t.z[1], t.z[2]});
    if (t.edge_on()) return nearest ? zmin : zmax;
    const auto [gx, gy] = conservative::depth_gradient(t);
    const double z = t.z[0] + gx * (x - t.x[0]) + gy * (y - t.y[0]), room = (std::abs(gx) + std::abs(gy)) * reach;
    return std::clamp(nearest ? z - room : z + room, zmin, zmax);
}

}  // namespace visaccess::centre
