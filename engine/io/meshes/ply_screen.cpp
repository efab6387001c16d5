#include "mesh_screens.hpp"

// PLY screening: the checks assimp's PLY reader does not make (it hangs or crashes
// without them), made on the file as it is, before assimp reads it.

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace visaccess::detail {
namespace fs = std::filesystem;
namespace {

enum class PlyFormat { ascii, binary_little_endian, binary_big_endian };
enum class PlyType { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

std::optional<PlyType> ply_type(const std::string& name) {
    static const std::pair<const char*, PlyType> names[] = {
        {"char", PlyType::int8},     {"int8", PlyType::int8},       {"uchar", PlyType::uint8},   {"uint8", PlyType::uint8},
        {"short", PlyType::int16},   {"int16", PlyType::int16},     {"ushort", PlyType::uint16}, {"uint16", PlyType::uint16},
        {"int", PlyType::int32},     {"int32", PlyType::int32},     {"uint", PlyType::uint32},   {"uint32", PlyType::uint32},
        {"float", PlyType::float32}, {"float32", PlyType::float32}, {"double", PlyType::float64}, {"float64", PlyType::float64}};
    for (const auto& [n, t] : names)
        if (name == n) return t;
    return std::nullopt;
}

std::size_t ply_size(PlyType t) {
    switch (t) {
        case PlyType::int8: case PlyType::uint8: return 1;
        case PlyType::int16: case PlyType::uint16: return 2;
        case PlyType::int32: case PlyType::uint32: case PlyType::float32: return 4;
        case PlyType::float64: return 8;
    }
    return 0;
}

bool ply_integral(PlyType t) { return t != PlyType::float32 && t != PlyType::float64; }

struct PlyProperty {
    std::string name;
    bool list = false;
    PlyType count_type = PlyType::uint8;  // lists only
    PlyType type = PlyType::float32;      // the value's, or a list item's
};

struct PlyElement {
    std::string name;
    std::uint64_t count = 0;
    std::size_t line = 0;  // of its `element` line
    std::vector<PlyProperty> properties;
    bool is_face = false;           // a face list whose indices are checked
    std::size_t face_property = 0;  // which property holds them
};

constexpr std::size_t ply_header_limit = 64 * 1024;

class PlyScreen {
public:
    PlyScreen(const fs::path& path, std::uint64_t size, const MeshLimits& limits)
        : path_(path), file_(path.string()), size_(size), limits_(limits) {}

    void run() {
        in_.open(path_, std::ios::binary);
        if (!in_) throw InputError({file_, 1, 1}, "cannot read the PLY file");
        read_header();
        if (format_ == PlyFormat::ascii) screen_ascii();
        else screen_binary();
    }

private:
    [[noreturn]] void fail_at(std::size_t line, std::size_t column, const std::string& message) const {
        throw InputError({file_, line, column}, message);
    }

    void read_header() {
        std::string prefix(static_cast<std::size_t>(std::min<std::uint64_t>(size_, ply_header_limit)), '\0');
        in_.read(prefix.data(), static_cast<std::streamsize>(prefix.size()));
        prefix.resize(static_cast<std::size_t>(in_.gcount()));
        std::size_t pos = 0, line = 0;
        bool have_format = false;
        PlyElement* element = nullptr;
        while (true) {
            const std::size_t nl = prefix.find('\n', pos);
            if (nl == std::string::npos)
                fail_at(line + 1, 1, prefix.size() < ply_header_limit
                                         ? std::string("the PLY header ends without an 'end_header' line")
                                         : "the PLY header has no 'end_header' line within its first " +
                                               std::to_string(ply_header_limit) + " bytes (the limit on a PLY header)");
            ++line;
            std::string text = prefix.substr(pos, nl - pos);
            pos = nl + 1;
            if (!text.empty() && text.back() == '\r') text.pop_back();
            std::istringstream words(text);
            std::vector<std::string> w;
            for (std::string s; words >> s;) w.push_back(s);
            if (line == 1) {
                if (w.size() != 1 || w[0] != "ply") fail_at(1, 1, "not a PLY file: its first line must be 'ply'");
                continue;
            }
            if (w.empty()) fail_at(line, 1, "an empty line in the PLY header");
            const std::string& key = w[0];
            if (key == "comment" || key == "obj_info") continue;
            if (key == "end_header") {
                if (w.size() != 1) fail_at(line, 1, "'end_header' must stand alone on its line");
                body_offset_ = pos;
                body_line_ = line + 1;
                break;
            }
            if (key == "format") {
                if (have_format) fail_at(line, 1, "a second 'format' line");
                if (w.size() != 3 || w[2] != "1.0")
                    fail_at(line, 1, "expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
                if (w[1] == "ascii") format_ = PlyFormat::ascii;
                else if (w[1] == "binary_little_endian") format_ = PlyFormat::binary_little_endian;
                else if (w[1] == "binary_big_endian") format_ = PlyFormat::binary_big_endian;
                else fail_at(line, 8, "unknown PLY format '" + shown(w[1]) + "'");
                have_format = true;
                continue;
            }
            if (!have_format) fail_at(line, 1, "the 'format' line must come before '" + shown(key) + "'");
            if (key == "element") {
                if (w.size() != 3) fail_at(line, 1, "expected 'element NAME COUNT'");
                for (const auto& e : elements_)
                    if (e.name == w[1]) fail_at(line, 9, "a second element '" + shown(w[1]) + "'");
                if (w[1] == "tristrips")
                    fail_at(line, 9, "triangle strips ('tristrips') are not supported; write the faces as a 'face' element");
                PlyElement e;
                e.name = w[1];
                e.line = line;
                const auto count = whole_number(w[2]);
                if (!count) fail_at(line, 10 + w[1].size(), "expected a whole number of rows, got '" + shown(w[2]) + "'");
                e.count = *count;
                elements_.push_back(std::move(e));
                element = &elements_.back();
                continue;
            }
            if (key == "property") {
                if (!element) fail_at(line, 1, "a property before any element");
                PlyProperty p;
                if (w.size() == 5 && w[1] == "list") {
                    const auto ct = ply_type(w[2]), it = ply_type(w[3]);
                    if (!ct || !ply_integral(*ct)) fail_at(line, 15, "a list's count type must be an integer type, got '" + shown(w[2]) + "'");
                    if (!it) fail_at(line, 1, "unknown property type '" + shown(w[3]) + "'");
                    p.list = true;
                    p.count_type = *ct;
                    p.type = *it;
                    p.name = w[4];
                } else if (w.size() == 3 && w[1] != "list") {
                    const auto t = ply_type(w[1]);
                    if (!t) fail_at(line, 10, "unknown property type '" + shown(w[1]) + "'");
                    p.type = *t;
                    p.name = w[2];
                } else {
                    fail_at(line, 1, "expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'");
                }
                for (const auto& q : element->properties)
                    if (q.name == p.name) fail_at(line, 1, "a second property '" + shown(p.name) + "' in element '" + shown(element->name) + "'");
                element->properties.push_back(std::move(p));
                continue;
            }
            fail_at(line, 1, "unknown PLY header line '" + shown(text) + "'");
        }
        check_elements();
    }

    static std::optional<std::uint64_t> whole_number(const std::string& s) {
        if (s.empty() || s.size() > 19 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
            return std::nullopt;
        return std::stoull(s);
    }

    // The elements assimp gives a meaning to (vertex, face; also under their plural names).
    void check_elements() {
        const PlyElement* vertex = nullptr;
        for (auto& e : elements_) {
            if (e.name == "vertex" || e.name == "vertices") {
                if (vertex) fail_at(e.line, 9, "a second vertex element '" + e.name + "'");
                vertex = &e;
                for (const char* axis : {"x", "y", "z"}) {
                    const auto p = std::find_if(e.properties.begin(), e.properties.end(), [&](const PlyProperty& q) { return q.name == axis; });
                    if (p == e.properties.end() || p->list)
                        fail_at(e.line, 1, "element '" + e.name + "' has no property " + axis + " (a vertex needs x, y and z)");
                }
            }
            if (e.name == "face" || e.name == "faces") {
                const auto p = std::find_if(e.properties.begin(), e.properties.end(), [](const PlyProperty& q) {
                    return q.name == "vertex_indices" || q.name == "vertex_index";
                });
                if (p == e.properties.end() || !p->list || !ply_integral(p->type))
                    fail_at(e.line, 1, "element '" + e.name + "' has no integer list property vertex_indices");
                e.is_face = true;
                e.face_property = static_cast<std::size_t>(p - e.properties.begin());
                // Every face is at least one triangle: a header declaring more is refused unread.
                if (e.count > limits_.max_triangles)
                    fail_at(e.line, 1, "the file declares " + std::to_string(e.count) + " faces; " + triangle_limit_text(limits_.max_triangles));
            }
        }
        if (!vertex) fail_at(body_line_ - 1, 1, "the PLY header declares no 'vertex' element");
        vertex_count_ = vertex->count;
    }

    void add_face(std::uint64_t row, std::uint64_t n, std::size_t line, std::size_t column, const PlyElement& e,
                  const std::string& where) {
        if (n < 3)
            fail_at(line, column, where + "face " + std::to_string(row) + " of element '" + e.name + "' has " + std::to_string(n) +
                                      " vertex indices; a face needs at least 3");
        triangles_ += n - 2;
        if (triangles_ > limits_.max_triangles)
            fail_at(line, column, where + "more than " + std::to_string(limits_.max_triangles) + " triangles by face " +
                                      std::to_string(row) + " of element '" + e.name + "'; " + triangle_limit_text(limits_.max_triangles));
    }

    void check_index(std::uint64_t row, long double index, std::size_t line, std::size_t column, const PlyElement& e,
                     const std::string& where) const {
        if (index < 0 || index >= static_cast<long double>(vertex_count_))
            fail_at(line, column, where + "face " + std::to_string(row) + " of element '" + e.name + "' names vertex " +
                                      std::to_string(static_cast<long long>(index)) + ", but the file declares " +
                                      std::to_string(vertex_count_) + " vertices (indices 0 to " +
                                      (vertex_count_ ? std::to_string(vertex_count_ - 1) : std::string("none")) + ")");
    }

    // ASCII: one row per line, exactly the values its element declares, each of its type.
    void screen_ascii() {
        in_.clear();
        in_.seekg(static_cast<std::streamoff>(body_offset_));
        std::size_t line = body_line_ - 1;
        std::string text;
        for (const PlyElement& e : elements_) {
            for (std::uint64_t row = 0; row < e.count; ++row) {
                if (!std::getline(in_, text))
                    fail_at(line + 1, 1, "the file ends after " + std::to_string(row) + " of the " + std::to_string(e.count) +
                                             " rows its header declares for element '" + e.name + "' (line " +
                                             std::to_string(e.line) + ")");
                ++line;
                screen_ascii_row(e, row, text, line);
            }
        }
        std::size_t trailing_line = line;
        while (std::getline(in_, text)) {
            ++trailing_line;
            if (text.find_first_not_of(" \t\r") != std::string::npos)
                fail_at(trailing_line, 1, "text after the last row the header declares");
        }
    }

    void screen_ascii_row(const PlyElement& e, std::uint64_t row, const std::string& text, std::size_t line) {
        std::size_t pos = 0;
        std::size_t column = 1;
        const auto next = [&](const char* what) -> std::string_view {
            pos = text.find_first_not_of(" \t\r", pos);
            if (pos == std::string::npos)
                fail_at(line, text.size() + 1, "row " + std::to_string(row) + " of element '" + e.name + "' ends before its " + what);
            const std::size_t end = std::min(text.find_first_of(" \t\r", pos), text.size());
            column = pos + 1;
            const std::string_view token(text.data() + pos, end - pos);
            pos = end;
            return token;
        };
        for (std::size_t k = 0; k < e.properties.size(); ++k) {
            const PlyProperty& p = e.properties[k];
            if (!p.list) {
                ascii_value(next(p.name.c_str()), p.type, line, column);  // checked for its type only
                continue;
            }
            const long double n = ascii_value(next(("count of " + p.name).c_str()), p.count_type, line, column);
            if (n < 0) fail_at(line, column, "a negative list count");
            const auto count = static_cast<std::uint64_t>(n);
            const bool faces = e.is_face && k == e.face_property;
            if (faces) add_face(row, count, line, column, e, "");
            // Each value takes at least two characters: a count beyond the line is refused now,
            // not after a loop of billions of failed reads.
            if (count > text.size()) fail_at(line, column, "a list count of " + std::to_string(count) + " in a line of " +
                                                               std::to_string(text.size()) + " characters");
            for (std::uint64_t i = 0; i < count; ++i) {
                const long double v = ascii_value(next(p.name.c_str()), p.type, line, column);
                if (faces) check_index(row, v, line, column, e, "");
            }
        }
        if (text.find_first_not_of(" \t\r", pos) != std::string::npos)
            fail_at(line, text.find_first_not_of(" \t\r", pos) + 1,
                    "row " + std::to_string(row) + " of element '" + e.name + "' has more values than its header declares");
    }

    long double ascii_value(std::string_view token, PlyType type, std::size_t line, std::size_t column) const {
        const std::string s(token);
        errno = 0;
        char* end = nullptr;
        if (ply_integral(type)) {
            const long long v = std::strtoll(s.c_str(), &end, 10);
            if (end != s.c_str() + s.size() || errno == ERANGE || !in_range(static_cast<long double>(v), type))
                fail_at(line, column, "expected an integer of type " + type_name(type) + ", got '" + shown(s) + "'");
            return static_cast<long double>(v);
        }
        const double v = std::strtod(s.c_str(), &end);
        if (end != s.c_str() + s.size() || s.empty()) fail_at(line, column, "expected a number, got '" + shown(s) + "'");
        return static_cast<long double>(v);
    }

    static bool in_range(long double v, PlyType t) {
        switch (t) {
            case PlyType::int8: return v >= -128 && v <= 127;
            case PlyType::uint8: return v >= 0 && v <= 255;
            case PlyType::int16: return v >= -32768 && v <= 32767;
            case PlyType::uint16: return v >= 0 && v <= 65535;
            case PlyType::int32: return v >= -2147483648.0L && v <= 2147483647.0L;
            case PlyType::uint32: return v >= 0 && v <= 4294967295.0L;
            default: return true;
        }
    }

    static std::string type_name(PlyType t) {
        switch (t) {
            case PlyType::int8: return "char";
            case PlyType::uint8: return "uchar";
            case PlyType::int16: return "short";
            case PlyType::uint16: return "ushort";
            case PlyType::int32: return "int";
            case PlyType::uint32: return "uint";
            case PlyType::float32: return "float";
            case PlyType::float64: return "double";
        }
        return "?";
    }

    // Binary: every row's bytes must be there, and no byte after the last row.
    void screen_binary() {
        in_.clear();
        in_.seekg(static_cast<std::streamoff>(body_offset_));
        offset_ = body_offset_;
        for (const PlyElement& e : elements_) {
            bool fixed = true;
            std::uint64_t row_size = 0;
            for (const auto& p : e.properties) {
                fixed = fixed && !p.list;
                row_size += ply_size(p.type);
            }
            if (fixed) {
                // Rows of a fixed size: checked against the file size without reading them.
                const std::uint64_t left = size_ - offset_;
                if (row_size != 0 && e.count > left / row_size)
                    fail_at(e.line, 1, "element '" + e.name + "' declares " + std::to_string(e.count) + " rows of " +
                                           std::to_string(row_size) + " bytes, but only " + std::to_string(left) +
                                           " bytes follow from byte offset " + std::to_string(offset_) + " (a truncated file?)");
                skip(e.count * row_size);
                continue;
            }
            for (std::uint64_t row = 0; row < e.count; ++row) {
                for (std::size_t k = 0; k < e.properties.size(); ++k) {
                    const PlyProperty& p = e.properties[k];
                    if (!p.list) {
                        need(ply_size(p.type), e, row);
                        skip(ply_size(p.type));
                        continue;
                    }
                    const std::uint64_t at = offset_;
                    need(ply_size(p.count_type), e, row);
                    const long double n = binary_value(p.count_type);
                    if (n < 0) fail_at(e.line, 1, "a negative list count at byte offset " + std::to_string(at));
                    const auto count = static_cast<std::uint64_t>(n);
                    const bool faces = e.is_face && k == e.face_property;
                    const std::string where = "at byte offset " + std::to_string(at) + ": ";
                    if (faces) add_face(row, count, e.line, 1, e, where);
                    need(count * ply_size(p.type), e, row);
                    for (std::uint64_t i = 0; i < count; ++i) {
                        const long double v = binary_value(p.type);
                        if (faces) check_index(row, v, e.line, 1, e, where);
                    }
                }
            }
        }
        if (offset_ != size_)
            fail_at(body_line_ - 1, 1, std::to_string(size_ - offset_) + " bytes follow the last row the header declares (from byte offset " +
                                           std::to_string(offset_) + ")");
    }

    // The next `n` bytes must exist (a list count can ask for up to 4e9 items of 8 bytes).
    void need(std::uint64_t n, const PlyElement& e, std::uint64_t row) const {
        if (n > size_ - offset_)
            fail_at(e.line, 1, "the file ends at byte offset " + std::to_string(size_) + " inside row " + std::to_string(row) +
                                   " of element '" + e.name + "' (a truncated file?)");
    }

    void skip(std::uint64_t n) {
        in_.seekg(static_cast<std::streamoff>(n), std::ios::cur);
        offset_ += n;
    }

    long double binary_value(PlyType t) {
        std::array<unsigned char, 8> b{};
        const std::size_t n = ply_size(t);
        if (!in_.read(reinterpret_cast<char*>(b.data()), static_cast<std::streamsize>(n)))
            fail_at(body_line_ - 1, 1, "cannot read byte offset " + std::to_string(offset_));
        offset_ += n;
        if (format_ == PlyFormat::binary_big_endian) std::reverse(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(n));
        const auto get = [&](auto v) {
            std::memcpy(&v, b.data(), sizeof v);
            return static_cast<long double>(v);
        };
        switch (t) {
            case PlyType::int8: return get(std::int8_t{});
            case PlyType::uint8: return get(std::uint8_t{});
            case PlyType::int16: return get(std::int16_t{});
            case PlyType::uint16: return get(std::uint16_t{});
            case PlyType::int32: return get(std::int32_t{});
            case PlyType::uint32: return get(std::uint32_t{});
            case PlyType::float32: return get(float{});
            case PlyType::float64: return get(double{});
        }
        return 0;
    }

    fs::path path_;
    std::string file_;
    std::uint64_t size_;
    MeshLimits limits_;
    std::ifstream in_;
    PlyFormat format_ = PlyFormat::ascii;
    std::vector<PlyElement> elements_;
    std::uint64_t body_offset_ = 0, offset_ = 0, vertex_count_ = 0, triangles_ = 0;
    std::size_t body_line_ = 0;
};

}  // namespace

void screen_ply_mesh(const fs::path& path, std::uint64_t size, const MeshLimits& limits) { PlyScreen(path, size, limits).run(); }

}  // namespace visaccess::detail
