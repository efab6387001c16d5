#include "visaccess/analysis/quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace visaccess {

double object_depth(const TriangleMesh& target, const Vec3& p, const Vec3& d) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& t : target.triangles) {
        const Vec3 &a = target.vertices[t[0]], &b = target.vertices[t[1]], &c = target.vertices[t[2]];
        const Vec3 e1 = b - a, e2 = c - a;
        if (e1.cross(e2).dot(d) <= 0) continue;  // a face the ray enters through, or edge-on
        // Moller-Trumbore, in double; the triangle's edges and corners count as hits.
        const Vec3 h = d.cross(e2);
        const double det = e1.dot(h);
        const Vec3 s = p - a;
        const double u = s.dot(h) / det;
        if (u < 0 || u > 1) continue;
        const Vec3 q = s.cross(e1);
        const double v = d.dot(q) / det;
        if (v < 0 || u + v > 1) continue;
        const double dist = e2.dot(q) / det;
        // A contact point on an exit face itself (a zero-thickness lip) leaves at once.
        if (dist >= 0) nearest = std::min(nearest, dist);
    }
    return std::isfinite(nearest) ? nearest : 0.0;
}

double gripper_overlap(double finger_length, double stand_off, double depth) {
    return std::clamp(std::min(finger_length - stand_off, depth) / finger_length, 0.0, 1.0);
}

double bisect_to_step(double blocked, double free, double step, const std::function<bool(double)>& is_free) {
    while (std::abs(free - blocked) > step) {
        const double mid = 0.5 * (blocked + free);
        (is_free(mid) ? free : blocked) = mid;
    }
    return free;
}

}  // namespace visaccess
