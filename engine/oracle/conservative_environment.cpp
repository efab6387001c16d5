#include "visaccess/oracle/conservative_environment.hpp"

#include "visaccess/world/clip_geometry.hpp"

namespace visaccess {

static bool same_clip(const Clip& a, const Clip& b) {
    return a.workspace.min == b.workspace.min && a.workspace.max == b.workspace.max &&
           a.sphere_centre == b.sphere_centre && a.sphere_radius == b.sphere_radius;
}

const TriangleMesh& CutCache::get(const TriangleMesh& mesh, const Clip& clip, double sphere_detail) {
    if (!same_clip(clip, clip_) || sphere_detail != detail_) {
        cut_.clear();
        clip_ = clip;
        detail_ = sphere_detail;
    }
    auto [it, inserted] = cut_.try_emplace(fingerprint(mesh));
    if (inserted) it->second = clip_to_region(mesh, clip, sphere_detail);
    return it->second;
}

TriangleMesh cut_cells(const CellSet& cells, const CellSelection& selection, const Clip& clip, double sphere_detail) {
    TriangleMesh whole, straddling;
    for (const std::uint32_t i : selection.inside_clip) whole.append(cell_mesh(cells.cells[i]));
    for (const std::uint32_t i : selection.straddling) straddling.append(cell_mesh(cells.cells[i]));
    whole.append(clip_to_region(straddling, clip, sphere_detail));
    return whole;
}

}  // namespace visaccess
