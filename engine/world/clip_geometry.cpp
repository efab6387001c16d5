#include "visaccess/world/clip_geometry.hpp"

#include <algorithm>
#include <array>

namespace visaccess {
namespace {

using Polygon = std::vector<Vec3>;

// Sutherland-Hodgman against one axis-aligned half-space: keep points with
// sign * (p[axis] - bound) <= 0.
Polygon clip_half_space(const Polygon& in, int axis, double bound, double sign) {
    Polygon out;
    const auto outside = [&](const Vec3& p) { return sign * (p[axis] - bound); };
    for (std::size_t i = 0; i < in.size(); ++i) {
        const Vec3& a = in[i];
        const Vec3& b = in[(i + 1) % in.size()];
        const double da = outside(a), db = outside(b);
        if (da <= 0) out.push_back(a);
        if ((da < 0 && db > 0) || (da > 0 && db < 0)) {
            Vec3 p = a + (da / (da - db)) * (b - a);
            p[axis] = bound;  // exactly on the face, whatever the rounding
            out.push_back(p);
        }
    }
    return out;
}

double distance_to_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    // Closest point on a triangle (Ericson, Real-Time Collision Detection 5.1.5).
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) return (p - a).norm();
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) return (p - b).norm();
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + d1 / (d1 - d3) * ab)).norm();
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) return (p - c).norm();
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + d2 / (d2 - d6) * ac)).norm();
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).norm();
    const double denom = 1.0 / (va + vb + vc);
    return (p - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

void add_triangle(TriangleMesh& out, const Vec3& a, const Vec3& b, const Vec3& c) {
    const auto n = static_cast<std::uint32_t>(out.vertices.size());
    out.vertices.insert(out.vertices.end(), {a, b, c});
    out.triangles.push_back({n, n + 1, n + 2});
}

// Keeps the parts of a triangle within the sphere: whole when inside, split while it
// crosses the surface and is larger than `detail`.
void keep_in_sphere(TriangleMesh& out, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& centre,
                    double radius, double detail, int depth) {
    if (distance_to_triangle(centre, a, b, c) > radius) return;
    const bool inside = (a - centre).norm() <= radius && (b - centre).norm() <= radius && (c - centre).norm() <= radius;
    const double edge = std::max({(a - b).norm(), (b - c).norm(), (c - a).norm()});
    if (inside || edge <= detail || depth >= 24) {
        add_triangle(out, a, b, c);
        return;
    }
    const Vec3 ab = 0.5 * (a + b), bc = 0.5 * (b + c), ca = 0.5 * (c + a);
    keep_in_sphere(out, a, ab, ca, centre, radius, detail, depth + 1);
    keep_in_sphere(out, ab, b, bc, centre, radius, detail, depth + 1);
    keep_in_sphere(out, ca, bc, c, centre, radius, detail, depth + 1);
    keep_in_sphere(out, ab, bc, ca, centre, radius, detail, depth + 1);
}

}  // namespace

TriangleMesh clip_to_region(const TriangleMesh& mesh, const Clip& clip, double sphere_detail) {
    const Vec3 lo = clip.workspace.min.array() - Clip::slack, hi = clip.workspace.max.array() + Clip::slack;
    TriangleMesh out;
    for (const auto& t : mesh.triangles) {
        Polygon p{mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]};
        for (int axis = 0; axis < 3 && !p.empty(); ++axis) {
            p = clip_half_space(p, axis, hi[axis], 1.0);
            if (!p.empty()) p = clip_half_space(p, axis, lo[axis], -1.0);
        }
        if (p.size() < 3) continue;
        for (std::size_t k = 1; k + 1 < p.size(); ++k) {  // the clipped polygon is convex: a fan
            if (clip.sphere_centre)
                keep_in_sphere(out, p[0], p[k], p[k + 1], *clip.sphere_centre, clip.sphere_radius + Clip::slack,
                               sphere_detail, 0);
            else
                add_triangle(out, p[0], p[k], p[k + 1]);
        }
    }
    return out;
}

AlignedBox clip_box_to_workspace(const AlignedBox& box, const Clip& clip) {
    AlignedBox b;
    b.min = box.min.cwiseMax((clip.workspace.min.array() - Clip::slack).matrix());
    b.max = box.max.cwiseMin((clip.workspace.max.array() + Clip::slack).matrix());
    return b;
}

}  // namespace visaccess
