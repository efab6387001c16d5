#include "visaccess/io/mesh_file.hpp"

#include <assimp/cimport.h>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "visaccess/core/system_library.hpp"

namespace visaccess {
namespace fs = std::filesystem;

std::uint64_t limit_from_environment(const char* variable, std::uint64_t fallback) {
    const char* value = std::getenv(variable);
    if (!value || !*value) return fallback;
    errno = 0;
    char* end = nullptr;
    const unsigned long long v = std::strtoull(value, &end, 10);
    // strtoull accepts "-1" (as a huge number) and leading blanks: only digits are a limit.
    const bool digits = std::all_of(value, value + std::strlen(value), [](char c) { return c >= '0' && c <= '9'; });
    if (!digits || *end || errno == ERANGE || v == 0)
        throw UsageError(std::string(variable) + " must be a whole number above zero, got '" + shown(value) + "'");
    return v;
}

namespace {

// assimp's C API, from libassimp opened at run time (core/system_library.hpp): its loading
// (about 9 ms, for its 42k relocations) is paid by the scenes that name mesh files, not by
// every visaccess process. The C API wraps the same Importer as the C++ one.
[[noreturn]] void no_assimp(const std::string& message) { throw std::runtime_error(message); }

struct AssimpApi {
    SystemLibrary library{"mesh files", "libassimp.so.5", "VISACCESS_ASSIMP_LIBRARY", "install libassimp5", no_assimp};
    decltype(&aiImportFileExWithProperties) import_file = library.function<decltype(import_file)>("aiImportFileExWithProperties");
    decltype(&aiApplyPostProcessing) apply_post_processing =
        library.function<decltype(apply_post_processing)>("aiApplyPostProcessing");
    decltype(&aiReleaseImport) release_import = library.function<decltype(release_import)>("aiReleaseImport");
    decltype(&aiGetErrorString) get_error_string = library.function<decltype(get_error_string)>("aiGetErrorString");
    decltype(&aiCreatePropertyStore) create_property_store =
        library.function<decltype(create_property_store)>("aiCreatePropertyStore");
    decltype(&aiReleasePropertyStore) release_property_store =
        library.function<decltype(release_property_store)>("aiReleasePropertyStore");
    decltype(&aiSetImportPropertyInteger) set_import_property_integer =
        library.function<decltype(set_import_property_integer)>("aiSetImportPropertyInteger");
};

const AssimpApi& assimp() {
    static const AssimpApi api;  // a throw leaves it unmade: the next call tries again
    return api;
}

// An imported scene, released however the reading ends. A failed post-processing step
// releases the scene itself (aiApplyPostProcessing), which is then no longer held.
class ImportedScene {
public:
    ImportedScene(const AssimpApi& ai, const aiScene* scene) : ai_(ai), scene_(scene) {}
    ImportedScene(const ImportedScene&) = delete;
    ImportedScene& operator=(const ImportedScene&) = delete;
    ~ImportedScene() {
        if (scene_) ai_.release_import(scene_);
    }
    const aiScene* get() const { return scene_; }
    const aiScene* post_process(unsigned flags) { return scene_ = ai_.apply_post_processing(scene_, flags); }

private:
    const AssimpApi& ai_;
    const aiScene* scene_;
};

std::string bytes_text(std::uint64_t bytes) {
    std::string text = std::to_string(bytes) + " bytes";
    if (bytes >= (1u << 20)) {
        std::ostringstream s;
        s << " (" << static_cast<double>(bytes) / (1u << 20) << " MiB)";
        text += s.str();
    }
    return text;
}

std::string triangle_limit_text(std::uint64_t limit) {
    return "the limit is " + std::to_string(limit) + " triangles (raise it with the environment variable VISACCESS_MAX_TRIANGLES)";
}

// ---------------------------------------------------------------------------------------
// PLY screening: the checks assimp's PLY reader does not make (it hangs or crashes
// without them), made on the file as it is, before assimp reads it.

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


// ---------------------------------------------------------------------------------------
// STL screening. A binary STL is exactly 84 + 50 * (its declared triangles) bytes, as
// assimp decides; anything else is ASCII, and assimp 5.2 leaks the meshes it has read when
// an ASCII file then turns out bad ("Invalid number of vertices", "no data loaded"): the
// grammar is checked here first, strictly, so that assimp only ever reads a good one.
//   solid [name]  { facet normal X Y Z  outer loop  vertex X Y Z (3 times)  endloop  endfacet }+  endsolid [name]
// (one or more solids, whitespace between the tokens, nothing after the last).

class StlScreen {
public:
    StlScreen(const fs::path& path, std::uint64_t size, const MeshLimits& limits)
        : file_(path.string()), size_(size), limits_(limits) {
        std::ifstream in(path, std::ios::binary);
        if (!in) throw InputError({file_, 1, 1}, "cannot read the STL file");
        text_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }

