#include "visaccess/io/point_cloud.hpp"

// Every byte of a cloud file is treated as hostile: the whole file is read into memory once,
// every count is checked against the bytes that are actually there before anything is
// allocated or looped over, and binary records are decoded with memcpy at checked offsets.
//
// Non-finite coordinates are errors, with one exception: in an organised PCD (HEIGHT > 1)
// a point with a non-finite x, y or z is a pixel without a return, and it is skipped, as
// PCL's removeNaNFromPointCloud does (it tests std::isfinite on x, y and z).

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_set>

namespace visaccess {
namespace {

constexpr std::uint64_t kMaxPoints = 50'000'000;

// ---------------------------------------------------------------------------------------
// Reading the file

struct FileBytes {
    std::unique_ptr<char[]> data;
    std::size_t size = 0;
    std::string_view view() const { return {data.get(), size}; }
};

std::string errno_text(int error) { return std::generic_category().message(error); }

// Filling a fresh array of millions of points costs one page fault per 4 KiB page, and on a
// virtual machine each can take 10 us: more than decoding. A hint for transparent huge pages
// on the untouched array cuts that 512-fold; where THP is off it changes nothing.
void advise_huge_pages(const void* data, std::size_t bytes) {
    constexpr std::size_t kHugePage = std::size_t{2} << 20;
    if (bytes < 4 * kHugePage) return;
    const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
    const auto begin = (reinterpret_cast<std::uintptr_t>(data) + page - 1) / page * page;
    const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) / page * page;
    if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

template <typename T>
void reserve_points(std::vector<T>& points, std::size_t count) {
    points.reserve(count);
    advise_huge_pages(points.data(), count * sizeof(T));
}

class FdCloser {
public:
    explicit FdCloser(int fd) : fd_(fd) {}
    ~FdCloser() { ::close(fd_); }
    FdCloser(const FdCloser&) = delete;
    FdCloser& operator=(const FdCloser&) = delete;

private:
    int fd_;
};

FileBytes read_whole_file(const std::filesystem::path& file, const SourceLocation& named_at) {
    const auto fail = [&](const std::string& why) {
        throw InputError(named_at, "cannot read point cloud '" + file.string() + "': " + why);
    };
    // O_NONBLOCK: opening a FIFO must not wait for a writer (it is refused just below).
    const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) fail(errno_text(errno));
    const FdCloser closer(fd);
    struct stat st {};
    if (::fstat(fd, &st) != 0) fail(errno_text(errno));
    if (!S_ISREG(st.st_mode)) fail("not a regular file");
    FileBytes bytes;
    const auto expected = static_cast<std::size_t>(st.st_size);
    try {
        bytes.data = std::make_unique_for_overwrite<char[]>(expected);
    } catch (const std::bad_alloc&) {
        fail("too large to read into memory (" + std::to_string(expected) + " bytes)");
    }
    advise_huge_pages(bytes.data.get(), expected);
    // A file that shrinks while being read gives what was there; one that grows, its old size.
    while (bytes.size < expected) {
        const ssize_t n = ::read(fd, bytes.data.get() + bytes.size, expected - bytes.size);
        if (n < 0) {
            if (errno == EINTR) continue;
            fail(errno_text(errno));
        }
        if (n == 0) break;
        bytes.size += static_cast<std::size_t>(n);
    }
    return bytes;
}

// ---------------------------------------------------------------------------------------
// Text: lines, tokens, numbers

struct Line {
    std::string_view text;  // without the line break (\n or \r\n)
    std::size_t number = 0;
};

class LineReader {
public:
    LineReader(std::string_view bytes, std::size_t offset, std::size_t first_line)
        : bytes_(bytes), pos_(offset), next_number_(first_line) {}

