#pragma once
// The floor of the method: the bare work the analysis cannot do without. Per access
// direction, one environment pass and one query of the target, on the same grid and the
// same region as the analysis; no gripper, no bookkeeping. analysis / floor says what the
// rest of the analysis costs.
#include "visaccess/oracle/oracle.hpp"
#include "visaccess/world/world.hpp"

namespace visaccess::bench {

// Returns the occluded samples summed over the directions (so the work cannot be elided).
std::uint64_t run_floor(const World& world, Oracle& oracle);

}  // namespace visaccess::bench