    void run() {
        std::uint32_t count = 0;
        if (size_ >= 84) {
            std::memcpy(&count, text_.data() + 80, 4);  // little endian, as the format says
            if (84 + 50 * std::uint64_t{count} == size_) {
                if (count > limits_.max_triangles)
                    throw InputError({file_, 1, 1}, "the binary STL holds " + std::to_string(count) + " triangles; " +
                                                        triangle_limit_text(limits_.max_triangles));
                return;  // binary, of exactly the size its count says: assimp reads it safely
            }
        }
        skip_space();
        if (text_.compare(pos_, 5, "solid") != 0)
            fail("not an STL file: not ASCII (it does not start with 'solid') and not binary (" + std::to_string(size_) + " bytes" +
                 (size_ >= 84 ? ", where its " + std::to_string(count) + " triangles need " + std::to_string(84 + 50 * std::uint64_t{count})
                              : std::string(", less than a binary header")) + ")");
        std::uint64_t triangles = 0;
        while (pos_ < text_.size()) {
            expect("solid");
            skip_line();  // the solid's name
            std::uint64_t facets = 0;
            while (true) {
                const std::string word = next_word("'facet' or 'endsolid'");
                if (word == "endsolid") break;
                if (word != "facet") fail_at_word("expected 'facet' or 'endsolid', got '" + shown(word) + "'");
                expect("normal");
                for (int k = 0; k < 3; ++k) number();
                expect("outer");
                expect("loop");
                for (int v = 0; v < 3; ++v) {
                    expect("vertex");
                    for (int k = 0; k < 3; ++k) number();
                }
                expect("endloop");
                expect("endfacet");
                ++facets;
                if (++triangles > limits_.max_triangles)
                    fail_at_word("more than " + std::to_string(limits_.max_triangles) + " facets; " + triangle_limit_text(limits_.max_triangles));
            }
            if (facets == 0) fail_at_word("a solid without facets");
            skip_line();  // the name after endsolid
            skip_space();
        }
    }

private:
    [[noreturn]] void fail(const std::string& message) const { throw InputError({file_, line_, column()}, message); }
    [[noreturn]] void fail_at_word(const std::string& message) const {
        throw InputError({file_, word_line_, word_column_}, message);
    }
    std::size_t column() const { return pos_ - line_start_ + 1; }

    static bool space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

    void skip_space() {
        for (; pos_ < text_.size() && space(text_[pos_]); ++pos_)
            if (text_[pos_] == '\n') ++line_, line_start_ = pos_ + 1;
    }
    void skip_line() {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    }

    std::string next_word(const char* what) {
        skip_space();
        if (pos_ >= text_.size()) fail(std::string("the file ends where ") + what + " should follow");
        word_line_ = line_;
        word_column_ = column();
        const std::size_t start = pos_;
        while (pos_ < text_.size() && !space(text_[pos_])) ++pos_;
        return text_.substr(start, pos_ - start);
    }

    void expect(const char* keyword) {
        const std::string word = next_word(keyword);
        if (word != keyword) fail_at_word(std::string("expected '") + keyword + "', got '" + shown(word) + "'");
    }

    void number() {
        const std::string word = next_word("a number");
        char* end = nullptr;
        std::strtod(word.c_str(), &end);
        if (end != word.c_str() + word.size()) fail_at_word("expected a number, got '" + shown(word) + "'");
    }

