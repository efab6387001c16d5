#pragma once
// The conservative pixel rule (analysis.conservative), in one place for both oracles: the
// C++ below is what the ray caster evaluates, conservative_rule_glsl the same functions for
// the GL oracle's shaders. Read them side by side when changing either.
//
// Triangles are in grid coordinates (View::to_grid: x, y in pixels, pixel (i, j) the square
// [i, i+1] x [j, j+1]) with a depth per vertex. A triangle counts at every pixel whose
// closed square (grown by kSquareGrowth) it overlaps (separating axes: x, y and the three edge normals), not only
// where it covers the centre. There it contributes a bound of its depth over the square:
// the triangle's plane at the square's centre minus (environment: nearest) or plus (body:
// farthest) half the plane's depth change across the square (0.5 (|dz/dx| + |dz/dy|)),
// clamped to the triangle's own vertex depths. A triangle seen edge-on (|cross| at most
// 1e-6 of its squared edges) takes its nearest or farthest vertex depth. Each bound holds
// for every point of the triangle over the square, so environment and back faces that meet
// anywhere in the square are compared at depths no less far apart than they really are.
//
// A pixel's environment depth is the least bound of the environment's triangles there (an
// edge-on one included: a table seen edge-on blocks). A back-face triangle (clockwise in the
// grid, not edge-on) at a pixel is one sample, occluded when its far bound exceeds that
// depth by more than the tolerance. Edge-on back faces are left out: along a closed body's
// silhouette the depth they reach is reached by the back face they share an edge with.
#include <algorithm>
#include <cmath>

#include "visaccess/core/mesh.hpp"
#include "visaccess/oracle/view.hpp"

namespace visaccess::conservative {

struct GridTriangle {
    double x[3], y[3], z[3];
    // Edge-on: twice the area at most 1e-6 of the squared edges from vertex 0. Such a
    // triangle's plane says nothing about depth across a pixel, and float and double may
    // disagree on its facing: it is neither front nor back.
    bool edge_on() const {
        const double e1x = x[1] - x[0], e1y = y[1] - y[0], e2x = x[2] - x[0], e2y = y[2] - y[0];
        return !(std::abs(e1x * e2y - e1y * e2x) > 1e-6 * (e1x * e1x + e1y * e1y + e2x * e2x + e2y * e2y));
    }
    // Clockwise in the grid, not edge-on: normal . forward > 0.
    bool back_facing() const {
        return !edge_on() && (x[1] - x[0]) * (y[2] - y[0]) - (y[1] - y[0]) * (x[2] - x[0]) < 0;
    }
};

inline GridTriangle to_grid(const View& view, const Vec3& a, const Vec3& b, const Vec3& c) {
    GridTriangle t;
    const Vec3* p[3] = {&a, &b, &c};
    for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d g = view.to_grid(*p[k]);
        t.x[k] = g.x(), t.y[k] = g.y(), t.z[k] = g.z();
    }
    return t;
}

// Geometry lying exactly on a pixel edge (round coordinates on a round grid) must touch the
// pixels on both sides in both oracles, whatever float (GL) or double (CPU) makes of it:
// the square is grown by this much, far more than float's error on grid coordinates.
constexpr double kSquareGrowth = 1.0 / 256.0;  // pixels

inline bool overlaps_pixel(const GridTriangle& t, int i, int j) {
    const double cx = i + 0.5, cy = j + 0.5, h = 0.5 + kSquareGrowth;
    if (std::max({t.x[0], t.x[1], t.x[2]}) < cx - h || std::min({t.x[0], t.x[1], t.x[2]}) > cx + h) return false;
    if (std::max({t.y[0], t.y[1], t.y[2]}) < cy - h || std::min({t.y[0], t.y[1], t.y[2]}) > cy + h) return false;
    for (int k = 0; k < 3; ++k) {
        const int l = (k + 1) % 3;
        const double nx = t.y[k] - t.y[l], ny = t.x[l] - t.x[k];
        const double r = h * (std::abs(nx) + std::abs(ny)), c = nx * cx + ny * cy;
        const double p0 = nx * t.x[0] + ny * t.y[0], p1 = nx * t.x[1] + ny * t.y[1], p2 = nx * t.x[2] + ny * t.y[2];
        if (std::max({p0, p1, p2}) < c - r || std::min({p0, p1, p2}) > c + r) return false;
    }
    return true;
}

