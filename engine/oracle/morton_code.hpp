#pragma once
// Morton (Z-order) codes of points quantised to 21 bits an axis: sorting by them keeps
// triangles near one another together (the environment's chunks, a scanned body's blocks).
#include <algorithm>
#include <cstdint>

#include "visaccess/core/mesh.hpp"

namespace visaccess {

inline constexpr int morton_bits = 21;  // per axis

// The 21 low bits of x spread to every third bit.
constexpr std::uint64_t spread_bits(std::uint64_t x) {
    x &= 0x1fffff;
    x = (x | x << 32) & 0x1f00000000ffffull;
    x = (x | x << 16) & 0x1f0000ff0000ffull;
    x = (x | x << 8) & 0x100f00f00f00f00full;
    x = (x | x << 4) & 0x10c30c30c30c30c3ull;
    x = (x | x << 2) & 0x1249249249249249ull;
    return x;
}

// The code of a point already quantised to [0, 2^21 - 1] an axis.
inline std::uint64_t morton_code(const Vec3& q) {
    return spread_bits(std::uint64_t(q.x())) | spread_bits(std::uint64_t(q.y())) << 1 | spread_bits(std::uint64_t(q.z())) << 2;
}

// The scale that quantises points of `bounds` (relative to its min) to [0, 2^21 - 1].
inline Vec3 morton_scale(const AlignedBox& bounds) {
    return (((1 << morton_bits) - 1) / (bounds.max - bounds.min).cwiseMax(Vec3::Constant(1e-12)).array()).matrix();
}

}  // namespace visaccess
