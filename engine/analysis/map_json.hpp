#pragma once
// An accessibility map as the visaccess/map-1 JSON of docs/formats.md (written only: no
// command reads a map back).
#include <vector>

#include "visaccess/analysis/access_map.hpp"
#include "visaccess/analysis/result_json.hpp"

namespace visaccess {

// The map, the stored access directions' verdicts beside it (`access`), and its timings
// unless `strip` (what a golden or a comparison keeps).
Json map_json(const AccessMap& map, const std::vector<StoredAccessVerdict>& access, bool strip = false);

}  // namespace visaccess
