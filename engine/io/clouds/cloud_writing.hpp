#pragma once
// Internal to the cloud writers (not installed): what the PCD and XYZ writers share.
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "visaccess/core/mesh.hpp"

namespace visaccess::detail {

// The shortest decimal that reads back as the same value (to_chars: no locale).
template <typename T>
void append_shortest(std::string& out, T value) {
    char text[32];
    const auto [end, ec] = std::to_chars(text, text + sizeof text, value);
    if (ec != std::errc()) throw std::logic_error("to_chars failed on a finite value");
    out.append(text, end);
}

inline void require_finite(const char* writer, const std::vector<Vec3>& points) {
    for (std::size_t i = 0; i < points.size(); ++i)
        if (!points[i].allFinite())
            throw std::invalid_argument(std::string(writer) + ": point " + std::to_string(i) + " is not finite");
}

}  // namespace visaccess::detail
