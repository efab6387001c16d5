#pragma once
// Triangle meshes and the primitive solids. Triangles are counter-clockwise seen from
// outside (outward normals), so back faces along a view direction d are those whose
// normal n has n.d > 0.
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace visaccess {

using Vec3 = Eigen::Vector3d;
using Pose = Eigen::Isometry3d;

struct AlignedBox {
    Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());
    Vec3 max = Vec3::Constant(-std::numeric_limits<double>::infinity());
    void extend(const Vec3& p) { min = min.cwiseMin(p); max = max.cwiseMax(p); }
    bool empty() const { return (min.array() > max.array()).any(); }
    Vec3 centre() const { return 0.5 * (min + max); }
    std::array<Vec3, 8> corners() const;
};

struct TriangleMesh {
    std::vector<Vec3> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;

    TriangleMesh() = default;
    TriangleMesh(const TriangleMesh& other) : vertices(other.vertices), triangles(other.triangles) {}
    TriangleMesh(TriangleMesh&&) noexcept = default;
    TriangleMesh& operator=(const TriangleMesh& other) {
        vertices = other.vertices;
        triangles = other.triangles;
        summary_.reset();
        return *this;
    }
    TriangleMesh& operator=(TriangleMesh&&) noexcept = default;

    void append(const TriangleMesh& other);
    TriangleMesh transformed(const Pose& pose) const;
    AlignedBox bounds() const;  // the sealed value when sealed
    // Computes the fingerprint and bounds once, for meshes that are not edited afterwards
    // (the world's, after loading): oracles read both on every pass and query, and a
    // million-triangle mesh costs milliseconds each time. A seal whose vertex or triangle
    // count no longer matches is ignored (append, clear), but an edit in place is not
    // seen: do not edit a sealed mesh in place. A copy starts unsealed (copies are made to
    // be edited: a grown gripper), a move keeps the seal.
    void seal();
    bool sealed() const { return valid_summary() != nullptr; }
    // Signed volume (positive for a closed, outward-wound mesh).
    double signed_volume() const;

private:
    struct Summary {
        std::uint64_t fingerprint;
        AlignedBox bounds;
        std::size_t vertex_count, triangle_count;
    };
    const Summary* valid_summary() const;
    std::optional<Summary> summary_;
    friend std::uint64_t fingerprint(const TriangleMesh& mesh);
};

// An axis-aligned box of the given edge lengths centred on `centre`, outward-wound.
TriangleMesh make_box(const Vec3& size, const Vec3& centre = Vec3::Zero());
// A closed cylinder along z, centred on the origin, with `segments` sides.
TriangleMesh make_cylinder(double radius, double height, int segments);

// Why a mesh is not a closed, consistently outward-wound 2-manifold; nullopt when it is.
std::optional<std::string> closed_mesh_defect(const TriangleMesh& mesh);

// A 64-bit digest of the vertices and triangles (FNV-1a over their words): oracles key
// their GPU buffers and BVHs by it, so a cache never hands out another mesh's data, even
// when a new mesh is allocated where a freed one was. The sealed value when sealed.
std::uint64_t fingerprint(const TriangleMesh& mesh);

// Merges vertices at identical positions (mesh files often repeat them per face).
TriangleMesh weld_vertices(const TriangleMesh& mesh);

}  // namespace visaccess