    bool next(Line& line) {
        if (pos_ >= bytes_.size()) return false;
        const std::size_t end = bytes_.find('\n', pos_);
        const std::size_t stop = end == std::string_view::npos ? bytes_.size() : end;
        std::string_view text = bytes_.substr(pos_, stop - pos_);
        if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
        line = {text, next_number_++};
        pos_ = end == std::string_view::npos ? bytes_.size() : end + 1;
        return true;
    }
    std::size_t offset() const { return pos_; }  // the byte after the last line returned
    std::size_t next_number() const { return next_number_; }

private:
    std::string_view bytes_;
    std::size_t pos_;
    std::size_t next_number_;
};

bool is_blank_char(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

struct Token {
    std::string_view text;
    std::size_t column = 0;  // 1-based
};

class Tokens {
public:
    explicit Tokens(std::string_view line) : line_(line) {}
    bool next(Token& token) {
        while (pos_ < line_.size() && is_blank_char(line_[pos_])) ++pos_;
        if (pos_ >= line_.size()) return false;
        const std::size_t start = pos_;
        while (pos_ < line_.size() && !is_blank_char(line_[pos_])) ++pos_;
        token = {line_.substr(start, pos_ - start), start + 1};
        return true;
    }
    // The column just past the last character of the line (where a missing value would be).
    std::size_t end_column() const { return line_.size() + 1; }

private:
    std::string_view line_;
    std::size_t pos_ = 0;
};

bool is_blank(std::string_view line) {
    return std::all_of(line.begin(), line.end(), is_blank_char);
}

// Text from the file as it may appear in a message: printable, not too long.
std::string printable(std::string_view text) {
    constexpr std::size_t kMaxShown = 40;
    std::string out;
    for (std::size_t i = 0; i < text.size() && i < kMaxShown; ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
    }
    if (text.size() > kMaxShown) out += "...";
    return out;
}

std::string shown(std::string_view text) {
    std::string out(1, '\'');  // appended, not "'" + ...: GCC 12 warns falsely (-Wrestrict) on that
    out += printable(text);
    out += '\'';
    return out;
}

// A decimal number, as C's "C" locale writes it (from_chars: no locale, no leading spaces);
// a leading '+' is accepted, as strtod would. nan and inf parse, and are left to the caller.
bool parse_double(std::string_view text, double& value) {
    if (text.size() > 1 && text[0] == '+' && text[1] != '-' && text[1] != '+') text.remove_prefix(1);
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    return ec == std::errc() && ptr == end;
}

bool parse_unsigned(std::string_view text, std::uint64_t& value) {
    if (text.size() > 1 && text[0] == '+') text.remove_prefix(1);
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    return ec == std::errc() && ptr == end;
}

// The value a property of `single` precision holds (a float property keeps float
// precision whichever way the file spells it). Out of float range is infinite, which the
// caller refuses: a plain cast would be undefined behaviour.
double as_stored(double value, bool single) {
    if (!single || !std::isfinite(value)) return value;
    if (std::abs(value) > static_cast<double>(std::numeric_limits<float>::max()))
        return std::copysign(std::numeric_limits<double>::infinity(), value);
    return static_cast<double>(static_cast<float>(value));
}

// ---------------------------------------------------------------------------------------
// Binary scalars

enum class Scalar : std::uint8_t { i8, u8, i16, u16, i32, u32, i64, u64, f32, f64 };

std::size_t scalar_size(Scalar t) {
    switch (t) {
        case Scalar::i8:
        case Scalar::u8: return 1;
        case Scalar::i16:
        case Scalar::u16: return 2;
        case Scalar::i32:
        case Scalar::u32:
        case Scalar::f32: return 4;
        case Scalar::i64:
        case Scalar::u64:
        case Scalar::f64: return 8;
    }
    return 1;
}

bool is_float(Scalar t) { return t == Scalar::f32 || t == Scalar::f64; }

template <typename U>
U byte_swapped(U v) {
    if constexpr (sizeof(U) == 1) return v;
    else if constexpr (sizeof(U) == 2) return static_cast<U>(__builtin_bswap16(v));
    else if constexpr (sizeof(U) == 4) return __builtin_bswap32(v);
    else return __builtin_bswap64(v);
}

template <typename T>
T load(const unsigned char* p, bool swap) {
    using Bits = std::conditional_t<sizeof(T) == 1, std::uint8_t,
                 std::conditional_t<sizeof(T) == 2, std::uint16_t,
                 std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>>>;
    Bits bits;
    std::memcpy(&bits, p, sizeof bits);
    if (swap) bits = byte_swapped(bits);
    return std::bit_cast<T>(bits);
}

double load_as_double(const unsigned char* p, Scalar t, bool swap) {
    switch (t) {
        case Scalar::f32: return static_cast<double>(load<float>(p, swap));
        case Scalar::f64: return load<double>(p, swap);
        default: return 0.0;  // x, y and z are checked to be float or double
    }
}

// A list count: the PLY types are at most 32 bits wide, so int64 holds every value.
std::int64_t load_count(const unsigned char* p, Scalar t, bool swap) {
    switch (t) {
        case Scalar::i8: return load<std::int8_t>(p, swap);
        case Scalar::u8: return load<std::uint8_t>(p, swap);
        case Scalar::i16: return load<std::int16_t>(p, swap);
        case Scalar::u16: return load<std::uint16_t>(p, swap);
        case Scalar::i32: return load<std::int32_t>(p, swap);
        case Scalar::u32: return load<std::uint32_t>(p, swap);
        default: return -1;  // list counts are checked to be PLY integer types
    }
}

bool host_is_big_endian() { return std::endian::native == std::endian::big; }

[[noreturn]] void fail_at(const std::string& file, std::size_t line, std::size_t column,
                          const std::string& message) {
    throw InputError(SourceLocation{file, line, column}, message);
}

// A binary body has no lines: its errors carry line 0 and say the byte offset.
[[noreturn]] void fail_in_body(const std::string& file, const std::string& message) {
    fail_at(file, 0, 0, message);
}

std::string points_limit_text() { return "the limit is " + std::to_string(kMaxPoints) + " points"; }

// ---------------------------------------------------------------------------------------
// PLY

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

PointCloud read_ply(const std::string& name, std::string_view bytes) {
    const PlyHeader header = parse_ply_header(name, bytes);
    PointCloud cloud;
    cloud.points = header.format == PlyFormat::ascii ? read_ply_ascii(name, bytes, header)
                                                     : read_ply_binary(name, bytes, header);
    return cloud;
}

// ---------------------------------------------------------------------------------------
// PCD

struct PcdField {
    std::string name;
    std::uint64_t size = 0;
    char type = 0;  // F, I or U
    std::uint64_t count = 1;
};

struct PcdKeyLine {
    std::vector<Token> values;
    std::size_t line = 0;  // 0: absent
};

PointCloud read_pcd(const std::string& name, std::string_view bytes) {
    LineReader lines(bytes, 0, 1);
    PcdKeyLine version, fields, sizes, types, counts, width, height, points_line, viewpoint, data;
    const std::array<std::pair<std::string_view, PcdKeyLine*>, 10> keys{{{"VERSION", &version},
                                                                         {"FIELDS", &fields},
                                                                         {"SIZE", &sizes},
                                                                         {"TYPE", &types},
                                                                         {"COUNT", &counts},
                                                                         {"WIDTH", &width},
                                                                         {"HEIGHT", &height},
                                                                         {"POINTS", &points_line},
                                                                         {"VIEWPOINT", &viewpoint},
                                                                         {"DATA", &data}}};
    std::size_t last_line = 1;
    for (Line line; !data.line && lines.next(line);) {
        last_line = line.number;
        Tokens tokens(line.text);
        Token keyword;
        if (!tokens.next(keyword) || keyword.text.front() == '#') continue;
        const auto key = std::find_if(keys.begin(), keys.end(), [&](const auto& k) { return k.first == keyword.text; });
        if (key == keys.end()) fail_at(name, line.number, keyword.column, "unknown PCD header line " + shown(keyword.text));
        PcdKeyLine& entry = *key->second;
        if (entry.line) fail_at(name, line.number, keyword.column, "a second " + std::string(key->first) + " line");
        entry.line = line.number;
        for (Token t; tokens.next(t);) entry.values.push_back(t);
        if (entry.values.empty()) fail_at(name, line.number, keyword.column, std::string(key->first) + " has no value");
    }
    if (!data.line) fail_at(name, last_line, 1, "the PCD header has no DATA line");
    for (const auto& [key, entry] : keys)
        if (!entry->line && key != "VERSION" && key != "COUNT" && key != "VIEWPOINT")
            fail_at(name, data.line, 1, "the PCD header has no " + std::string(key) + " line");

    const auto unsigned_value = [&](const PcdKeyLine& entry, const Token& token, const char* what) {
        std::uint64_t v = 0;
        if (!parse_unsigned(token.text, v))
            fail_at(name, entry.line, token.column,
                    std::string("bad ") + what + " " + shown(token.text) + " (expected a non-negative integer)");
        return v;
    };
    const auto single_value = [&](const PcdKeyLine& entry, const char* key) {
        if (entry.values.size() != 1)
            fail_at(name, entry.line, entry.values[1].column, std::string(key) + " takes one value");
        return unsigned_value(entry, entry.values[0], key);
    };

    // Fields: SIZE, TYPE and COUNT give one value per field.
    std::vector<PcdField> layout(fields.values.size());
    const auto check_arity = [&](const PcdKeyLine& entry, const char* key) {
        if (entry.values.size() != layout.size())
            fail_at(name, entry.line, 1,
                    std::string(key) + " has " + std::to_string(entry.values.size()) + " values for " +
                        std::to_string(layout.size()) + " FIELDS");
    };
    check_arity(sizes, "SIZE");
    check_arity(types, "TYPE");
    if (counts.line) check_arity(counts, "COUNT");
    std::uint64_t point_size = 0;
    std::uint64_t values_per_point = 0;
    std::unordered_set<std::string> field_names;
    for (std::size_t f = 0; f < layout.size(); ++f) {
        PcdField& field = layout[f];
        field.name = std::string(fields.values[f].text);
        field.size = unsigned_value(sizes, sizes.values[f], "SIZE");
        const Token& type = types.values[f];
        if (type.text != "F" && type.text != "I" && type.text != "U")
            fail_at(name, types.line, type.column, "bad TYPE " + shown(type.text) + " (expected F, I or U)");
        field.type = type.text[0];
        const bool size_ok = field.type == 'F' ? (field.size == 4 || field.size == 8)
                                               : (field.size == 1 || field.size == 2 || field.size == 4 || field.size == 8);
        if (!size_ok)
            fail_at(name, sizes.line, sizes.values[f].column,
                    "field " + shown(field.name) + " of TYPE " + field.type + " cannot have SIZE " +
                        std::to_string(field.size));
        if (counts.line) {
            field.count = unsigned_value(counts, counts.values[f], "COUNT");
            // The cap keeps every sum below in 64 bits; no real field comes near it.
            if (field.count == 0 || field.count > (std::uint64_t{1} << 32))
                fail_at(name, counts.line, counts.values[f].column,
                        "field " + shown(field.name) + " has COUNT " + std::to_string(field.count) +
                            " (expected 1 to 2^32)");
        }
        if (field.name != "_" && !field_names.insert(field.name).second)  // PCL's padding fields may repeat
            fail_at(name, fields.line, fields.values[f].column, "a second field " + shown(field.name));
        point_size += field.size * field.count;
        values_per_point += field.count;
        if (point_size > (std::uint64_t{1} << 40))
            fail_at(name, counts.line ? counts.line : sizes.line, 1, "the fields add up to an absurd point size");
    }
    std::array<std::size_t, 3> xyz_field{};
    std::array<std::uint64_t, 3> xyz_byte{};   // offset within a binary point
    std::array<std::uint64_t, 3> xyz_value{};  // index among an ascii line's values
    constexpr std::array<const char*, 3> kAxes{"x", "y", "z"};
    for (std::size_t axis = 0; axis < 3; ++axis) {
        std::uint64_t byte = 0, value = 0;
        std::size_t f = 0;
        for (; f < layout.size() && layout[f].name != kAxes[axis]; ++f) {
            byte += layout[f].size * layout[f].count;
            value += layout[f].count;
        }
        if (f == layout.size()) fail_at(name, fields.line, 1, std::string("the PCD has no field ") + kAxes[axis]);
        if (layout[f].type != 'F' || layout[f].count != 1)
            fail_at(name, types.line, types.values[f].column,
                    std::string("field ") + kAxes[axis] + " must be TYPE F with COUNT 1");
        xyz_field[axis] = f;
        xyz_byte[axis] = byte;
        xyz_value[axis] = value;
    }

    const std::uint64_t w = single_value(width, "WIDTH");
    const std::uint64_t h = single_value(height, "HEIGHT");
    const std::uint64_t n = single_value(points_line, "POINTS");
    if (n > kMaxPoints)
        fail_at(name, points_line.line, points_line.values[0].column,
                "POINTS " + std::to_string(n) + " is too many; " + points_limit_text());
    if ((h != 0 && w > n / h) || w * h != n)  // the first test keeps w * h from overflowing
        fail_at(name, points_line.line, points_line.values[0].column,
                "WIDTH " + std::to_string(w) + " * HEIGHT " + std::to_string(h) + " does not match POINTS " +
                    std::to_string(n));
    const bool organised = h > 1;

    PointCloud cloud;
    if (viewpoint.line) {
        if (viewpoint.values.size() != 7)
            fail_at(name, viewpoint.line, 1, "VIEWPOINT takes 7 values: tx ty tz qw qx qy qz");
        std::array<double, 7> v{};
        for (std::size_t i = 0; i < 7; ++i)
            if (!parse_double(viewpoint.values[i].text, v[i]) || !std::isfinite(v[i]))
                fail_at(name, viewpoint.line, viewpoint.values[i].column,
                        "bad VIEWPOINT value " + shown(viewpoint.values[i].text));
        Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);  // PCL's order: qw qx qy qz
        if (!(q.norm() > 1e-9)) fail_at(name, viewpoint.line, 1, "the VIEWPOINT rotation is a zero quaternion");
        q.normalize();
        Pose pose = Pose::Identity();
        pose.linear() = q.toRotationMatrix();
        pose.translation() = Vec3(v[0], v[1], v[2]);
        cloud.viewpoint = pose;
    }

    const std::string_view encoding = data.values[0].text;
    if (data.values.size() != 1) fail_at(name, data.line, data.values[1].column, "DATA takes one value");
    if (encoding == "binary_compressed")
        fail_at(name, data.line, data.values[0].column,
                "DATA binary_compressed is not supported; save the cloud as DATA binary or ascii");
    if (encoding != "ascii" && encoding != "binary")
        fail_at(name, data.line, data.values[0].column, "unknown DATA " + shown(encoding) + " (expected ascii or binary)");

    const auto count = static_cast<std::size_t>(n);
    const std::size_t body = lines.offset();
    if (encoding == "binary") {
        const std::size_t size = bytes.size();
        if (n > (size - body) / point_size)
            fail_in_body(name, "truncated: expected " + std::to_string(n) + " points of " + std::to_string(point_size) +
                                   " bytes from byte offset " + std::to_string(body) + ", file ends at byte offset " +
                                   std::to_string(size));
        const std::size_t end = body + count * static_cast<std::size_t>(point_size);
        if (end != size)
            fail_in_body(name, std::to_string(size - end) + " unexpected bytes after the last point, from byte offset " +
                                   std::to_string(end));
        // PCL writes binary PCDs in the host's order, which is little endian everywhere it runs.
        const bool swap = host_is_big_endian();
        const auto* base = reinterpret_cast<const unsigned char*>(bytes.data()) + body;
        std::array<Scalar, 3> type{};
        for (std::size_t axis = 0; axis < 3; ++axis)
            type[axis] = layout[xyz_field[axis]].size == 4 ? Scalar::f32 : Scalar::f64;
        reserve_points(cloud.points, count);
        for (std::size_t i = 0; i < count; ++i) {
            const unsigned char* point = base + i * point_size;
            const Vec3 p(load_as_double(point + xyz_byte[0], type[0], swap),
                         load_as_double(point + xyz_byte[1], type[1], swap),
                         load_as_double(point + xyz_byte[2], type[2], swap));
            if (p.allFinite()) cloud.points.push_back(p);
            else if (!organised)
                fail_in_body(name, "point " + std::to_string(i) + " at byte offset " +
                                       std::to_string(body + i * point_size) +
                                       " has a non-finite coordinate (in an unorganised cloud, HEIGHT 1)");
        }
        return cloud;
    }

    // ascii: one point per line; every value must be a number, x y z are kept.
    const std::uint64_t fits = (bytes.size() - body) / 2 + 1;
    reserve_points(cloud.points, static_cast<std::size_t>(std::min<std::uint64_t>(n, fits)));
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
        for (std::uint64_t v = 0; v < values_per_point; ++v) {
            Token token;
            if (!tokens.next(token))
                fail_at(name, line.number, tokens.end_column(),
                        "point " + std::to_string(i) + " has " + std::to_string(v) + " values, expected " +
                            std::to_string(values_per_point));
            double value = 0;
            if (!parse_double(token.text, value))
                fail_at(name, line.number, token.column, "bad number " + shown(token.text));
            for (std::size_t axis = 0; axis < 3; ++axis) {
                if (xyz_value[axis] != v) continue;
                value = as_stored(value, layout[xyz_field[axis]].size == 4);
                if (!std::isfinite(value) && finite) {
                    finite = false;
                    first_bad_column = token.column;
                }
                p[static_cast<Eigen::Index>(axis)] = value;
            }
        }
        if (Token extra; tokens.next(extra))
            fail_at(name, line.number, extra.column,
                    "point " + std::to_string(i) + " has more than " + std::to_string(values_per_point) + " values");
        if (finite) cloud.points.push_back(p);
        else if (!organised)
            fail_at(name, line.number, first_bad_column,
                    "point " + std::to_string(i) + " has a non-finite coordinate (in an unorganised cloud, HEIGHT 1)");
    }
    for (Line line; lines.next(line);)
        if (!is_blank(line.text)) fail_at(name, line.number, 1, "unexpected data after the last point");
    return cloud;
}

