#pragma once
// The ground truth: the occlusion question answered by casting one ray per pixel centre
// with Embree, on the same grid as the GL oracle.
#include <memory>

#include "visaccess/oracle/oracle.hpp"

namespace visaccess {

// `threads` workers cast a query's rows (0: one per hardware thread); the counts do not
// depend on it. Throws OracleFailure when Embree cannot start.
std::unique_ptr<Oracle> make_raycast_oracle(unsigned threads = 0);

}  // namespace visaccess
