#pragma once
// Internal to the URDF gripper reader (not installed): the small checks and texts its
// parts share.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>

#include "visaccess/io/yaml_doc.hpp"

namespace visaccess::detail {

inline std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

// A coordinate, size or joint position within the limit on every coordinate.
inline bool finite_within(double v) { return std::isfinite(v) && std::abs(v) <= max_coordinate; }

// A number as a message shows it: %.9g.
inline std::string number_text(double v) {
    char text[64];
    std::snprintf(text, sizeof text, "%.9g", v);
    return text;
}

}  // namespace visaccess::detail