// ---------------------------------------------------------------------------------------
// XYZ text

PointCloud read_xyz(const std::string& name, std::string_view bytes) {
    PointCloud cloud;
    // Each point takes at least "0 0 0\n": never reserve past what the file can hold.
    reserve_points(cloud.points, std::min<std::size_t>(bytes.size() / 6 + 1, kMaxPoints));
    LineReader lines(bytes, 0, 1);
    for (Line line; lines.next(line);) {
        Tokens tokens(line.text);
        Token first;
        if (!tokens.next(first) || first.text.front() == '#') continue;
        if (cloud.points.size() == kMaxPoints)
            fail_at(name, line.number, 1, "more than " + std::to_string(kMaxPoints) + " points; " + points_limit_text());
        Vec3 p;
        Token token = first;
        constexpr std::array<const char*, 3> kAxes{"x", "y", "z"};
        for (std::size_t axis = 0; axis < 3; ++axis) {
            if (axis > 0 && !tokens.next(token))
                fail_at(name, line.number, tokens.end_column(),
                        std::string("expected x y z, but ") + kAxes[axis] + " is missing");
            double value = 0;
            if (!parse_double(token.text, value))
                fail_at(name, line.number, token.column, std::string("bad number ") + shown(token.text) + " for " + kAxes[axis]);
            if (!std::isfinite(value))
                fail_at(name, line.number, token.column, std::string("non-finite ") + kAxes[axis] + " " + shown(token.text));
            p[static_cast<Eigen::Index>(axis)] = value;
        }
        cloud.points.push_back(p);
    }
    return cloud;
}

