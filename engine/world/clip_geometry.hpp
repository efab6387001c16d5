#pragma once
// Environment geometry cut to a clip region: for the exact-geometry check (FCL cannot clip)
// and for the oracles' conservative mode (whose pixel rule needs whole triangles).
// The workspace box is honoured exactly: each triangle is clipped against its six faces
// (Clip::slack outside them, as the oracles keep it). The locality sphere is not a polygon:
// triangles crossing its surface are split until their edges are at most `sphere_detail`
// metres, and the pieces wholly outside the sphere dropped, so at most a sliver of that
// width outside the sphere is kept.
#include <vector>

#include "visaccess/core/mesh.hpp"
#include "visaccess/world/world.hpp"

namespace visaccess {

// The part of `mesh` inside the clip region, as a triangle soup (open where it was cut).
TriangleMesh clip_to_region(const TriangleMesh& mesh, const Clip& clip, double sphere_detail);

// The part of the axis-aligned box [lo, hi] inside the workspace (a box again; empty when
// they do not overlap).
AlignedBox clip_box_to_workspace(const AlignedBox& box, const Clip& clip);

}  // namespace visaccess