// The triangle's depth plane: its change per pixel along x and y (not for an edge-on one).
struct DepthGradient {
    double gx, gy;
};
inline DepthGradient depth_gradient(const GridTriangle& t) {
    const double e1x = t.x[1] - t.x[0], e1y = t.y[1] - t.y[0], e2x = t.x[2] - t.x[0], e2y = t.y[2] - t.y[0];
    const double det = e1x * e2y - e1y * e2x;
    const double dz1 = t.z[1] - t.z[0], dz2 = t.z[2] - t.z[0];
    return {(dz1 * e2y - dz2 * e1y) / det, (e1x * dz2 - e2x * dz1) / det};
}

inline double depth_bound(const GridTriangle& t, int i, int j, bool nearest) {
    const double zmin = std::min({t.z[0], t.z[1], t.z[2]}), zmax = std::max({t.z[0], t.z[1], t.z[2]});
    if (t.edge_on()) return nearest ? zmin : zmax;
    const auto [gx, gy] = depth_gradient(t);
    const double zc = t.z[0] + gx * (i + 0.5 - t.x[0]) + gy * (j + 0.5 - t.y[0]);
    const double s = 0.5 * (std::abs(gx) + std::abs(gy));
    return std::clamp(nearest ? zc - s : zc + s, zmin, zmax);
}

// The pixels whose (grown) squares the triangle's bounding box touches, within `rect`.
inline PixelRect candidate_pixels(const GridTriangle& t, const PixelRect& rect) {
    const auto lo = [](double v) { return static_cast<int>(std::clamp(std::ceil(v - 1.0 - kSquareGrowth), -1e9, 1e9)); };
    const auto hi = [](double v) { return static_cast<int>(std::clamp(std::floor(v + kSquareGrowth), -1e9, 1e9)) + 1; };
    PixelRect r;
    r.x0 = std::max(rect.x0, lo(std::min({t.x[0], t.x[1], t.x[2]})));
    r.x1 = std::min(rect.x1, hi(std::max({t.x[0], t.x[1], t.x[2]})));
    r.y0 = std::max(rect.y0, lo(std::min({t.y[0], t.y[1], t.y[2]})));
    r.y1 = std::min(rect.y1, hi(std::max({t.y[0], t.y[1], t.y[2]})));
    return r;
}

// The same rule in GLSL 3.30, in window coordinates (gl_FragCoord.xy is the pixel centre)
// and depth in [0, 1].
inline constexpr const char* conservative_rule_glsl = R"(
bool overlaps_pixel(vec2 c, vec2 v0, vec2 v1, vec2 v2) {
    const float h = 0.5 + 1.0 / 256.0;  // kSquareGrowth
    if (max(v0.x, max(v1.x, v2.x)) < c.x - h || min(v0.x, min(v1.x, v2.x)) > c.x + h) return false;
    if (max(v0.y, max(v1.y, v2.y)) < c.y - h || min(v0.y, min(v1.y, v2.y)) > c.y + h) return false;
    vec2 v[3] = vec2[3](v0, v1, v2);
    for (int k = 0; k < 3; ++k) {
        vec2 a = v[k], b = v[(k + 1) % 3];
        vec2 n = vec2(a.y - b.y, b.x - a.x);
        float r = h * (abs(n.x) + abs(n.y)), cc = dot(n, c);
        float p0 = dot(n, v0), p1 = dot(n, v1), p2 = dot(n, v2);
        if (max(p0, max(p1, p2)) < cc - r || min(p0, min(p1, p2)) > cc + r) return false;
    }
    return true;
}
bool edge_on(vec2 v0, vec2 v1, vec2 v2) {
    vec2 e1 = v1 - v0, e2 = v2 - v0;
    return !(abs(e1.x * e2.y - e1.y * e2.x) > 1e-6 * (dot(e1, e1) + dot(e2, e2)));
}
bool back_facing(vec2 v0, vec2 v1, vec2 v2) {
    vec2 e1 = v1 - v0, e2 = v2 - v0;
    return !edge_on(v0, v1, v2) && e1.x * e2.y - e1.y * e2.x < 0.0;
}
float depth_bound(vec2 c, vec2 v0, vec2 v1, vec2 v2, vec3 z, bool nearest) {
    float zmin = min(z.x, min(z.y, z.z)), zmax = max(z.x, max(z.y, z.z));
    if (edge_on(v0, v1, v2)) return nearest ? zmin : zmax;
    vec2 e1 = v1 - v0, e2 = v2 - v0;
    float det = e1.x * e2.y - e1.y * e2.x;
    float dz1 = z.y - z.x, dz2 = z.z - z.x;
    vec2 g = vec2(dz1 * e2.y - dz2 * e1.y, e1.x * dz2 - e2.x * dz1) / det;
    float zc = z.x + dot(g, c - v0);
    float s = 0.5 * (abs(g.x) + abs(g.y));
    return clamp(nearest ? zc - s : zc + s, zmin, zmax);
}
)";

}  // namespace visaccess::conservative