std::string lowercase(std::string s) {
    for (char& c : s)
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return s;
}

// ---------------------------------------------------------------------------------------
// Writing

// A file written beside its target and renamed over it, so a reader sees the old file or the
// whole new one, never a part. Removed on every path that does not commit.
class AtomicFile {
public:
    explicit AtomicFile(const std::filesystem::path& target) : target_(target) {
        const std::filesystem::path folder = target.parent_path();
        static std::atomic<std::uint64_t> serial{0};
        std::uint64_t seed = static_cast<std::uint64_t>(::getpid()) << 32;
        seed ^= static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
        try {
            seed ^= static_cast<std::uint64_t>(std::random_device{}()) << 16;
        } catch (const std::exception&) {
            // No entropy source: the pid, the clock and the serial still make names unique here.
        }
        std::mt19937_64 random(seed + serial.fetch_add(1));
        for (int attempt = 0; attempt < 100; ++attempt) {
            char suffix[17];
            std::snprintf(suffix, sizeof suffix, "%016llx", static_cast<unsigned long long>(random()));
            std::string temp_name = ".";  // hidden, and never matching the target's extension
            temp_name += target.filename().string();
            temp_name += '.';
            temp_name += suffix;
            temp_name += ".tmp";
            temp_ = folder / temp_name;
            // O_EXCL: never write into a file someone else created; mode 0666 less the umask, as any new file.
            fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
            if (fd_ >= 0) return;
            if (errno != EEXIST) fail("cannot create a temporary file in the target's folder");
        }
        fail("cannot find an unused temporary file name in the target's folder");
    }
    ~AtomicFile() {
        if (fd_ >= 0) ::close(fd_);
        if (!committed_) ::unlink(temp_.c_str());
    }
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    void write(const char* data, std::size_t size) {
        while (size > 0) {
            const ssize_t n = ::write(fd_, data, size);
            if (n < 0) {
                if (errno == EINTR) continue;
                fail("write failed");
            }
            data += n;
            size -= static_cast<std::size_t>(n);
        }
    }

