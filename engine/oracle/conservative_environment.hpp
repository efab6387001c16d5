#pragma once
// What the conservative mode draws of an environment, the same for both oracles: whole
// triangles cut to the clip region on the CPU (clip_geometry.hpp), because its pixel rule
// bounds a triangle over a pixel's square and per-sample clipping cannot be bounded so.
// The locality sphere is cut to resolution / 8: a sliver outside it may block, never a
// piece inside it go missing.
#include <cstdint>
#include <unordered_map>

#include "visaccess/oracle/cell_selection.hpp"
#include "visaccess/world/world.hpp"

namespace visaccess {

// Cut meshes by fingerprint, kept while the clip region and detail stay the same.
class CutCache {
public:
    const TriangleMesh& get(const TriangleMesh& mesh, const Clip& clip, double sphere_detail);

private:
    std::unordered_map<std::uint64_t, TriangleMesh> cut_;
    Clip clip_;
    double detail_ = -1;
};

// This view's selected cells as one mesh: cubes inside the clip whole, the others cut.
TriangleMesh cut_cells(const CellSet& cells, const CellSelection& selection, const Clip& clip, double sphere_detail);

}  // namespace visaccess
