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
// DepthPlane holds what the bound needs of the triangle, for bounding it at many centres
// (its gradient is two divisions).
struct DepthPlane {
    const conservative::GridTriangle* t;
    double zmin, zmax, gx = 0, gy = 0;
    bool edge_on;
    explicit DepthPlane(const conservative::GridTriangle& tri)
        : t(&tri), zmin(std::min({tri.z[0], tri.z[1], tri.z[2]})), zmax(std::max({tri.z[0], tri.z[1], tri.z[2]})),
          edge_on(tri.edge_on()) {
        if (edge_on) return;
        const conservative::DepthGradient g = conservative::depth_gradient(tri);
        gx = g.gx, gy = g.gy;
    }
    double bound(double x, double y, double reach, bool nearest) const {
        if (edge_on) return nearest ? zmin : zmax;
        const double z = t->z[0] + gx * (x - t->x[0]) + gy * (y - t->y[0]), room = (std::abs(gx) + std::abs(gy)) * reach;
        return std::clamp(nearest ? z - room : z + room, zmin, zmax);
    }
};
inline double depth_bound(const conservative::GridTriangle& t, double x, double y, double reach, bool nearest) {
    return DepthPlane(t).bound(x, y, reach, nearest);
}

// The most that `body`'s depth exceeds `env`'s at any point of the box [x0, x1] x [y0, y1]
// that both triangles cover with `margin` pixels to spare outside their edges (where a
// sample there may count either), each on its plane, less (env) or plus (body) their
// change over `snap` pixels. Both depths are affine on the grid, so the most is reached
// at a corner of that convex region: a body lying on a surface along a contact line
// (a box on its table, seen obliquely) differs from it by about 0 everywhere, however
// large the box, where bounds over squares would split it into single pixels.
// -inf where the region is empty. An edge-on triangle has no plane: +inf, unless no pixel
// centre of the box lies within `margin` of its bounds (a box's side seen exactly edge-on
// along a pixel edge), where it covers none.
inline double most_depth_excess(const conservative::GridTriangle& body, const conservative::GridTriangle& env, double x0,
                                double y0, double x1, double y1, double margin, double snap) {
    // Whether some pixel centre (k + 1/2) lies in [lo, hi] on both axes.
    const auto centre_within = [](double lo_x, double hi_x, double lo_y, double hi_y) {
        return std::floor(hi_x - 0.5) >= std::ceil(lo_x - 0.5) && std::floor(hi_y - 0.5) >= std::ceil(lo_y - 0.5);
    };
    for (const conservative::GridTriangle* t : {&body, &env}) {
        if (!t->edge_on()) continue;
        const double tx0 = std::min({t->x[0], t->x[1], t->x[2]}) - margin, tx1 = std::max({t->x[0], t->x[1], t->x[2]}) + margin;
        const double ty0 = std::min({t->y[0], t->y[1], t->y[2]}) - margin, ty1 = std::max({t->y[0], t->y[1], t->y[2]}) + margin;
        return centre_within(std::max(x0, tx0), std::min(x1, tx1), std::max(y0, ty0), std::min(y1, ty1)) ? INFINITY
                                                                                                        : -INFINITY;
    }
    struct Point {
        double x, y;
    };
    // The box, then cut by each edge line of both triangles (Sutherland-Hodgman, convex).
    Point poly[16] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, next[16];
    int n = 4;
    const auto cut = [&](double nx, double ny, double c) {  // keep nx x + ny y + c >= 0
        int m = 0;
        for (int k = 0; k < n; ++k) {
            const Point& p = poly[k];
            const Point& q = poly[(k + 1) % n];
            const double dp = nx * p.x + ny * p.y + c, dq = nx * q.x + ny * q.y + c;
            if (dp >= 0) next[m++] = p;
            if ((dp >= 0) != (dq >= 0)) {
                const double s = dp / (dp - dq);
                next[m++] = {p.x + s * (q.x - p.x), p.y + s * (q.y - p.y)};
            }
        }
        n = m;
        std::copy(next, next + m, poly);
    };
    const Edges eb(body), ee(env);
    for (const Edges* e : {&eb, &ee})
        for (int k = 0; k < 3 && n > 0; ++k) cut(e->nx[k], e->ny[k], e->c[k] + margin);
    if (n == 0) return -INFINITY;
    const auto [bgx, bgy] = conservative::depth_gradient(body);
    const auto [egx, egy] = conservative::depth_gradient(env);
    double most = -INFINITY;
    for (int k = 0; k < n; ++k) {
        const double zb = body.z[0] + bgx * (poly[k].x - body.x[0]) + bgy * (poly[k].y - body.y[0]);
        const double ze = env.z[0] + egx * (poly[k].x - env.x[0]) + egy * (poly[k].y - env.y[0]);
        most = std::max(most, zb - ze);
    }
    return most + (std::abs(bgx) + std::abs(bgy) + std::abs(egx) + std::abs(egy)) * snap;
}

}  // namespace visaccess::centre
