#pragma once
#include <vector>

#include "visaccess/world/world.hpp"

namespace visaccess {

// The order in which contact samples are tried (formats.md): `center` by |2k - (n - 1)|,
// `top` by world z highest first (within a micrometre is a tie), `listed` by index; ties
// go to the lower index. Returns sample indices.
std::vector<std::size_t> contact_order(const std::vector<ContactSample>& samples, ContactOrder order);

}  // namespace visaccess
