#include "mesh_screens.hpp"

// OBJ screening. assimp 5.2's OBJ importer builds its meshes and only then finds a face
// naming a vertex that does not exist ("OBJ: vertex index out of range"), and never frees
// the meshes it built. Every index of every face, line and point statement is checked here
// against what the file has declared before it, in a grammar strict enough that assimp's
// reading of the line (atoi, digit by digit) cannot differ from this one:
//   v X Y Z [W | R G B]     (3, 4 or 6 decimal numbers; counted only from the first column)
//   vt ..., vn ...          (counted from the first column)
//   f|l|p I[/[I]/I] ...     (I: 1 to the count so far, or -1 to -count: relative)
// Lines end at \n, \r, \f or NUL, as assimp's do; a backslash continuation is refused.

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace visaccess::detail {
namespace fs = std::filesystem;
namespace {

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

}  // namespace

void screen_obj_mesh(const fs::path& path, const MeshLimits& limits) { ObjScreen(path, limits).run(); }

}  // namespace visaccess::detail
