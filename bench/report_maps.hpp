#pragma once
// The timing report's accessibility maps (issue 25): a scene's map over the sphere, as the
// PNG and SVG pictures of report/map_picture.hpp, into OUT/maps/, with what the report says
// of it (visaccess/table1-1's `maps`).
#include <filesystem>
#include <string>

#include "visaccess/analysis/result_json.hpp"
#include "visaccess/oracle/oracle.hpp"
#include "visaccess/world/world.hpp"

namespace visaccess::bench {

// Writes OUT/maps/STEM.png and STEM.svg: the map of `directions` lattice directions on
// `oracle`, the stored access directions marked with the analysis's verdicts.
Json write_access_map(const std::filesystem::path& out, const World& world, Oracle& oracle, const std::string& stem,
                      std::size_t directions);
// The Markdown section of the report's maps (empty without any).
std::string maps_markdown(const Json& report);

}  // namespace visaccess::bench
