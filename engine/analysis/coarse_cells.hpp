#pragma once
// Fast counts, plain counting: the coarse object query of a view that sees many octree
// cells is asked against the cells nearest the target only. Any part of the environment
// makes a valid proof of blockage (a sample occluded by part of it is occluded by all of
// it: fewer surfaces lie no nearer), and in a cluttered cloud the cells just in front of
// the target block it; the pass then draws a few hundred cubes instead of tens of thousands.
// A count of 0 there proves nothing, and the fine grid decides against everything, as for
// any coarse 0.
#include <cstddef>
#include <memory>

#include "visaccess/oracle/cell_selection.hpp"
#include "visaccess/oracle/view.hpp"
#include "visaccess/world/world.hpp"

namespace visaccess {

// At most this many cells in the part; a view with no more than this many that may count
// draws them all.
inline constexpr std::size_t coarse_cell_budget = 512;
// The part is made only while the environment's meshes hold at most this many triangles:
// it is a new environment for the oracles (a chunk set, a BVH), holding the meshes too.
inline constexpr std::size_t coarse_part_mesh_triangles = 16 * 1024;

// The coarse pass's environment for `coarse` (a view of fast counts' plain coarse grid): the
// meshes of `env` and, of its cells that may count there (in the region, inside the clip,
// nearer than the environment cut-off), the coarse_cell_budget whose far side lies nearest
// the target (deepest; ties by index), in their set's order. Null when the whole
// environment is as cheap (no more cells than the budget) or its meshes are too large.
// `selector` is over env's cells (made once for all views; see coarse_part_worth_trying).
std::unique_ptr<CellSet> cells_nearest_target(const Environment& env, const CellSelector& selector, const View& coarse,
                                              double contact_tolerance);
// Whether env is one a part may be made of at all: more cells than the budget, meshes few enough.
bool coarse_part_worth_trying(const Environment& env);

}  // namespace visaccess
