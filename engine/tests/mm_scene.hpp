#pragma once
// Scenes written in millimetres, for the tests that count pixels of 1 mm by hand: boxes
// from corner to corner, poses by translation, and a 100 mm workspace at the origin.
#include "visaccess/core/mesh.hpp"

namespace visaccess::test {

constexpr double mm = 0.001;

inline TriangleMesh box_mm(const Vec3& lo, const Vec3& hi) { return make_box((hi - lo) * mm, 0.5 * (lo + hi) * mm); }

inline Pose at_mm(double x, double y, double z) {
    Pose p = Pose::Identity();
    p.translation() = Vec3(x, y, z) * mm;
    return p;
}

inline AlignedBox workspace_100mm() {
    AlignedBox b;
    b.min = Vec3::Zero();
    b.max = Vec3(0.1, 0.1, 0.1);
    return b;
}

}  // namespace visaccess::test
