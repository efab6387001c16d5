#pragma once
// Internal to the PCD reader (not installed): a PCD header as PCL writes it, parsed and
// checked (fields, sizes, types, counts, WIDTH * HEIGHT = POINTS within the points limit,
// VIEWPOINT, DATA), so that each body decoder starts from numbers it can trust.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "visaccess/core/mesh.hpp"

namespace visaccess::detail {

struct PcdField {
    std::string name;  // "_" is PCL's padding: it may repeat
    std::uint64_t size = 0;
    char type = 0;  // F, I or U
    std::uint64_t count = 1;
};

enum class PcdData { ascii, binary, binary_compressed };

struct PcdHeader {
    std::vector<PcdField> fields;
    std::array<std::size_t, 3> xyz_field{};    // x, y, z among the fields
    std::array<std::uint64_t, 3> xyz_byte{};   // offset within a binary point
    std::array<std::uint64_t, 3> xyz_value{};  // index among an ascii line's values
    std::uint64_t point_size = 0;              // bytes of a binary point, padding included (< 2^40)
    std::uint64_t values_per_point = 0;        // values on an ascii line
    std::uint64_t points = 0;                  // WIDTH * HEIGHT, at most kMaxPoints
    bool organised = false;                    // HEIGHT > 1
    std::optional<Pose> viewpoint;
    PcdData data = PcdData::ascii;
    std::size_t body_offset = 0;  // the byte after the DATA line
    std::size_t body_line = 0;    // the line number after it
};

PcdHeader parse_pcd_header(const std::string& name, std::string_view bytes);

}  // namespace visaccess::detail
