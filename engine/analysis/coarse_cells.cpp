#include "visaccess/analysis/coarse_cells.hpp"

#include <algorithm>
#include <vector>

#include "visaccess/world/octree.hpp"

namespace visaccess {

bool coarse_part_worth_trying(const Environment& env) {
    if (!env.cells || env.cells->cells.size() <= coarse_cell_budget) return false;
    std::size_t mesh_triangles = 0;
    for (const TriangleMesh* m : env.meshes) mesh_triangles += m->triangles.size();
    return mesh_triangles <= coarse_part_mesh_triangles;
}

std::unique_ptr<CellSet> cells_nearest_target(const Environment& env, const CellSelector& selector, const View& coarse,
                                              double contact_tolerance) {
    if (!coarse_part_worth_trying(env)) return nullptr;
    const CellSelection selected = selector.select(coarse, env.clip);
    const double cutoff = coarse.environment_cutoff(contact_tolerance);
    // A cube's depth span in closed form: its centre's depth -+ half its edge times |f|_1.
    const double spread = coarse.forward().cwiseAbs().sum();
    struct Candidate {
        double far;
        std::uint32_t index;
    };
    std::vector<Candidate> candidates;
    for (const auto* list : {&selected.inside_clip, &selected.straddling})
        for (const std::uint32_t i : *list) {
            const Cell& c = env.cells->cells[i];
            const double centre = coarse.to_grid(c.centre).z(), half = 0.5 * c.edge * spread;
            if (centre - half <= cutoff) candidates.push_back({centre + half, i});
        }
    if (candidates.size() <= coarse_cell_budget) return nullptr;
    const auto deeper = [](const Candidate& a, const Candidate& b) { return a.far != b.far ? a.far > b.far : a.index < b.index; };
    std::nth_element(candidates.begin(), candidates.begin() + coarse_cell_budget, candidates.end(), deeper);
    candidates.resize(coarse_cell_budget);
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) { return a.index < b.index; });

    auto part = std::make_unique<CellSet>();
    for (const Candidate& c : candidates) {
        const Cell& cell = env.cells->cells[c.index];
        part->cells.push_back(cell);
        part->bounds.extend(cell.centre - Vec3::Constant(0.5 * cell.edge));
        part->bounds.extend(cell.centre + Vec3::Constant(0.5 * cell.edge));
    }
    part->points = env.cells->points;
    part->leaves = env.cells->leaves;
    part->fingerprint = cells_fingerprint(part->cells);
    return part;
}

}  // namespace visaccess