    void commit() {
        if (::fsync(fd_) != 0) fail("fsync failed");
        const int fd = fd_;
        fd_ = -1;
        if (::close(fd) != 0) fail("close failed");
        if (::rename(temp_.c_str(), target_.c_str()) != 0) fail("cannot rename the temporary file over it");
        committed_ = true;
        // Make the rename itself durable; a folder that cannot be synced changes nothing above.
        const std::filesystem::path folder = target_.parent_path().empty() ? "." : target_.parent_path();
        const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        if (dir >= 0) {
            ::fsync(dir);
            ::close(dir);
        }
    }

private:
    [[noreturn]] void fail(const std::string& what) {
        const int error = errno;
        throw std::runtime_error("cannot write point cloud '" + target_.string() + "': " + what + ": " +
                                 errno_text(error));
    }
    std::filesystem::path target_;
    std::filesystem::path temp_;
    int fd_ = -1;
    bool committed_ = false;  // the temporary exists from the constructor's return until then
};

// Little-endian bytes of a float, whatever the host's order.
char* put_le(char* out, float value) {
    const auto bits = std::bit_cast<std::uint32_t>(value);
    for (int i = 0; i < 4; ++i) *out++ = static_cast<char>((bits >> (8 * i)) & 0xffu);
    return out;
}

}  // namespace

PointCloud read_point_cloud(const std::filesystem::path& file, const SourceLocation& named_at) {
    const std::string extension = lowercase(file.extension().string());
    if (extension != ".ply" && extension != ".pcd" && extension != ".xyz")
        throw InputError(named_at, "point cloud '" + file.string() + "' has " +
                                       (extension.empty() ? std::string("no extension")
                                                          : "an unknown extension " + shown(extension)) +
                                       " (expected .ply, .pcd or .xyz)");
    const FileBytes bytes = read_whole_file(file, named_at);
    const std::string name = file.string();
    if (extension == ".ply") return read_ply(name, bytes.view());
    if (extension == ".pcd") return read_pcd(name, bytes.view());
    return read_xyz(name, bytes.view());
}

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

    AtomicFile out(file);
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
