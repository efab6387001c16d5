#pragma once
#include <optional>
#include <string>
#include <vector>

#include "visaccess/world/world.hpp"

namespace visaccess {

// Samples a contact curve (a polyline) evenly by arc length, both ends included; one
// sample is the midpoint. `closing` has one vector, or one per point (then interpolated
// along the curve). Closing axes come back unit length but not yet made orthogonal to the
// access direction. Returns nullopt when an interpolated closing axis vanishes.
std::optional<std::vector<ContactSample>> sample_contact_curve(const std::vector<Vec3>& points,
                                                               const std::vector<Vec3>& closing, int samples);

}  // namespace visaccess
