#include "visaccess/io/point_cloud.hpp"

// write_ply_points: a binary little-endian PLY of vertices, encoded a block at a time.

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "atomic_file.hpp"

namespace visaccess {
namespace {

// Little-endian bytes of a float, whatever the host's order.
char* put_le(char* out, float value) {
    const auto bits = std::bit_cast<std::uint32_t>(value);
    for (int i = 0; i < 4; ++i) *out++ = static_cast<char>((bits >> (8 * i)) & 0xffu);
    return out;
}

}  // namespace

void write_ply_points(const std::filesystem::path& file, const std::vector<Vec3>& points,
                      const PlyVertexProperties& extras) {
    const std::size_t n = points.size();
    const auto check_size = [&](std::size_t size, const char* what) {
        if (size != 0 && size != n)
            throw std::invalid_argument(std::string("write_ply_points: ") + what + " has " + std::to_string(size) +
                                        " entries for " + std::to_string(n) + " points");
    };
    check_size(extras.size.size(), "size");
    check_size(extras.colour.size(), "colour");
    check_size(extras.level.size(), "level");
    constexpr double kFloatMax = std::numeric_limits<float>::max();
    for (std::size_t i = 0; i < n; ++i)
        if (!(std::abs(points[i].x()) <= kFloatMax && std::abs(points[i].y()) <= kFloatMax &&
              std::abs(points[i].z()) <= kFloatMax))  // false for NaN too
            throw std::invalid_argument("write_ply_points: point " + std::to_string(i) + " is not a finite float");
    for (std::size_t i = 0; i < extras.size.size(); ++i)
        if (!std::isfinite(extras.size[i]))
            throw std::invalid_argument("write_ply_points: size " + std::to_string(i) + " is not finite");

    const bool with_size = !extras.size.empty();
    const bool with_colour = !extras.colour.empty();
    const bool with_level = !extras.level.empty();
    std::string header = "ply\nformat binary_little_endian 1.0\ncomment written by visaccess\n";
    header += "element vertex " + std::to_string(n) + "\n";
    header += "property float x\nproperty float y\nproperty float z\n";
    if (with_size) header += "property float size\n";
    if (with_colour) header += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    if (with_level) header += "property uchar level\n";
    header += "end_header\n";
    const std::size_t record = 12 + (with_size ? 4 : 0) + (with_colour ? 3 : 0) + (with_level ? 1 : 0);

    detail::AtomicFile out(file);
    out.write(header.data(), header.size());
    // Encoded a block at a time: a large cloud never needs a second copy in memory.
    constexpr std::size_t kBlock = 1 << 16;
    std::vector<char> buffer(std::min(n, kBlock) * record);
    for (std::size_t begin = 0; begin < n; begin += kBlock) {
        const std::size_t end = std::min(n, begin + kBlock);
        char* at = buffer.data();
        for (std::size_t i = begin; i < end; ++i) {
            for (Eigen::Index axis = 0; axis < 3; ++axis) at = put_le(at, static_cast<float>(points[i][axis]));
            if (with_size) at = put_le(at, extras.size[i]);
            if (with_colour)
                for (const std::uint8_t c : extras.colour[i]) *at++ = static_cast<char>(c);
            if (with_level) *at++ = static_cast<char>(extras.level[i]);
        }
        out.write(buffer.data(), static_cast<std::size_t>(at - buffer.data()));
    }
    out.commit();
}

}  // namespace visaccess
