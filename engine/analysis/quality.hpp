#pragma once
// The measures that bisection finds (paper VII-A, and the clearance of paper IX): the
// object's depth under the fingers, the gripper-object overlap, and the one-pixel
// bisection both use. CPU geometry only: neither oracle is asked.
#include <functional>

#include "visaccess/core/mesh.hpp"

namespace visaccess {

// D of paper VII-A (Fig. 9): how far the target reaches along the approach from the
// contact point, the distance from `point` along `approach` to where that ray first leaves
// the target (its first hit on a face whose normal points along the approach). 0 when
// the ray never leaves it (a point off the target). Exact, on the target's own triangles,
// so both oracles use the same D.
double object_depth(const TriangleMesh& target_world, const Vec3& point, const Vec3& approach);

// min(L - s, D) / L: the share of the fingers alongside the object at stand-off s.
double gripper_overlap(double finger_length, double stand_off, double depth);

// The boundary between a blocked and a free value, to within `step`: `blocked` and `free`
// are known answers (either may be the larger), `is_free` asks about one value between
// them. Returns the free end of the final interval, so the answer is always a value known
// to be free. Each value is asked once; the answers on the far side of a free (or blocked)
// one are implied and never asked (a free stand-off implies every larger one is free).
double bisect_to_step(double blocked, double free, double step, const std::function<bool(double)>& is_free);

}  // namespace visaccess
