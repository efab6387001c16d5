#pragma once
// Pictures of queries, like the paper's Figs. 4 and 5: three panels over the query's
// footprint, seen along the access direction (image up = the view's up):
//   1. the environment's depth (near bright, far dark; no environment: dark blue),
//   2. the tested body's back faces, by depth,
//   3. both, with the back-face samples behind the environment in red.
#include <filesystem>
#include <string>

#include "oracle/oracle.hpp"
#include "report/png.hpp"

namespace visaccess {

RgbImage render_query_picture(const QueryPicture& picture);

// Where two oracles differ over the same footprint, per pixel over environment grey:
// occluded for `a` only (magenta), for `b` only (cyan), for both with equal counts (red),
// for both with different layer counts (yellow).
RgbImage render_difference_picture(const QueryPicture& a, const QueryPicture& b);

// "q03_-y_gripper_s4.png": query order first, so a folder lists in the order tried.
std::string query_picture_name(std::size_t sequence, const std::string& direction, const std::string& body,
                               const std::string& sample_suffix);

}  // namespace visaccess