    std::string file_;
    std::uint64_t size_;
    MeshLimits limits_;
    std::string text_;
    std::size_t pos_ = 0, line_ = 1, line_start_ = 0, word_line_ = 1, word_column_ = 1;
};

// ---------------------------------------------------------------------------------------
// OBJ screening. assimp 5.2's OBJ importer builds its meshes and only then finds a face
// naming a vertex that does not exist ("OBJ: vertex index out of range"), and never frees
// the meshes it built. Every index of every face, line and point statement is checked here
// against what the file has declared before it, in a grammar strict enough that assimp's
// reading of the line (atoi, digit by digit) cannot differ from this one:
//   v X Y Z [W | R G B]     (3, 4 or 6 decimal numbers; counted only from the first column)
//   vt ..., vn ...          (counted from the first column)
//   f|l|p I[/[I]/I] ...     (I: 1 to the count so far, or -1 to -count: relative)
// Lines end at \n, \r, \f or NUL, as assimp's do; a backslash continuation is refused.

class ObjScreen {
public:
    ObjScreen(const fs::path& path, const MeshLimits& limits) : file_(path.string()), limits_(limits) {
        std::ifstream in(path, std::ios::binary);
        if (!in) throw InputError({file_, 1, 1}, "cannot read the OBJ file");
        text_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }

    void run() {
        std::size_t start = 0;
        while (start <= text_.size()) {
            std::size_t end = start;
            while (end < text_.size() && !line_end(text_[end])) ++end;
            if (end > start && text_[end - 1] == '\\')
                fail_at(end - start, "a line continued with '\\' is not supported; join the line");
            screen_line(std::string_view(text_).substr(start, end - start));
            if (text_[end] == '\n' || end >= text_.size()) ++line_;  // \r\n, \f, NUL: one line, as an editor counts
            start = end + 1;
        }
    }

private:
    [[noreturn]] void fail_at(std::size_t column, const std::string& message) const {
        throw InputError({file_, line_, column}, message);
    }
    static bool line_end(char c) { return c == '\n' || c == '\r' || c == '\f' || c == '\0'; }
    static bool blank(char c) { return c == ' ' || c == '\t'; }

    // The words of a line after its first, with their columns.
    static std::vector<std::pair<std::string_view, std::size_t>> words_after_first(std::string_view line, std::size_t from) {
        std::vector<std::pair<std::string_view, std::size_t>> words;
        std::size_t pos = from;
        while (pos < line.size() && !blank(line[pos])) ++pos;  // the statement's own word
        while (true) {
            while (pos < line.size() && blank(line[pos])) ++pos;
            if (pos >= line.size()) return words;
            const std::size_t start = pos;
            while (pos < line.size() && !blank(line[pos])) ++pos;
            words.emplace_back(line.substr(start, pos - start), start + 1);
        }
    }

    void screen_line(std::string_view line) {
        if (line.size() >= 2 && line[0] == 'v' && blank(line[1])) return vertex(line);
        if (line.size() >= 3 && line[0] == 'v' && (line[1] == 't' || line[1] == 'n') && blank(line[2])) {
            ++(line[1] == 't' ? texture_coordinates_ : normals_);
            return;
        }
        std::size_t first = 0;
        while (first < line.size() && blank(line[first])) ++first;
        if (first < line.size() && (line[first] == 'f' || line[first] == 'l' || line[first] == 'p')) face(line, first);
    }

    void vertex(std::string_view line) {
        const auto words = words_after_first(line, 0);
        for (const auto& [word, column] : words)
            if (!decimal_number(word)) fail_at(column, "expected a decimal number in a vertex, got '" + shown(std::string(word)) + "'");
        if (words.size() != 3 && words.size() != 4 && words.size() != 6)
            fail_at(1, "a vertex has " + std::to_string(words.size()) + " numbers; it needs 3 (x y z), 4 (x y z w) or 6 (x y z r g b)");
        ++vertices_;
    }

    // A number as assimp counts one (a digit or a sign first), and as strtod reads it whole.
    static bool decimal_number(std::string_view word) {
        if (word.empty() || !(std::isdigit(static_cast<unsigned char>(word[0])) || word[0] == '-' || word[0] == '+')) return false;
        if (word.find_first_not_of("0123456789+-.eE") != std::string_view::npos) return false;
        const std::string s(word);
        char* end = nullptr;
        std::strtod(s.c_str(), &end);
        return end == s.c_str() + s.size();
    }

