#include "cloud_formats.hpp"

// PCD bodies (ascii, binary, binary_compressed), as PCL writes them, after the header that
// pcd_header.cpp has checked: x y z picked by name among fields of any SIZE, TYPE and
// COUNT; in an organised cloud (HEIGHT > 1) a non-finite point is skipped.

#include <lzf.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "cloud_binary.hpp"
#include "cloud_common.hpp"
#include "cloud_text.hpp"
#include "pcd_header.hpp"

namespace visaccess::detail {
namespace {

constexpr std::array<const char*, 3> kAxes{"x", "y", "z"};

// Where each coordinate of point i lies: x at start[0] + i * stride[0], and so on.
struct Columns {
    std::array<const unsigned char*, 3> start{};
    std::array<std::size_t, 3> stride{};
    std::array<Scalar, 3> type{};
};

// Decodes `count` points, skipping the non-finite ones of an organised cloud; in an
// unorganised cloud `refuse(i, axis)` is called for the first non-finite coordinate.
template <typename Refuse>
void decode_points(const Columns& c, std::size_t count, bool organised, std::vector<Vec3>& points,
                   const Refuse& refuse) {
    // PCL writes binary PCDs in the host's order, which is little endian everywhere it runs.
    const bool swap = host_is_big_endian();
    reserve_points(points, count);
    for (std::size_t i = 0; i < count; ++i) {
        const Vec3 p(load_as_double(c.start[0] + i * c.stride[0], c.type[0], swap),
                     load_as_double(c.start[1] + i * c.stride[1], c.type[1], swap),
                     load_as_double(c.start[2] + i * c.stride[2], c.type[2], swap));
        if (p.allFinite()) points.push_back(p);
        else if (!organised) {
            std::size_t axis = 0;
            while (std::isfinite(p[static_cast<Eigen::Index>(axis)])) ++axis;
            refuse(i, axis);
        }
    }
}

Scalar coordinate_type(const PcdHeader& header, std::size_t axis) {
    return header.fields[header.xyz_field[axis]].size == 4 ? Scalar::f32 : Scalar::f64;
}

const char* const kUnorganised = " has a non-finite coordinate (in an unorganised cloud, HEIGHT 1)";

// DATA binary: POINTS records of point_size bytes, the fields one after the other, and
// nothing after the last.
void read_binary_body(const std::string& name, std::string_view bytes, const PcdHeader& header,
                      std::vector<Vec3>& points) {
    const std::uint64_t n = header.points;
    const std::uint64_t point_size = header.point_size;
    const std::size_t body = header.body_offset;
    const std::size_t size = bytes.size();
    if (n > (size - body) / point_size)
        fail_in_body(name, "truncated: expected " + std::to_string(n) + " points of " + std::to_string(point_size) +
                               " bytes from byte offset " + std::to_string(body) + ", file ends at byte offset " +
                               std::to_string(size));
    const auto count = static_cast<std::size_t>(n);
    const std::size_t end = body + count * static_cast<std::size_t>(point_size);
    if (end != size)
        fail_in_body(name, std::to_string(size - end) + " unexpected bytes after the last point, from byte offset " +
                               std::to_string(end));
    const auto* base = reinterpret_cast<const unsigned char*>(bytes.data()) + body;
    Columns columns;
    for (std::size_t axis = 0; axis < 3; ++axis) {
        columns.start[axis] = base + header.xyz_byte[axis];
        columns.stride[axis] = static_cast<std::size_t>(point_size);
        columns.type[axis] = coordinate_type(header, axis);
    }
    decode_points(columns, count, header.organised, points, [&](std::size_t i, std::size_t) {
        fail_in_body(name, "point " + std::to_string(i) + " at byte offset " + std::to_string(body + i * point_size) +
                               kUnorganised);
    });
}

// LZF output is at most 88 times its input: a back-reference of 3 bytes copies at most
// 264 (lzf_d.c), a literal run of k + 1 bytes gives k. A larger uncompressed size cannot be
// true, and is refused before it is allocated.
constexpr std::uint64_t kLzfMaxExpansion = 88;

// DATA binary_compressed, as PCL's PCDWriter::writeBinaryCompressed writes it: two
// little-endian uint32, the LZF stream's size and the size it decompresses to, then the
// stream. Decompressed, each field is a column of every point's values (all x, then all y,
// ...: N * SIZE * COUNT bytes), in FIELDS order, padding fields `_` left out (PCL's writer
// drops them, its reader skips them).
//
// Bytes after the stream are ignored, as PCL's reader ignores them (it maps the header, the
// sizes and the stream, and reads nothing else): PCL's writer leaves zeros there (it
// stretches the file before mapping it; its scene clouds end with about 3.9 KB of them).
// For the same reason a cloud of 0 points needs an uncompressed size of 0 and its stream
// (PCL writes none) is not decoded.
void read_compressed_body(const std::string& name, std::string_view bytes, const PcdHeader& header,
                          std::vector<Vec3>& points) {
    const std::size_t size = bytes.size();
    const std::size_t sizes_at = header.body_offset;
    const std::size_t stream_at = sizes_at + 8;
    if (size - sizes_at < 8)
        fail_in_body(name, "truncated: DATA binary_compressed needs 8 bytes (the compressed and the uncompressed "
                           "size) from byte offset " + std::to_string(sizes_at) + ", the file has " +
                               std::to_string(size - sizes_at));
    const auto* file = reinterpret_cast<const unsigned char*>(bytes.data());
    const bool swap = host_is_big_endian();
    const std::uint32_t compressed = load<std::uint32_t>(file + sizes_at, swap);
    const std::uint32_t uncompressed = load<std::uint32_t>(file + sizes_at + 4, swap);
    if (compressed > size - stream_at)
        fail_in_body(name, "truncated: the compressed size at byte offset " + std::to_string(sizes_at) + " is " +
                               std::to_string(compressed) + " bytes, but the file has " +
                               std::to_string(size - stream_at) + " bytes from byte offset " +
                               std::to_string(stream_at));

    // The columns' bytes: the fields but `_`. x y z are among them, so it is at least 12,
    // and with POINTS at most kMaxPoints the size below is bounded before anything is allocated.
    std::uint64_t record = 0;
    for (const PcdField& field : header.fields)
        if (field.name != "_") record += field.size * field.count;
    const std::uint64_t n = header.points;
    const std::string uncompressed_at = "the uncompressed size at byte offset " + std::to_string(sizes_at + 4);
    const std::string records = std::to_string(n) + " points of " + std::to_string(record) +
                                " bytes (the fields but '_')";
    constexpr std::uint64_t kMaxUncompressed = std::numeric_limits<std::uint32_t>::max();
    if (n > 0 && record > kMaxUncompressed / n)
        fail_in_body(name, uncompressed_at + " is " + std::to_string(uncompressed) + " bytes, but " + records +
                               " take more than the " + std::to_string(kMaxUncompressed) +
                               " bytes it can hold");
    if (uncompressed != n * record)
        fail_in_body(name, uncompressed_at + " is " + std::to_string(uncompressed) + " bytes, but " + records +
                               " take " + std::to_string(n * record));
    if (n == 0) return;
    if (uncompressed > kLzfMaxExpansion * compressed)
        fail_in_body(name, "the LZF stream of " + std::to_string(compressed) + " bytes at byte offset " +
                               std::to_string(stream_at) + " cannot decompress to the " +
                               std::to_string(uncompressed) + " bytes of " + uncompressed_at +
                               " (LZF expands at most " + std::to_string(kLzfMaxExpansion) + "-fold)");

    const auto data = std::make_unique_for_overwrite<unsigned char[]>(uncompressed);
    errno = 0;
    const unsigned int decoded = lzf_decompress(file + stream_at, compressed, data.get(), uncompressed);
    if (decoded != uncompressed) {
        const std::string stream = "the LZF stream of " + std::to_string(compressed) + " bytes at byte offset " +
                                   std::to_string(stream_at);
        // lzf_decompress returns 0 on failure: E2BIG, more output than room for it; EINVAL, corrupt.
        if (decoded == 0 && errno != E2BIG) fail_in_body(name, stream + " is corrupt: it does not decompress");
        fail_in_body(name, stream + " decompresses to " +
                               (decoded == 0 ? "more than " : std::to_string(decoded) + " bytes, not ") + "the " +
                               std::to_string(uncompressed) + " bytes of " + uncompressed_at);
    }

    const auto count = static_cast<std::size_t>(n);
    std::array<std::size_t, 3> column_at{};  // where x's, y's and z's column starts in `data`
    std::size_t at = 0;
    for (std::size_t f = 0; f < header.fields.size(); ++f) {
        const PcdField& field = header.fields[f];
        if (field.name == "_") continue;
        for (std::size_t axis = 0; axis < 3; ++axis)
            if (header.xyz_field[axis] == f) column_at[axis] = at;
        at += count * static_cast<std::size_t>(field.size * field.count);
    }
    Columns columns;
    for (std::size_t axis = 0; axis < 3; ++axis) {
        columns.start[axis] = data.get() + column_at[axis];
        columns.stride[axis] = static_cast<std::size_t>(header.fields[header.xyz_field[axis]].size);
        columns.type[axis] = coordinate_type(header, axis);
    }
    decode_points(columns, count, header.organised, points, [&](std::size_t i, std::size_t axis) {
        fail_in_body(name, "point " + std::to_string(i) + kUnorganised + ": its " + kAxes[axis] +
                               " is at byte offset " + std::to_string(column_at[axis] + i * columns.stride[axis]) +
                               " of the data decompressed from byte offset " + std::to_string(stream_at));
    });
}

// DATA ascii: one point per line; every value must be a number, x y z are kept.
void read_ascii_body(const std::string& name, std::string_view bytes, const PcdHeader& header,
                     std::vector<Vec3>& points) {
    const std::uint64_t n = header.points;
    const auto count = static_cast<std::size_t>(n);
    LineReader lines(bytes, header.body_offset, header.body_line);
    const std::uint64_t fits = (bytes.size() - header.body_offset) / 2 + 1;
    reserve_points(points, static_cast<std::size_t>(std::min<std::uint64_t>(n, fits)));
    for (std::size_t i = 0; i < count; ++i) {
        Line line;
        do {
            if (!lines.next(line))
                fail_at(name, lines.next_number(), 1,
                        "truncated: expected " + std::to_string(n) + " points, the file ends after " + std::to_string(i));
        } while (is_blank(line.text));
        Tokens tokens(line.text);
        Vec3 p = Vec3::Zero();
        bool finite = true;
        std::size_t first_bad_column = 0;
        for (std::uint64_t v = 0; v < header.values_per_point; ++v) {
            Token token;
            if (!tokens.next(token))
                fail_at(name, line.number, tokens.end_column(),
                        "point " + std::to_string(i) + " has " + std::to_string(v) + " values, expected " +
                            std::to_string(header.values_per_point));
            double value = 0;
            if (!parse_double(token.text, value))
                fail_at(name, line.number, token.column, "bad number " + shown(token.text));
            for (std::size_t axis = 0; axis < 3; ++axis) {
                if (header.xyz_value[axis] != v) continue;
                value = as_stored(value, coordinate_type(header, axis) == Scalar::f32);
                if (!std::isfinite(value) && finite) {
                    finite = false;
                    first_bad_column = token.column;
                }
                p[static_cast<Eigen::Index>(axis)] = value;
            }
        }
        if (Token extra; tokens.next(extra))
            fail_at(name, line.number, extra.column,
                    "point " + std::to_string(i) + " has more than " + std::to_string(header.values_per_point) +
                        " values");
        if (finite) points.push_back(p);
        else if (!header.organised)
            fail_at(name, line.number, first_bad_column, "point " + std::to_string(i) + kUnorganised);
    }
    for (Line line; lines.next(line);)
        if (!is_blank(line.text)) fail_at(name, line.number, 1, "unexpected data after the last point");
}

}  // namespace

PointCloud read_pcd(const std::string& name, std::string_view bytes) {
    const PcdHeader header = parse_pcd_header(name, bytes);
    PointCloud cloud;
    cloud.viewpoint = header.viewpoint;
    switch (header.data) {
        case PcdData::ascii: read_ascii_body(name, bytes, header, cloud.points); break;
        case PcdData::binary: read_binary_body(name, bytes, header, cloud.points); break;
        case PcdData::binary_compressed: read_compressed_body(name, bytes, header, cloud.points); break;
    }
    return cloud;
}

}  // namespace visaccess::detail
