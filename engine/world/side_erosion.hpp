#pragma once
// analysis.side_tolerance (formats.md): a tested body is eroded by s sideways, perpendicular
// to the view, so that environment reaching less than s into its sweep from the side (a box
// resting on a table and slid along it, a fitted table plane tilted by a fraction of a
// milliradian) is contact, not collision. Both oracles and the exact check are handed the
// same eroded mesh (world/query_bodies.hpp), so they decide the same body.
//
// The erosion moves every face plane n.x = h of a closed mesh inward to n.x = h - s |n_perp|,
// n_perp the part of the unit normal perpendicular to the view: each face shifted sideways
// by exactly s, a face facing along the view not at all. Each vertex moves by the least-
// squares (minimum-norm) solution o of n_f . o = -|n_f,perp| over the faces around it, times s:
// exact where at most three face planes meet at a vertex (boxes, prisms, cylinders: the
// eroded mesh is then the body's Minkowski erosion by a disc of radius s across the view),
// a least-squares approximation where more meet (a cone's apex, a scanned mesh's vertices).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "visaccess/core/mesh.hpp"

namespace visaccess {

// Per vertex of `mesh`: its move per metre of erosion across `axis` (unit, the view in the
// mesh's frame).
std::vector<Vec3> side_erosion_offsets(const TriangleMesh& mesh, const Vec3& axis);

// The same offsets for any number of axes (an accessibility map's thousand directions): the
// normal equations' matrix per vertex does not depend on the axis, so its eigenvectors are
// found once; each axis then costs one pass over the triangles (its right-hand sides) and a
// 3 x 3 product per vertex. Gives side_erosion_offsets' values to the last bit (the same sums,
// in the same order).
class SideErosion {
public:
    explicit SideErosion(const TriangleMesh& mesh);
    std::vector<Vec3> offsets(const Vec3& axis) const;
    // `mesh` (the one given) eroded by `s` across `axis`, as eroded_sideways makes it.
    TriangleMesh eroded(const Vec3& axis, double s) const;

private:
    struct Face {
        Vec3 n;
        double area2;
        std::array<std::uint32_t, 3> v;
    };
    struct Solve {  // the kept eigenpairs of a vertex's matrix
        int kept = 0;
        std::array<Vec3, 3> e;
        std::array<double, 3> lambda;
    };
    const TriangleMesh& mesh_;
    std::vector<Face> faces_;
    std::vector<Solve> solve_;
};

// `mesh` with each vertex moved by `amount` times its offset (offsets.size() == vertices).
TriangleMesh moved_vertices(const TriangleMesh& mesh, const std::vector<Vec3>& offsets, double amount);

// `mesh` eroded by `s` metres across `axis`.
TriangleMesh eroded_sideways(const TriangleMesh& mesh, const Vec3& axis, double s);

// Why `eroded` is no erosion of `original`: its volume gone, or more than
// max_turned_area_share of its surface turned over (s is more than the body's half thickness
// across the view somewhere); nullopt when it is. Fewer turned triangles are the folds a
// scanned mesh's small, rounded features make: kept, and seen alike by both oracles and the
// exact check, which all test this same mesh.
inline constexpr double max_turned_area_share = 0.01;
std::optional<std::string> erosion_defect(const TriangleMesh& original, const TriangleMesh& eroded);

}  // namespace visaccess
