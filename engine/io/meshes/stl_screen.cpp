#include "mesh_screens.hpp"

// STL screening. A binary STL is exactly 84 + 50 * (its declared triangles) bytes, as
// assimp decides; anything else is ASCII, and assimp 5.2 leaks the meshes it has read when
// an ASCII file then turns out bad ("Invalid number of vertices", "no data loaded"): the
// grammar is checked here first, strictly, so that assimp only ever reads a good one.
//   solid [name]  { facet normal X Y Z  outer loop  vertex X Y Z (3 times)  endloop  endfacet }+  endsolid [name]
// (one or more solids, whitespace between the tokens, nothing after the last).

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

namespace visaccess::detail {
namespace fs = std::filesystem;
namespace {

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

}  // namespace

void screen_stl_mesh(const fs::path& path, std::uint64_t size, const MeshLimits& limits) { StlScreen(path, size, limits).run(); }

}  // namespace visaccess::detail
