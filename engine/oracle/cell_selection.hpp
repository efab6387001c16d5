#pragma once
// Which octree cells one environment pass must draw. A cell whose cube cannot cover a pixel
// centre of the view's region, or that lies wholly outside the clip region, cannot change
// any count of that view's queries: both oracles drop it before drawing, so work grows with
// what the sweeps touch, not with the scene. The test is conservative (a pixel of slack),
// so dropping never changes an answer.
#include <cstdint>
#include <optional>
#include <vector>

#include "visaccess/oracle/view.hpp"
#include "visaccess/world/world.hpp"

namespace visaccess {

struct CellSelection {
    std::vector<std::uint32_t> inside_clip;  // wholly inside the clip region: drawn without per-fragment clipping
    std::vector<std::uint32_t> straddling;   // crossing the clip boundary: clipped per fragment (GL) or per hit (ray caster)
    std::size_t size() const { return inside_clip.size() + straddling.size(); }
};

// May geometry within `box` change a count of this view's queries? False when the box's
// projection misses the view's region (a pixel of slack) or the box lies outside the clip
// region: both oracles then leave the mesh out of the view's environment pass.
bool may_reach_view(const View& view, const Clip& clip, const AlignedBox& box);
// For a box known to reach the clip region: its projection may cover a pixel centre of
// the region, as above, and its nearest point lies no deeper than `cutoff` (a depth below
// the near plane: View::environment_cutoff). One projection, of its centre.
bool may_reach_region_before(const View& view, const AlignedBox& box, double cutoff);
// The same test, giving the box's nearest depth when it passes (from the same projection).
std::optional<double> nearest_depth_reaching_region(const View& view, const AlignedBox& box, double cutoff);

// Does a box reach into the clip region (workspace box and locality sphere, with Clip::slack)?
bool reaches_clip(const Clip& clip, const AlignedBox& box);
// Does a box lie wholly inside it (its corners do: both regions are convex)?
bool inside_clip(const Clip& clip, const AlignedBox& box);

// Every cell that reaches the clip region, whatever the view: what a structure built once
// for all views (the ray caster's BVH) holds.
std::vector<std::uint32_t> cells_reaching(const CellSet& cells, const Clip& clip);

class CellSelector {
public:
    // Groups consecutive cells (the octree visit keeps them close in space) into chunks with
    // bounds, so a view skips whole chunks. Built once per cell set.
    explicit CellSelector(const CellSet& cells);
    std::uint64_t fingerprint() const { return fingerprint_; }
    CellSelection select(const View& view, const Clip& clip) const;

private:
    static constexpr std::size_t chunk_size = 64;
    const CellSet* cells_;
    std::uint64_t fingerprint_;
    std::vector<AlignedBox> chunks_;
};

}  // namespace visaccess
