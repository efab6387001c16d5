#include "visaccess/world/side_erosion.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace visaccess {

SideErosion::SideErosion(const TriangleMesh& mesh) : mesh_(mesh) {
    // Normal equations per vertex, each face weighted by its area (a sliver's normal says
    // little): sum w n n^T o = sum w n b, with b = -|n_perp| the face's inward shift.
    std::vector<Eigen::Matrix3d> lhs(mesh.vertices.size(), Eigen::Matrix3d::Zero());
    for (const auto& t : mesh.triangles) {
        const Vec3 cross = (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
        const double area2 = cross.norm();
        if (!(area2 > 0)) continue;
        const Vec3 n = cross / area2;
        faces_.push_back({n, area2, {t[0], t[1], t[2]}});
        for (const std::uint32_t v : t) lhs[v] += area2 * n * n.transpose();
    }
    solve_.resize(mesh.vertices.size());
    for (std::size_t v = 0; v < solve_.size(); ++v) {
        if (lhs[v].isZero()) continue;
        // Minimum-norm solution: directions no face around the vertex constrains (along a
        // flat side, along a crease) do not move it; nearly unconstrained ones (a smooth
        // scanned surface's faces differ by a degree or two) are dropped too, since noise
        // in their tiny eigenvalues would send the vertex far along them.
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(lhs[v]);
        const double largest = eig.eigenvalues().maxCoeff();
        Solve& s = solve_[v];
        for (int k = 0; k < 3; ++k) {
            const double lambda = eig.eigenvalues()[k];
            if (lambda > 1e-3 * largest) {
                s.e[s.kept] = eig.eigenvectors().col(k);
                s.lambda[s.kept] = lambda;
                ++s.kept;
            }
        }
    }
}

std::vector<Vec3> SideErosion::offsets(const Vec3& axis) const {
    const Vec3 a = axis.normalized();
    std::vector<Vec3> rhs(mesh_.vertices.size(), Vec3::Zero());
    for (const Face& f : faces_) {
        const double shift = -(f.n - f.n.dot(a) * a).norm();
        for (const std::uint32_t v : f.v) rhs[v] += f.area2 * shift * f.n;
    }
    std::vector<Vec3> out(mesh_.vertices.size(), Vec3::Zero());
    for (std::size_t v = 0; v < out.size(); ++v) {
        const Solve& s = solve_[v];
        Vec3 o = Vec3::Zero();
        for (int k = 0; k < s.kept; ++k) o += (s.e[k].dot(rhs[v]) / s.lambda[k]) * s.e[k];
        out[v] = o;
    }
    return out;
}

TriangleMesh SideErosion::eroded(const Vec3& axis, double s) const {
    TriangleMesh eroded = moved_vertices(mesh_, offsets(axis), s);
    // An erosion lies inside the body, so inside its bounding box; the oracles and the views
    // bound a query by that box (View::query_footprint), and a vertex rounded a hair past
    // a face the view does not move (0.05 - 1e-18) must not reach beyond it. A turned body
    // found it (visaccess-mutate: real_mug's target turned by a degree).
    const AlignedBox box = mesh_.bounds();
    for (Vec3& v : eroded.vertices) v = v.cwiseMax(box.min).cwiseMin(box.max);
    return eroded;
}

std::vector<Vec3> side_erosion_offsets(const TriangleMesh& mesh, const Vec3& axis) {
    return SideErosion(mesh).offsets(axis);
}

TriangleMesh moved_vertices(const TriangleMesh& mesh, const std::vector<Vec3>& offsets, double amount) {
    if (offsets.size() != mesh.vertices.size()) throw std::logic_error("moved_vertices: one offset per vertex expected");
    TriangleMesh moved = mesh;
    for (std::size_t i = 0; i < moved.vertices.size(); ++i) moved.vertices[i] += amount * offsets[i];
    return moved;
}

TriangleMesh eroded_sideways(const TriangleMesh& mesh, const Vec3& axis, double s) {
    return SideErosion(mesh).eroded(axis, s);
}

std::optional<std::string> erosion_defect(const TriangleMesh& original, const TriangleMesh& eroded) {
    // A scanned mesh's rounded corners fold a little (a few of its small triangles turn over:
    // 0.08 % of the YCB cracker box's area at 1 mm); that is not the body turned inside out,
    // which turns whole faces over and takes the volume with it.
    double area = 0, turned = 0;
    for (const auto& t : original.triangles) {
        const Vec3 before = (original.vertices[t[1]] - original.vertices[t[0]]).cross(original.vertices[t[2]] - original.vertices[t[0]]);
        const Vec3 after = (eroded.vertices[t[1]] - eroded.vertices[t[0]]).cross(eroded.vertices[t[2]] - eroded.vertices[t[0]]);
        area += before.norm();
        if (before.norm() > 0 && !(after.dot(before) > 0)) turned += before.norm();
    }
    if (!(eroded.signed_volume() > 0)) return "no volume is left";
    if (turned > max_turned_area_share * area) {
        char text[96];
        std::snprintf(text, sizeof text, "%.1f %% of its surface turns over", 100.0 * turned / area);
        return std::string(text);
    }
    return std::nullopt;
}

}  // namespace visaccess
