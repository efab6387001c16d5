#include "visaccess/oracle/shaded_render.hpp"

#include <cmath>

namespace visaccess {

void ShadedScene::add(const TriangleMesh& mesh, Rgb8 colour) {
    triangles.reserve(triangles.size() + mesh.triangles.size());
    for (const auto& t : mesh.triangles) {
        triangles.push_back({mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]});
        colours.push_back(colour);
    }
}

Vec3 PerspectiveCamera::forward() const { return (look_at - eye).normalized(); }

Vec3 PerspectiveCamera::right() const {
    const Vec3 f = forward();
    Vec3 r = f.cross(up);
    // Looking straight along `up`: any horizontal right will do; world x keeps it fixed.
    if (r.norm() < 1e-9) r = f.cross(Vec3::UnitY());
    return r.normalized();
}

Vec3 PerspectiveCamera::image_up() const { return right().cross(forward()); }

std::optional<Vec3> PerspectiveCamera::project(const Vec3& p) const {
    const Vec3 q = p - eye;
    const double z = q.dot(forward());
    if (z <= near) return std::nullopt;
    const double t = std::tan(0.5 * fov_y), aspect = double(width) / height;
    const double nx = q.dot(right()) / (z * t * aspect), ny = q.dot(image_up()) / (z * t);
    return Vec3(0.5 * (nx + 1.0) * width, 0.5 * (1.0 - ny) * height, z);
}

Vec3 PerspectiveCamera::ray(int x, int y) const {
    const double t = std::tan(0.5 * fov_y), aspect = double(width) / height;
    const double nx = 2.0 * (x + 0.5) / width - 1.0, ny = 1.0 - 2.0 * (y + 0.5) / height;
    return (forward() + right() * (nx * t * aspect) + image_up() * (ny * t)).normalized();
}

std::array<float, 16> PerspectiveCamera::clip_from_eye_offset() const {
    const Vec3 r = right(), u = image_up(), f = forward();
    const double t = std::tan(0.5 * fov_y), aspect = double(width) / height;
    const double a = (far + near) / (far - near), b = 2.0 * far * near / (far - near);
    // Rows of the product projection * rotation (eye space: x right, y up, -z forward).
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    m.block<1, 3>(0, 0) = r.transpose() / (t * aspect);
    m.block<1, 3>(1, 0) = u.transpose() / t;
    // clip z = a (q.f) - b and w = q.f: depth -1 at the near plane, +1 at the far one.
    m.block<1, 3>(2, 0) = f.transpose() * a;
    m(2, 3) = -b;
    m.block<1, 3>(3, 0) = f.transpose();
    std::array<float, 16> out{};
    for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row) out[c * 4 + row] = static_cast<float>(m(row, c));
    return out;
}

PerspectiveCamera PerspectiveCamera::scaled(int factor) const {
    PerspectiveCamera c = *this;
    c.width *= factor;
    c.height *= factor;
    return c;
}

}  // namespace visaccess
