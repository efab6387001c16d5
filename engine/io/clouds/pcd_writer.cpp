#include "visaccess/io/point_cloud.hpp"

// write_pcd_points: a PCD of x y z as PCL's PCDWriter writes one (writeASCII, writeBinary,
// writeBinaryCompressed), so that PCL and pcd_reader.cpp read it back.

#include <lzf.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "atomic_file.hpp"
#include "cloud_writing.hpp"

namespace visaccess {
namespace {

// True when every coordinate survives a round trip through float (F 4 loses nothing).
bool all_floats(const std::vector<Vec3>& points) {
    constexpr double kFloatMax = std::numeric_limits<float>::max();
    for (const Vec3& p : points)
        for (Eigen::Index axis = 0; axis < 3; ++axis)
            // The range test first: casting a double beyond float's range is undefined.
            if (!(std::abs(p[axis]) <= kFloatMax) || static_cast<double>(static_cast<float>(p[axis])) != p[axis])
                return false;
    return true;
}

// Little-endian bytes, whatever the host's order (PCL writes the host's: little endian).
template <typename T>
char* put_le(char* out, T value) {
    using Bits = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
    const auto bits = std::bit_cast<Bits>(value);
    for (std::size_t i = 0; i < sizeof(T); ++i) *out++ = static_cast<char>((bits >> (8 * i)) & 0xffu);
    return out;
}

std::string header(const PointCloud& cloud, bool single, const char* data) {
    const std::size_t n = cloud.points.size();
    const Pose viewpoint = cloud.viewpoint.value_or(Pose::Identity());
    const Eigen::Quaterniond q(viewpoint.linear());
    const Vec3 t = viewpoint.translation();
    std::string h = "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\n";
    h += single ? "SIZE 4 4 4\n" : "SIZE 8 8 8\n";
    h += "TYPE F F F\nCOUNT 1 1 1\nWIDTH ";
    h += std::to_string(n);
    h += "\nHEIGHT 1\nVIEWPOINT";
    for (const double v : {t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z()}) {  // PCL's order
        h += ' ';
        detail::append_shortest(h, v);
    }
    h += "\nPOINTS ";
    h += std::to_string(n);
    h += "\nDATA ";
    h += data;
    h += '\n';
    return h;
}

template <typename T>
std::string ascii_body(const std::vector<Vec3>& points) {
    std::string body;
    body.reserve(points.size() * 3 * (sizeof(T) == 4 ? 12 : 20));
    for (const Vec3& p : points) {
        for (Eigen::Index axis = 0; axis < 3; ++axis) {
            if (axis > 0) body += ' ';
            detail::append_shortest(body, static_cast<T>(p[axis]));
        }
        body += '\n';
    }
    return body;
}

// Point by point (x y z x y z ...), or, for binary_compressed, field by field (x x ... y y ... z z ...).
template <typename T>
std::string binary_body(const std::vector<Vec3>& points, bool by_field) {
    const std::size_t n = points.size();
    std::string body(n * 3 * sizeof(T), '\0');
    char* at = body.data();
    if (by_field) {
        for (Eigen::Index axis = 0; axis < 3; ++axis)
            for (const Vec3& p : points) at = put_le(at, static_cast<T>(p[axis]));
    } else {
        for (const Vec3& p : points)
            for (Eigen::Index axis = 0; axis < 3; ++axis) at = put_le(at, static_cast<T>(p[axis]));
    }
    return body;
}

// PCL's body: the LZF stream's size and the uncompressed size (little-endian uint32), then
// the stream; no points, sizes 0 and 0 and no stream.
std::string compressed(const std::filesystem::path& file, const std::string& columns) {
    // PCL refuses what its 32-bit sizes and its 3/2 output buffer cannot hold; so does this.
    if (columns.size() > std::numeric_limits<std::uint32_t>::max() / 3 * 2)
        throw std::invalid_argument("write_pcd_points: " + std::to_string(columns.size()) +
                                    " bytes of points are too many for binary_compressed");
    std::string body(8 + columns.size() + columns.size() / 16 + 64, '\0');  // LZF's worst case, and more
    unsigned int stream = 0;
    if (!columns.empty()) {
        stream = lzf_compress(columns.data(), static_cast<unsigned int>(columns.size()), body.data() + 8,
                              static_cast<unsigned int>(body.size() - 8));
        if (stream == 0) throw std::runtime_error("cannot write point cloud '" + file.string() + "': LZF compression failed");
    }
    put_le(put_le(body.data(), static_cast<std::uint32_t>(stream)), static_cast<std::uint32_t>(columns.size()));
    body.resize(8 + stream);
    return body;
}

}  // namespace

void write_pcd_points(const std::filesystem::path& file, const PointCloud& cloud, PcdEncoding encoding) {
    detail::require_finite("write_pcd_points", cloud.points);
    const bool single = all_floats(cloud.points);
    std::string text;
    switch (encoding) {
        case PcdEncoding::ascii:
            text = header(cloud, single, "ascii") +
                   (single ? ascii_body<float>(cloud.points) : ascii_body<double>(cloud.points));
            break;
        case PcdEncoding::binary:
            text = header(cloud, single, "binary") +
                   (single ? binary_body<float>(cloud.points, false) : binary_body<double>(cloud.points, false));
            break;
        case PcdEncoding::binary_compressed:
            text = header(cloud, single, "binary_compressed") +
                   compressed(file, single ? binary_body<float>(cloud.points, true)
                                           : binary_body<double>(cloud.points, true));
            break;
    }
    detail::AtomicFile out(file);
    out.write(text.data(), text.size());
    out.commit();
}

}  // namespace visaccess
