#pragma once
// The GL oracle's shader programs: their GLSL texts, and each program built once when first needed.
#include <glad/gl.h>

#include <optional>
#include <string>
#include <utility>

#include "visaccess/oracle/gl/program_store.hpp"

namespace visaccess::gl {

// The shaders' texts (gl_oracle_programs.cpp says what each is for).
extern const char* env_vertex_shader;
extern const char* env_fragment_shader;
extern const char* env_unclipped_fragment_shader;
extern const char* body_vertex_shader;
extern const char* body_fragment_shader;
extern const char* conservative_env_main;
extern const char* conservative_body_main;

// The conservative mode's shaders: their header, the rule's GLSL (conservative_rule.hpp), then `main`.
std::string conservative_fragment(const char* main);
std::string conservative_geometry();

// Where linked programs are kept between processes, and the driver they are kept for.
struct ProgramBinaries {
    ProgramBinaryStore store = ProgramBinaryStore::from_environment();
    std::string driver;  // backend, renderer and version (GlOracle::renderer): one driver's binaries are not another's

    std::string key(const std::string& vs, const std::string& fs, const std::string& gs) const {
        return driver + "\n--vertex--\n" + vs + "\n--fragment--\n" + fs + "\n--geometry--\n" + gs;
    }
};

// A linked program and the locations of its uniforms (-1 where it has none).
struct Program {
    GLuint id = 0;
    GLint clip_from_model = -1, clip_min = -1, clip_max = -1, sphere = -1, depth_offset = -1, write_depth = -1;
    GLint viewport = -1, cull = -1, tolerance_depth = -1;
    void build(const ProgramBinaries& binaries, const std::string& vs, const std::string& fs, const std::string& gs);

private:
    static GLuint compile_and_link(const std::string& vs, const std::string& fs, const std::string& gs);
};

// A program built the first time a pass needs it: an analysis in plain mode never builds
// the conservative mode's, nor a scene without octree cells the cells' (compiling shaders
// is most of a GL oracle's start-up; a program kept by an earlier process is read instead).
class LazyProgram {
public:
    LazyProgram(const ProgramBinaries& binaries, std::string vertex, std::string fragment, std::string geometry = "")
        : binaries_(binaries), vertex_(std::move(vertex)), fragment_(std::move(fragment)), geometry_(std::move(geometry)) {}
    LazyProgram(const LazyProgram&) = delete;
    LazyProgram& operator=(const LazyProgram&) = delete;
    ~LazyProgram() {
        if (built_) glDeleteProgram(built_->id);
    }
    const Program& get() {
        if (!built_) {
            Program p;
            p.build(binaries_, vertex_, fragment_, geometry_);
            built_ = p;
        }
        return *built_;
    }

private:
    const ProgramBinaries& binaries_;
    std::string vertex_, fragment_, geometry_;
    std::optional<Program> built_;
};

}  // namespace visaccess::gl