    void face(std::string_view line, std::size_t first) {
        const char kind = line[first];
        const auto words = words_after_first(line, first);
        const std::size_t needed = kind == 'f' ? 3 : kind == 'l' ? 2 : 1;
        const char* what = kind == 'f' ? "a face" : kind == 'l' ? "a line" : "a point statement";
        if (words.size() < needed)
            fail_at(first + 1, std::string(what) + " with " + std::to_string(words.size()) + " vertices; it needs at least " +
                                   std::to_string(needed));
        for (const auto& [word, column] : words) corner(word, column);
        if (kind == 'f') {
            triangles_ += words.size() - 2;
            if (triangles_ > limits_.max_triangles)
                fail_at(first + 1, "more than " + std::to_string(limits_.max_triangles) + " triangles by this face; " +
                                       triangle_limit_text(limits_.max_triangles));
        }
    }

    // One corner: v, v/t, v/t/n or v//n.
    void corner(std::string_view word, std::size_t column) {
        const std::uint64_t counts[] = {vertices_, texture_coordinates_, normals_};
        std::size_t part = 0, pos = 0;
        while (true) {
            const std::size_t slash = std::min(word.find('/', pos), word.size());
            const std::string_view index = word.substr(pos, slash - pos);
            const bool optional_texture = part == 1 && index.empty() && slash < word.size();  // v//n
            if (part > 2 || (!optional_texture && !whole_index(index)))
                fail_at(column, "expected a corner 'v', 'v/t', 'v/t/n' or 'v//n' of indices (1 and up, or -1 and down), got '" +
                                    shown(std::string(word)) + "'");
            if (!optional_texture) check_index(index, counts[part], part, word, column);
            if (slash == word.size()) break;
            pos = slash + 1;
            ++part;
        }
    }

    // -?[1-9][0-9]*: no sign but '-', no leading zero (assimp would read its digits twice).
    static bool whole_index(std::string_view s) {
        if (!s.empty() && s[0] == '-') s.remove_prefix(1);
        return !s.empty() && s[0] >= '1' && s[0] <= '9' && s.find_first_not_of("0123456789") == std::string_view::npos;
    }

    void check_index(std::string_view index, std::uint64_t count, std::size_t part, std::string_view word, std::size_t column) const {
        static const char* names[][2] = {{"vertex", "vertices"}, {"texture coordinate", "texture coordinates"}, {"normal", "normals"}};
        const bool relative = index[0] == '-';
        const std::string_view digits = index.substr(relative ? 1 : 0);
        // More digits than the count has cannot be in range (and would overflow here).
        if (digits.size() <= std::to_string(count).size() && std::stoull(std::string(digits)) <= count) return;
        fail_at(column, "corner '" + shown(std::string(word)) + "' names " + names[part][0] + " " + shown(std::string(index)) +
                            (relative ? " (counted back from the last)" : "") + ", but " + std::to_string(count) + " " +
                            names[part][count == 1 ? 0 : 1] + (count == 1 ? " comes" : " come") + " before this line");
    }

