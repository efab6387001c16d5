#include "cloud_formats.hpp"

// PLY (ascii, binary little and big endian): the vertex element's x y z, every other
// element and property skipped, every count checked against the file's bytes first.

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "cloud_binary.hpp"
#include "cloud_common.hpp"
#include "cloud_text.hpp"

namespace visaccess::detail {
namespace {

std::optional<Scalar> ply_scalar(std::string_view name) {
    if (name == "char" || name == "int8") return Scalar::i8;
    if (name == "uchar" || name == "uint8") return Scalar::u8;
    if (name == "short" || name == "int16") return Scalar::i16;
    if (name == "ushort" || name == "uint16") return Scalar::u16;
    if (name == "int" || name == "int32") return Scalar::i32;
    if (name == "uint" || name == "uint32") return Scalar::u32;
    if (name == "float" || name == "float32") return Scalar::f32;
    if (name == "double" || name == "float64") return Scalar::f64;
    return std::nullopt;
}

struct PlyProperty {
    std::string name;
    Scalar type = Scalar::f32;             // a list's item type
    std::optional<Scalar> list_count;      // set for a list property
    std::size_t line = 0;
};

struct PlyElement {
    std::string name;
    std::uint64_t count = 0;
    std::vector<PlyProperty> properties;
    std::size_t line = 0;
};

enum class PlyFormat { ascii, binary_little_endian, binary_big_endian };

struct PlyHeader {
    PlyFormat format = PlyFormat::ascii;
    std::vector<PlyElement> elements;
    std::size_t vertex_element = 0;
    std::array<std::size_t, 3> xyz{};  // indices of x, y, z in the vertex element's properties
    std::size_t body_offset = 0;
    std::size_t body_line = 0;  // the line after end_header
};

PlyHeader parse_ply_header(const std::string& name, std::string_view bytes) {
    LineReader lines(bytes, 0, 1);
    Line line;
    if (!lines.next(line) || line.text.substr(0, line.text.find_last_not_of(" \t") + 1) != "ply")
        fail_at(name, 1, 1, "not a PLY file: the first line must be 'ply'");

    PlyHeader header;
    bool have_format = false;
    bool ended = false;
    std::unordered_set<std::string> element_names;
    std::unordered_set<std::string> property_names;  // of the element being declared
    std::size_t last_line = 1;
    while (lines.next(line)) {
        last_line = line.number;
        Tokens tokens(line.text);
        Token keyword;
        if (!tokens.next(keyword)) continue;
        std::vector<Token> args;
        for (Token t; tokens.next(t);) args.push_back(t);
        const auto fail_here = [&](std::size_t column, const std::string& message) {
            fail_at(name, line.number, column, message);
        };
        const auto want_args = [&](std::size_t n, const char* usage) {
            if (args.size() != n) fail_here(keyword.column, "expected '" + std::string(usage) + "'");
        };
        if (keyword.text == "comment" || keyword.text == "obj_info") continue;
        if (keyword.text == "end_header") {
            if (!args.empty()) fail_here(args[0].column, "unexpected " + shown(args[0].text) + " after end_header");
            ended = true;
            break;
        }
        if (keyword.text == "format") {
            want_args(2, "format ascii|binary_little_endian|binary_big_endian 1.0");
            if (have_format) fail_here(keyword.column, "a second format line");
            const std::string_view kind = args[0].text;
            if (kind == "ascii") header.format = PlyFormat::ascii;
            else if (kind == "binary_little_endian") header.format = PlyFormat::binary_little_endian;
            else if (kind == "binary_big_endian") header.format = PlyFormat::binary_big_endian;
            else
                fail_here(args[0].column, "unknown PLY format " + shown(kind) +
                                              " (expected ascii, binary_little_endian or binary_big_endian)");
            if (args[1].text != "1.0") fail_here(args[1].column, "unsupported PLY version " + shown(args[1].text) + " (expected 1.0)");
            have_format = true;
        } else if (keyword.text == "element") {
            want_args(2, "element NAME COUNT");
            PlyElement element;
            element.name = std::string(args[0].text);
            element.line = line.number;
            if (!parse_unsigned(args[1].text, element.count))
                fail_here(args[1].column, "bad element count " + shown(args[1].text) + " (expected a non-negative integer)");
            // Sets, not scans: a hostile header of a million names must stay linear.
            if (!element_names.insert(element.name).second)
                fail_here(args[0].column, "a second element " + shown(element.name));
            property_names.clear();
            header.elements.push_back(std::move(element));
        } else if (keyword.text == "property") {
            if (header.elements.empty()) fail_here(keyword.column, "a property before any element");
            PlyProperty property;
            property.line = line.number;
            std::size_t type_arg = 0;
            if (!args.empty() && args[0].text == "list") {
                want_args(4, "property list COUNT_TYPE ITEM_TYPE NAME");
                const auto count_type = ply_scalar(args[1].text);
                if (!count_type) fail_here(args[1].column, "unknown PLY type " + shown(args[1].text));
                if (is_float(*count_type))
                    fail_here(args[1].column, "a list count must have an integer type, not " + shown(args[1].text));
                property.list_count = *count_type;
                type_arg = 2;
            } else {
                want_args(2, "property TYPE NAME");
            }
            const auto type = ply_scalar(args[type_arg].text);
            if (!type) fail_here(args[type_arg].column, "unknown PLY type " + shown(args[type_arg].text));
            property.type = *type;
            property.name = std::string(args[type_arg + 1].text);
            PlyElement& element = header.elements.back();
            if (!property_names.insert(property.name).second)
                fail_here(args[type_arg + 1].column,
                          "a second property " + shown(property.name) + " in element " + shown(element.name));
            element.properties.push_back(std::move(property));
        } else {
            fail_here(keyword.column, "unknown PLY header keyword " + shown(keyword.text));
        }
    }
    if (!ended) fail_at(name, last_line, 1, "the PLY header has no end_header line");
    const std::size_t end_line = line.number;
    if (!have_format) fail_at(name, end_line, 1, "the PLY header has no format line");

    const auto vertex = std::find_if(header.elements.begin(), header.elements.end(),
                                     [](const PlyElement& e) { return e.name == "vertex"; });
    if (vertex == header.elements.end()) fail_at(name, end_line, 1, "the PLY header has no vertex element");
    header.vertex_element = static_cast<std::size_t>(vertex - header.elements.begin());
    constexpr std::array<const char*, 3> kAxes{"x", "y", "z"};
    for (std::size_t axis = 0; axis < 3; ++axis) {
        const auto& props = vertex->properties;
        const auto found = std::find_if(props.begin(), props.end(),
                                        [&](const PlyProperty& p) { return p.name == kAxes[axis]; });
        if (found == props.end())
            fail_at(name, vertex->line, 1, std::string("element vertex has no property ") + kAxes[axis]);
        if (found->list_count || !is_float(found->type))
            fail_at(name, found->line, 1,
                    std::string("property ") + kAxes[axis] + " must be a float or double scalar");
        header.xyz[axis] = static_cast<std::size_t>(found - props.begin());
    }
    if (vertex->count > kMaxPoints)
        fail_at(name, vertex->line, 1,
                "element vertex has " + std::to_string(vertex->count) + " points; " + points_limit_text());
    header.body_offset = lines.offset();
    header.body_line = lines.next_number();
    return header;
}

std::vector<Vec3> read_ply_ascii(const std::string& name, std::string_view bytes, const PlyHeader& header) {
    std::vector<Vec3> points;
    LineReader lines(bytes, header.body_offset, header.body_line);
    for (std::size_t e = 0; e < header.elements.size(); ++e) {
        const PlyElement& element = header.elements[e];
        if (element.properties.empty()) continue;  // its records hold nothing, not even a line
        const bool is_vertex = e == header.vertex_element;
        if (is_vertex) {
            // Each record needs a line of at least two bytes: never reserve past the file.
            const std::uint64_t fits = (bytes.size() - lines.offset()) / 2 + 1;
            reserve_points(points, static_cast<std::size_t>(std::min(element.count, fits)));
        }
        for (std::uint64_t r = 0; r < element.count; ++r) {
            Line line;
            do {
                if (!lines.next(line))
                    fail_at(name, lines.next_number(), 1,
                            "truncated: expected " + std::to_string(element.count) + " " + printable(element.name) +
                                " records, the file ends after " + std::to_string(r));
            } while (is_blank(line.text));
            Tokens tokens(line.text);
            Vec3 point = Vec3::Zero();
            const auto next_value = [&](const PlyProperty& property, Token& token) {
                if (!tokens.next(token))
                    fail_at(name, line.number, tokens.end_column(),
                            printable(element.name) + " " + std::to_string(r) + " has too few values: property " +
                                shown(property.name) + " is missing");
            };
            for (std::size_t p = 0; p < element.properties.size(); ++p) {
                const PlyProperty& property = element.properties[p];
                Token token;
                next_value(property, token);
                if (property.list_count) {
                    std::uint64_t n = 0;
                    if (!parse_unsigned(token.text, n))
                        fail_at(name, line.number, token.column,
                                "bad list count " + shown(token.text) + " for property " + shown(property.name));
                    // Each item is a token of its own: the line's length bounds this loop.
                    for (std::uint64_t i = 0; i < n; ++i) {
                        next_value(property, token);
                        double ignored = 0;
                        if (!parse_double(token.text, ignored))
                            fail_at(name, line.number, token.column,
                                    "bad number " + shown(token.text) + " in list " + shown(property.name));
                    }
                    continue;
                }
                double value = 0;
                if (!parse_double(token.text, value))
                    fail_at(name, line.number, token.column,
                            "bad number " + shown(token.text) + " for property " + shown(property.name));
                if (!is_vertex) continue;
                for (std::size_t axis = 0; axis < 3; ++axis) {
                    if (header.xyz[axis] != p) continue;
                    value = as_stored(value, property.type == Scalar::f32);
                    if (!std::isfinite(value))
                        fail_at(name, line.number, token.column,
                                "vertex " + std::to_string(r) + " has a non-finite " + property.name + " " +
                                    shown(token.text));
                    point[static_cast<Eigen::Index>(axis)] = value;
                }
            }
            if (Token extra; tokens.next(extra))
                fail_at(name, line.number, extra.column,
                        printable(element.name) + " " + std::to_string(r) + " has more values than its " +
                            std::to_string(element.properties.size()) + " properties");
            if (is_vertex) points.push_back(point);
        }
    }
    for (Line line; lines.next(line);)
        if (!is_blank(line.text)) fail_at(name, line.number, 1, "unexpected data after the last element");
    return points;
}

// Decodes points.size() fixed-size vertex records whose x, y and z all have the C++ type T.
template <typename T>
void decode_uniform_vertices(const std::string& name, const unsigned char* records, std::size_t record_size,
                             std::size_t first_offset, const std::array<std::size_t, 3>& offsets, bool swap,
                             std::vector<Vec3>& points) {
    for (std::size_t i = 0; i < points.size(); ++i) {
        const unsigned char* record = records + i * record_size;
        const Vec3 p(static_cast<double>(load<T>(record + offsets[0], swap)),
                     static_cast<double>(load<T>(record + offsets[1], swap)),
                     static_cast<double>(load<T>(record + offsets[2], swap)));
        if (!p.allFinite())
            fail_in_body(name, "vertex " + std::to_string(i) + " at byte offset " +
                                   std::to_string(first_offset + i * record_size) + " has a non-finite coordinate");
        points[i] = p;
    }
}

std::string records_noun(const PlyElement& element) {
    return element.name == "vertex" ? "vertices" : shown(element.name) + " elements";
}

std::vector<Vec3> read_ply_binary(const std::string& name, std::string_view bytes, const PlyHeader& header) {
    const auto* base = reinterpret_cast<const unsigned char*>(bytes.data());
    const std::size_t size = bytes.size();
    const bool swap = (header.format == PlyFormat::binary_big_endian) != host_is_big_endian();
    std::vector<Vec3> points;
    std::size_t pos = header.body_offset;
    for (std::size_t e = 0; e < header.elements.size(); ++e) {
        const PlyElement& element = header.elements[e];
        if (element.properties.empty()) continue;  // zero bytes per record, however many
        const bool is_vertex = e == header.vertex_element;
        std::size_t min_size = 0;  // a record's size, or for lists its size with every list empty
        bool fixed = true;
        for (const PlyProperty& p : element.properties) {
            min_size += scalar_size(p.list_count.value_or(p.type));
            if (p.list_count) fixed = false;
        }
        // Checked before any allocation: a count that cannot fit is never trusted.
        if (element.count > (size - pos) / min_size)
            fail_in_body(name, "truncated: expected " + std::to_string(element.count) + " " + records_noun(element) +
                                   " of " + (fixed ? "" : "at least ") + std::to_string(min_size) +
                                   " bytes from byte offset " + std::to_string(pos) + ", file ends at byte offset " +
                                   std::to_string(size));
        const auto count = static_cast<std::size_t>(element.count);
        std::array<std::size_t, 3> offsets{};  // x, y, z within a record
        if (fixed) {
            if (is_vertex) {
                std::size_t offset = 0;
                for (std::size_t p = 0; p < element.properties.size(); ++p) {
                    for (std::size_t axis = 0; axis < 3; ++axis)
                        if (header.xyz[axis] == p) offsets[axis] = offset;
                    offset += scalar_size(element.properties[p].type);
                }
                const Scalar tx = element.properties[header.xyz[0]].type;
                const Scalar ty = element.properties[header.xyz[1]].type;
                const Scalar tz = element.properties[header.xyz[2]].type;
                reserve_points(points, count);
                points.resize(count);
                if (tx == ty && ty == tz && tx == Scalar::f32)
                    decode_uniform_vertices<float>(name, base + pos, min_size, pos, offsets, swap, points);
                else if (tx == ty && ty == tz)
                    decode_uniform_vertices<double>(name, base + pos, min_size, pos, offsets, swap, points);
                else
                    for (std::size_t i = 0; i < count; ++i) {
                        const unsigned char* record = base + pos + i * min_size;
                        const Vec3 p(load_as_double(record + offsets[0], tx, swap),
                                     load_as_double(record + offsets[1], ty, swap),
                                     load_as_double(record + offsets[2], tz, swap));
                        if (!p.allFinite())
                            fail_in_body(name, "vertex " + std::to_string(i) + " at byte offset " +
                                                   std::to_string(pos + i * min_size) +
                                                   " has a non-finite coordinate");
                        points[i] = p;
                    }
            }
            pos += count * min_size;
            continue;
        }
        // Records with lists: walked one property at a time, every read bounds-checked.
        if (is_vertex) reserve_points(points, count);
        for (std::size_t r = 0; r < count; ++r) {
            const std::size_t record_start = pos;
            const auto truncated = [&]() {
                fail_in_body(name, "truncated: " + printable(element.name) + " " + std::to_string(r) + " at byte offset " +
                                       std::to_string(record_start) + " runs past the end of the file (byte offset " +
                                       std::to_string(size) + ")");
            };
            Vec3 point = Vec3::Zero();
            for (std::size_t p = 0; p < element.properties.size(); ++p) {
                const PlyProperty& property = element.properties[p];
                if (property.list_count) {
                    const std::size_t count_size = scalar_size(*property.list_count);
                    if (size - pos < count_size) truncated();
                    const std::int64_t n = load_count(base + pos, *property.list_count, swap);
                    if (n < 0)
                        fail_in_body(name, "negative list count " + std::to_string(n) + " for property " +
                                               shown(property.name) + " at byte offset " + std::to_string(pos));
                    pos += count_size;
                    // n < 2^32 and items are at most 8 bytes: no overflow in 64 bits.
                    const std::uint64_t list_bytes = static_cast<std::uint64_t>(n) * scalar_size(property.type);
                    if (list_bytes > size - pos) truncated();
                    pos += static_cast<std::size_t>(list_bytes);
                    continue;
                }
                const std::size_t value_size = scalar_size(property.type);
                if (size - pos < value_size) truncated();
                if (is_vertex)
                    for (std::size_t axis = 0; axis < 3; ++axis)
                        if (header.xyz[axis] == p)
                            point[static_cast<Eigen::Index>(axis)] = load_as_double(base + pos, property.type, swap);
                pos += value_size;
            }
            if (is_vertex) {
                if (!point.allFinite())
                    fail_in_body(name, "vertex " + std::to_string(r) + " at byte offset " + std::to_string(record_start) +
                                           " has a non-finite coordinate");
                points.push_back(point);
            }
        }
    }
    if (pos != size)
        fail_in_body(name, std::to_string(size - pos) + " unexpected bytes after the last element, from byte offset " +
                               std::to_string(pos));
    return points;
}

}  // namespace

PointCloud read_ply(const std::string& name, std::string_view bytes) {
    const PlyHeader header = parse_ply_header(name, bytes);
    PointCloud cloud;
    cloud.points = header.format == PlyFormat::ascii ? read_ply_ascii(name, bytes, header)
                                                     : read_ply_binary(name, bytes, header);
    return cloud;
}

}  // namespace visaccess::detail
