#pragma once
// The multi-resolution octree of paper III (Fig. 2b), as formats.md defines it: the points go
// into one OctoMap OcTree at `resolution` as occupied cells (no free-space ray casting);
// inner occupancy is updated; then a visit from the root emits each occupied node whole when
// its edge is no larger than the `cell` of the level its centre's distance to the target's
// centre falls in, and splits larger nodes. Emitted cells are solid cubes.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "visaccess/core/mesh.hpp"

namespace visaccess {

struct OctreeLevel {
    std::optional<double> within;  // metres from the target's centre (distance <= within); nullopt: the last level
    double cell = 0.0;             // edge of the cells emitted at this level: resolution * 2^k
};

struct OctreeSettings {
    double resolution = 0.0;           // finest cell edge, metres
    std::vector<OctreeLevel> levels;   // nearest first; the last has no `within`
};

// One emitted cell: an axis-aligned solid cube.
struct Cell {
    Vec3 centre;
    double edge = 0.0;
    std::uint8_t level = 0;  // index into OctreeSettings::levels of the rule that emitted it
};

struct CellSet {
    std::vector<Cell> cells;       // in the visit's order (deterministic)
    std::size_t points = 0;        // points inserted
    std::size_t leaves = 0;        // occupied cells at `resolution` before emission
    AlignedBox bounds;             // of every cell cube (empty when there are none)
    std::uint64_t fingerprint = 0; // digest of the cells (FNV-1a, as core's mesh fingerprint): oracles cache by it
    std::vector<std::size_t> per_level;  // cells of each level (build_octree_cells); empty in a set made by hand
    bool empty() const { return cells.empty(); }
    // Cells of each of `levels` levels: per_level when it holds them all (read once at the
    // build, not a pass over a million cells per analysis), else counted.
    std::vector<std::size_t> count_per_level(std::size_t levels) const;
};

// Why the points cannot go into an OctoMap tree at this resolution (a point beyond the
// tree's key range, +-resolution * 2^15 on each axis), with the limit in the message; or nullopt.
std::optional<std::string> octree_range_defect(const std::vector<Vec3>& points_world, double resolution);

// Builds the tree and emits the cells. Cells wholly outside `workspace` are dropped (they
// take no part in any test). Precondition: octree_range_defect(points) is nullopt.
CellSet build_octree_cells(const std::vector<Vec3>& points_world, const OctreeSettings& settings,
                           const Vec3& target_centre, const AlignedBox& workspace);

// The digest of a cell list, as CellSet::fingerprint (a subset made elsewhere sets its own).
std::uint64_t cells_fingerprint(const std::vector<Cell>& cells);

// The closed, outward-wound cube of one cell (12 triangles), as both oracles see it.
TriangleMesh cell_mesh(const Cell& cell);

}  // namespace visaccess