    std::string file_;
    MeshLimits limits_;
    std::string text_;
    std::size_t line_ = 1;
    std::uint64_t vertices_ = 0, texture_coordinates_ = 0, normals_ = 0, triangles_ = 0;
};

std::string lower_extension(const fs::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

// A PLY file by its name or by its first bytes (assimp also recognises it by content).
bool looks_like_ply(const fs::path& path) {
    if (lower_extension(path) == ".ply") return true;
    std::ifstream in(path, std::ios::binary);
    char magic[4] = {};
    in.read(magic, 4);
    return in.gcount() == 4 && std::memcmp(magic, "ply", 3) == 0 && (magic[3] == '\n' || magic[3] == '\r');
}

}  // namespace

MeshLimits mesh_limits() {
    MeshLimits limits;
    limits.max_bytes = limit_from_environment("VISACCESS_MAX_MESH_BYTES", limits.max_bytes);
    limits.max_triangles = limit_from_environment("VISACCESS_MAX_TRIANGLES", limits.max_triangles);
    return limits;
}

TriangleMesh load_mesh_file(const fs::path& path, const Field& named_at) {
    const MeshLimits limits = mesh_limits();
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
        named_at.fail("mesh file '" + path.string() + "' does not exist or is not a regular file");
    const std::uint64_t size = fs::file_size(path, ec);
    if (ec) named_at.fail("cannot read the size of mesh file '" + path.string() + "': " + ec.message());
    if (size > limits.max_bytes)
        named_at.fail("mesh file '" + path.string() + "' is " + bytes_text(size) + "; the limit is " + bytes_text(limits.max_bytes) +
                      " (raise it with the environment variable VISACCESS_MAX_MESH_BYTES)");
    if (looks_like_ply(path)) PlyScreen(path, size, limits).run();
    else if (lower_extension(path) == ".stl") StlScreen(path, size, limits).run();
    else if (lower_extension(path) == ".obj") ObjScreen(path, limits).run();

    const AssimpApi& ai = assimp();
    // Points and lines are dropped; everything else becomes triangles in one frame.
    const std::unique_ptr<aiPropertyStore, void (*)(aiPropertyStore*)> properties(ai.create_property_store(),
                                                                                 ai.release_property_store);
    ai.set_import_property_integer(properties.get(), AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    // Read and validated first, checked here, and only then post-processed: assimp's
    // triangulation asserts on a face without indices and trusts every index it is given.
    ImportedScene imported(ai, ai.import_file(path.c_str(), aiProcess_ValidateDataStructure, nullptr, properties.get()));
    const aiScene* scene = imported.get();
    if (!scene) named_at.fail("cannot read mesh '" + path.string() + "': " + shown(ai.get_error_string()));
    std::uint64_t triangles = 0;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* am = scene->mMeshes[m];
        if (!am->mVertices && am->mNumVertices) named_at.fail("mesh '" + path.string() + "' has no vertex positions");
        for (unsigned f = 0; f < am->mNumFaces; ++f) {
            const aiFace& face = am->mFaces[f];
            if (face.mNumIndices == 0 || !face.mIndices) named_at.fail("mesh '" + path.string() + "' has a face without vertices");
            for (unsigned k = 0; k < face.mNumIndices; ++k)
                if (face.mIndices[k] >= am->mNumVertices)
                    named_at.fail("mesh '" + path.string() + "' has a face naming vertex " + std::to_string(face.mIndices[k]) +
                                  " of a mesh of " + std::to_string(am->mNumVertices) + " vertices");
            if (face.mNumIndices >= 3) triangles += face.mNumIndices - 2;
        }
        if (triangles > limits.max_triangles)
            named_at.fail("mesh '" + path.string() + "' has more than " + std::to_string(limits.max_triangles) + " triangles; " +
                          triangle_limit_text(limits.max_triangles));
    }
    scene = imported.post_process(aiProcess_Triangulate | aiProcess_PreTransformVertices | aiProcess_SortByPType);
    if (!scene) named_at.fail("cannot post-process mesh '" + path.string() + "'");

    TriangleMesh mesh;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* am = scene->mMeshes[m];
        const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
        for (unsigned v = 0; v < am->mNumVertices; ++v)
            mesh.vertices.emplace_back(am->mVertices[v].x, am->mVertices[v].y, am->mVertices[v].z);
        for (unsigned f = 0; f < am->mNumFaces; ++f) {
            const aiFace& face = am->mFaces[f];
            if (face.mNumIndices != 3) continue;
            // Checked again after post-processing, which rewrites the faces.
            for (unsigned k = 0; k < 3; ++k)
                if (face.mIndices[k] >= am->mNumVertices)
                    named_at.fail("mesh '" + path.string() + "' has a triangle naming vertex " + std::to_string(face.mIndices[k]) +
                                  " of a mesh of " + std::to_string(am->mNumVertices) + " vertices");
            mesh.triangles.push_back({base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
        }
    }
    for (const auto& v : mesh.vertices) {
        if (!v.allFinite()) named_at.fail("mesh '" + path.string() + "' has a non-finite vertex");
        if (v.cwiseAbs().maxCoeff() > max_coordinate)
            named_at.fail("mesh '" + path.string() + "' has a vertex at (" + std::to_string(v.x()) + ", " + std::to_string(v.y()) +
                          ", " + std::to_string(v.z()) + "), beyond " + std::to_string(static_cast<long long>(max_coordinate)) +
                          " m, the limit on every coordinate");
    }
    TriangleMesh welded = weld_vertices(mesh);
    if (welded.triangles.empty()) named_at.fail("mesh '" + path.string() + "' has no triangles with area");
    return welded;
}

TriangleMesh load_closed_mesh_file(const fs::path& path, const Field& named_at) {
    TriangleMesh mesh = load_mesh_file(path, named_at);
    if (auto defect = closed_mesh_defect(mesh))
        named_at.fail("mesh '" + path.string() + "' must be closed and outward-wound, but " + *defect);
    return mesh;
}

}  // namespace visaccess
