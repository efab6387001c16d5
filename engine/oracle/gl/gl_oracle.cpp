#include "visaccess/oracle/gl/gl_oracle.hpp"

#include <glad/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "visaccess/core/error.hpp"
#include "visaccess/core/timers.hpp"
#include "visaccess/oracle/cell_selection.hpp"
#include "visaccess/oracle/conservative_environment.hpp"
#include "visaccess/oracle/conservative_rule.hpp"
#include "visaccess/oracle/environment_chunks.hpp"
#include "visaccess/oracle/gl/gl_checks.hpp"
#include "visaccess/oracle/gl/gl_scene_render.hpp"
#include "visaccess/oracle/gl/program_store.hpp"

namespace visaccess {
namespace {

using gl::check_gl;
using gl::compile;
using gl::enable_debug_output;

// Triangles sent to the rasterizer by environment passes and queries (pictures not counted).
Counter triangles_drawn("gl.triangles_drawn");
Counter queries_issued("gl.queries_issued");           // occlusion queries run (not those that count 0 undrawn)
Counter pixels_cleared("gl.depth_pixels_cleared");     // by environment passes, before their draws
Counter buffer_allocations("gl.framebuffer_allocations");  // depth and colour buffers (llvmpipe zeroes each)
Counter programs_compiled("gl.programs_compiled");     // from GLSL
Counter programs_read("gl.programs_read");             // from binaries kept by an earlier oracle (program_store.hpp)


// The environment: world positions in, fragments outside the workspace or the locality
// sphere discarded (per fragment, so a body straddling the boundary is cut exactly).
const char* env_vertex_shader = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 clip_from_model;
out vec3 world;
void main() {
    world = position;
    gl_Position = clip_from_model * vec4(position, 1.0);
})";

const char* env_fragment_shader = R"(#version 330 core
in vec3 world;
uniform vec3 clip_min;
uniform vec3 clip_max;
uniform vec4 sphere;  // centre, radius; radius < 0: no sphere
void main() {
    if (any(lessThan(world, clip_min)) || any(greaterThan(world, clip_max))) discard;
    if (sphere.w >= 0.0 && distance(world, sphere.xyz) > sphere.w) discard;
})";

// The same without clipping, for meshes wholly inside the clip region: without a discard
// the rasterizer may test depth before shading.
const char* env_unclipped_fragment_shader = R"(#version 330 core
void main() {})";

// The tested body: moved toward the camera by the contact tolerance. Orthographic depth
// is linear, so a tolerance in metres is an exact, constant depth offset.
const char* body_vertex_shader = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 clip_from_model;
uniform float depth_offset;
out float true_depth;
void main() {
    vec4 p = clip_from_model * vec4(position, 1.0);
    true_depth = 0.5 * p.z + 0.5;
    p.z -= depth_offset;
    gl_Position = p;
})";

// Only for pictures: 1 per passing fragment (summed by blending), or the body's depth (max-blended).
const char* body_fragment_shader = R"(#version 330 core
in float true_depth;
uniform int write_depth;
out float value;
void main() { value = write_depth == 1 ? true_depth : 1.0; })";

// Conservative mode (conservative_rule.hpp): each triangle becomes its pixel-space bounding
// box grown by half a pixel, so that every pixel whose square it may touch gets a fragment;
// the fragment shader keeps those whose square it overlaps and writes the rule's depth
// bound. Back-face culling happens here, on the original triangle (the emitted box has its
// own winding): `cull` 1 keeps clockwise (back-facing) triangles only.
const char* conservative_geometry_header = R"(#version 330 core
layout(triangles) in;
layout(triangle_strip, max_vertices = 4) out;
uniform vec2 viewport;
uniform int cull;
flat out vec2 p0;
flat out vec2 p1;
flat out vec2 p2;
flat out vec3 zs;
)";
const char* conservative_geometry_main = R"(
void main() {
    vec2 q[3];
    vec3 z;
    for (int k = 0; k < 3; ++k) {
        vec3 ndc = gl_in[k].gl_Position.xyz / gl_in[k].gl_Position.w;
        q[k] = (ndc.xy * 0.5 + 0.5) * viewport;
        z[k] = ndc.z * 0.5 + 0.5;
    }
    if (cull == 1 && !back_facing(q[0], q[1], q[2])) return;
    vec2 lo = min(q[0], min(q[1], q[2])) - 0.51, hi = max(q[0], max(q[1], q[2])) + 0.51;
    vec2 corners[4] = vec2[4](vec2(lo.x, lo.y), vec2(hi.x, lo.y), vec2(lo.x, hi.y), vec2(hi.x, hi.y));
    for (int k = 0; k < 4; ++k) {
        p0 = q[0]; p1 = q[1]; p2 = q[2]; zs = z;
        gl_Position = vec4(corners[k] / viewport * 2.0 - 1.0, 0.0, 1.0);
        EmitVertex();
    }
    EndPrimitive();
})";

const char* conservative_fragment_header = R"(#version 330 core
flat in vec2 p0;
flat in vec2 p1;
flat in vec2 p2;
flat in vec3 zs;
)";

// The environment: its nearest depth over the pixel's square.
const char* conservative_env_main = R"(
void main() {
    vec2 c = gl_FragCoord.xy;
    if (!overlaps_pixel(c, p0, p1, p2)) discard;
    gl_FragDepth = clamp(depth_bound(c, p0, p1, p2, zs, true), 0.0, 1.0);
})";

// A back face: its farthest depth over the square, moved toward the camera by the tolerance
// (tested GREATER against the environment). Pictures: 1 per sample, or the far bound.
const char* conservative_body_main = R"(
uniform float tolerance_depth;
uniform int write_depth;
out float value;
void main() {
    vec2 c = gl_FragCoord.xy;
    if (!overlaps_pixel(c, p0, p1, p2)) discard;
    float far = depth_bound(c, p0, p1, p2, zs, false);
    gl_FragDepth = clamp(far - tolerance_depth, 0.0, 1.0);
    value = write_depth == 1 ? far : 1.0;
})";


// Where linked programs are kept between processes, and the driver they are kept for.
struct ProgramBinaries {
    ProgramBinaryStore store = ProgramBinaryStore::from_environment();
    std::string driver;  // backend, renderer and version (GlOracle::renderer): one driver's binaries are not another's

    std::string key(const std::string& vs, const std::string& fs, const std::string& gs) const {
        return driver + "\n--vertex--\n" + vs + "\n--fragment--\n" + fs + "\n--geometry--\n" + gs;
    }
};

// The program kept for `key`, linked from its binary; 0 where there is none or the driver
// refuses it (another Mesa build): that is no failure, the program is compiled instead.
GLuint read_program(const ProgramBinaries& binaries, const std::string& key) {
    if (!GLAD_GL_ARB_get_program_binary) return 0;
    const std::optional<ProgramBinary> binary = binaries.store.load(key);
    if (!binary) return 0;
    GLint count = 0;
    glGetIntegerv(GL_NUM_PROGRAM_BINARY_FORMATS, &count);
    std::vector<GLint> formats(static_cast<std::size_t>(std::max(count, 0)));
    if (count > 0) glGetIntegerv(GL_PROGRAM_BINARY_FORMATS, formats.data());
    // Another format would be GL_INVALID_ENUM, not a refusal.
    if (std::find(formats.begin(), formats.end(), static_cast<GLint>(binary->format)) == formats.end()) return 0;
    const GLuint id = glCreateProgram();
    glProgramBinary(id, binary->format, binary->bytes.data(), static_cast<GLsizei>(binary->bytes.size()));
    GLint ok = 0;
    glGetProgramiv(id, GL_LINK_STATUS, &ok);
    if (ok) {
        check_gl("program binary");
        programs_read.add(1);
        return id;
    }
    glDeleteProgram(id);
    while (glGetError() != GL_NO_ERROR) {}
    gl::clear_debug_message();
    return 0;
}

void keep_program(const ProgramBinaries& binaries, const std::string& key, GLuint id) {
    if (!binaries.store.enabled() || !GLAD_GL_ARB_get_program_binary) return;
    GLint length = 0;
    glGetProgramiv(id, GL_PROGRAM_BINARY_LENGTH, &length);
    if (length <= 0) return;
    ProgramBinary binary;
    binary.bytes.resize(static_cast<std::size_t>(length));
    GLsizei written = 0;
    GLenum format = 0;
    glGetProgramBinary(id, length, &written, &format, binary.bytes.data());
    check_gl("reading a program binary");
    binary.bytes.resize(static_cast<std::size_t>(std::max(written, 0)));
    binary.format = format;
    binaries.store.store(key, binary);
}

// A linked program and the locations of its uniforms (-1 where it has none).
struct Program {
    GLuint id = 0;
    GLint clip_from_model = -1, clip_min = -1, clip_max = -1, sphere = -1, depth_offset = -1, write_depth = -1;
    GLint viewport = -1, cull = -1, tolerance_depth = -1;
    void build(const ProgramBinaries& binaries, const std::string& vs, const std::string& fs, const std::string& gs) {
        const std::string key = binaries.key(vs, fs, gs);
        id = read_program(binaries, key);  // 0 without a store
        if (!id) {
            id = compile_and_link(vs, fs, gs);
            keep_program(binaries, key, id);
        }
        const auto uniform = [this](const char* name) { return glGetUniformLocation(id, name); };
        clip_from_model = uniform("clip_from_model");
        clip_min = uniform("clip_min");
        clip_max = uniform("clip_max");
        sphere = uniform("sphere");
        depth_offset = uniform("depth_offset");
        write_depth = uniform("write_depth");
        viewport = uniform("viewport");
        cull = uniform("cull");
        tolerance_depth = uniform("tolerance_depth");
    }

private:
    static GLuint compile_and_link(const std::string& vs, const std::string& fs, const std::string& gs) {
        const GLuint v = compile(GL_VERTEX_SHADER, vs), f = compile(GL_FRAGMENT_SHADER, fs);
        const GLuint g = gs.empty() ? 0 : compile(GL_GEOMETRY_SHADER, gs);
        const GLuint program = glCreateProgram();
        glAttachShader(program, v);
        glAttachShader(program, f);
        if (g) glAttachShader(program, g);
        if (GLAD_GL_ARB_get_program_binary) glProgramParameteri(program, GL_PROGRAM_BINARY_RETRIEVABLE_HINT, GL_TRUE);
        glLinkProgram(program);
        glDeleteShader(v);
        glDeleteShader(f);
        if (g) glDeleteShader(g);
        GLint ok = 0;
        glGetProgramiv(program, GL_LINK_STATUS, &ok);
        if (!ok) {
            char log[2048];
            glGetProgramInfoLog(program, sizeof log, nullptr, log);
            throw OracleFailure(std::string("GLSL link failed: ") + log);
        }
        programs_compiled.add(1);
        return program;
    }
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

std::string conservative_fragment(const char* main) {
    return std::string(conservative_fragment_header) + conservative::conservative_rule_glsl + main;
}
std::string conservative_geometry() {
    return std::string(conservative_geometry_header) + conservative::conservative_rule_glsl + conservative_geometry_main;
}

struct GpuMesh {
    GLuint vao = 0, vbo = 0, ebo = 0;
    GLsizei index_count = 0;
    // A closed, outward-wound mesh (closed_mesh_defect): its front faces hold its nearest
    // depth. Found at its first environment draw, not at every upload (a map's bodies).
    std::optional<bool> closed;
};

// An environment's chunks (environment_chunks.hpp) and their buffers.
struct GpuChunks {
    std::shared_ptr<const ChunkedEnvironment> chunks;  // shared with the free-space proof of fast counts
    GpuMesh gpu;
};

void set_matrix(GLint location, const Eigen::Matrix4d& m) {
    const Eigen::Matrix4f f = m.cast<float>();
    glUniformMatrix4fv(location, 1, GL_FALSE, f.data());  // Eigen is column-major, as GL
}

class GlOracle final : public Oracle {
public:
    explicit GlOracle(GlBackend backend) : context_(make_gl_context(backend)) {
        enable_debug_output();
        glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size_);
        GLint dims[2] = {0, 0};
        glGetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
        max_size_ = std::min({max_size_, dims[0], dims[1]});
        glGetIntegerv(GL_SUBPIXEL_BITS, &subpixel_bits_);
        glFrontFace(GL_CCW);
        binaries_.driver = renderer();
        check_gl("set-up");
    }
    ~GlOracle() override {
        for (auto& [mesh, gpu] : meshes_) delete_buffers(gpu);
        for (auto& e : environments_) delete_buffers(e->gpu);
        if (!queries_.empty()) glDeleteQueries(static_cast<GLsizei>(queries_.size()), queries_.data());
        delete_buffers(far_plane_);
        glDeleteFramebuffers(1, &fbo_);
        glDeleteRenderbuffers(1, &depth_);
        glDeleteRenderbuffers(1, &colour_);
    }

    std::string name() const override { return "gl"; }
    // The CPU proofs leave room for a vertex snapped to 1/256 pixel (query_proof.hpp): a
    // rasterizer with a coarser sub-pixel grid (GL allows 4 bits) draws every query.
    bool counts_on_the_grid() const override { return subpixel_bits_ >= 8; }
    RenderedFrame render(const ShadedScene& scene, const PerspectiveCamera& camera) override {
        if (!painter_) painter_ = std::make_unique<gl::ScenePainter>();
        RenderedFrame frame = painter_->paint(scene, camera);
        // Queries on the environment prepared before go on where it was drawn.
        glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
        if (view_) glViewport(0, 0, view_->width(), view_->height());
        check_gl("returning from a scene picture");
        return frame;
    }
    std::string renderer() const override {
        return std::string(to_string(context().backend())) + ": " + context().renderer();
    }
    const GlContext& context() const { return *context_; }
    void set_conservative(bool on) override { conservative_next_ = on; }
    void reserve(const View& view) override {
        if (prepared_since_reserve_) {  // another run (Oracle::reserve)
            reserved_width_ = reserved_height_ = 0;
            prepared_since_reserve_ = false;
        }
        reserved_width_ = std::max(reserved_width_, view.region().x1);
        reserved_height_ = std::max(reserved_height_, view.region().y1);
    }

    void prepare(const View& view, const Environment& env, double contact_tolerance) override {
        view_.reset();
        prepared_since_reserve_ = true;
        conservative_ = conservative_next_;
        ensure_framebuffer(view);
        view_ = view;
        clip_ = env.clip;
        tolerance_ = contact_tolerance;
        glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
        glViewport(0, 0, view.width(), view.height());
        drawn_ = {};
        try {
            // A mesh this view's queries cannot see never reaches the rasterizer.
            if (conservative_) {
                extend_drawn(view.region());  // the conservative rule dilates what it draws
                for (const TriangleMesh* m : env.meshes)
                    if (in_view(*m)) draw_conservative_environment(cut(*m));
                if (env.cells) draw_conservative_cells(*env.cells);
            } else {
                draw_chunks(env);
            }
            // No wait here: the first query result read waits for the environment too.
        } catch (...) {
            view_.reset();  // no query may run on a half-drawn environment
            throw;
        }
    }

    void add_to_environment(const TriangleMesh& mesh) override {
        require_prepared();
        if (!in_view(mesh)) return;
        if (conservative_) {
            draw_conservative_environment(cut(mesh));
        } else {
            extend_drawn(intersection(view_->footprint(mesh.bounds()), view_->region()));
            draw_environment(mesh);
        }
    }

    std::uint64_t occluded_samples(const TriangleMesh& body, const Pose& pose, QueryPicture* picture) override {
        if (!picture) {
            const BodyQuery query{&body, pose};
            return batch_occluded_samples({&query, 1})[0];
        }
        require_prepared();
        const PixelRect rect = footprint(body, pose);
        if (rect.empty()) {
            *picture = empty_picture(rect);
            return 0;
        }
        const QueriesTaken taken(used_);
        extend_drawn(view_->region());  // pictures read depth around the footprint, drawn or not
        ensure_colour();
        const GLuint query = take_query();
        begin_queries();
        const Program& program = issue(body, pose, rect, query);
        const GLuint64 samples = read_query(query);
        fill_picture(upload(body), program, view_->picture_rect(rect), samples, *picture);
        end_queries();
        return samples;
    }

    // Every query is issued before the first result is read: the rasterizer works through
    // them all and the oracle waits on it once, not once per query.
    std::vector<std::uint64_t> batch_occluded_samples(std::span<const BodyQuery> queries) override {
        const QueriesTaken taken(used_);
        return read_all(issue_all(queries));
    }

    // Issued now, read in collect(): views prepared in between draw into the same depth
    // buffer after these queries in GL's command order, so each query counts against the
    // environment it was issued on.
    void submit(std::span<const BodyQuery> queries) override {
        try {
            const std::vector<GLuint> issued = issue_all(queries);
            pending_.insert(pending_.end(), issued.begin(), issued.end());
        } catch (...) {
            forget_submitted();
            throw;
        }
    }
    std::vector<std::uint64_t> collect() override {
        try {
            const std::vector<std::uint64_t> counts = read_all(pending_);
            forget_submitted();
            return counts;
        } catch (...) {
            forget_submitted();
            throw;
        }
    }

private:
    // The query objects a batch or picture takes go back when it ends, however it ends;
    // those of submissions still to collect stay theirs.
    struct QueriesTaken {
        std::size_t& used;
        const std::size_t before;
        explicit QueriesTaken(std::size_t& u) : used(u), before(u) {}
        QueriesTaken(const QueriesTaken&) = delete;
        QueriesTaken& operator=(const QueriesTaken&) = delete;
        ~QueriesTaken() { used = before; }
    };

    void forget_submitted() {
        pending_.clear();
        used_ = 0;
    }

    // Issues every query on the prepared environment, each on a query object after those in
    // use: per query its object, or 0 (never a query object) where it counts 0 undrawn: its
    // footprint misses every pixel drawn into the depth buffer since prepare(). Elsewhere the
    // depth is cleared to the far plane, which no fragment lies beyond, so the query draws
    // only over what was drawn: the same count. Every footprint is checked before anything
    // is issued.
    std::vector<GLuint> issue_all(std::span<const BodyQuery> queries) {
        require_prepared();
        std::vector<PixelRect> rects;
        rects.reserve(queries.size());
        for (const BodyQuery& q : queries) rects.push_back(intersection(footprint(*q.body, q.pose), drawn_));
        std::vector<GLuint> issued(queries.size(), 0);
        begin_queries();
        for (std::size_t i = 0; i < queries.size(); ++i)
            if (!rects[i].empty()) issue(*queries[i].body, queries[i].pose, rects[i], issued[i] = take_query());
        end_queries();
        return issued;
    }
    std::vector<std::uint64_t> read_all(const std::vector<GLuint>& issued) {
        std::vector<std::uint64_t> counts;
        counts.reserve(issued.size());
        for (const GLuint query : issued) counts.push_back(query ? read_query(query) : 0);
        return counts;
    }

    // The next free occlusion query object; made when every one is in use, and kept.
    GLuint take_query() {
        if (used_ == queries_.size()) {
            queries_.push_back(0);
            glGenQueries(1, &queries_.back());
            check_gl("occlusion query objects");
        }
        return queries_[used_++];
    }

    // The pixels a query may count (the body's footprint), which must lie in the view's region.
    PixelRect footprint(const TriangleMesh& body, const Pose& pose) const {
        return view_->query_footprint(body.bounds(), pose);
    }

    // The state every query of a batch shares: the environment's depth tested, not written.
    static void begin_queries() {
        glEnable(GL_SCISSOR_TEST);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_GREATER);
        glDepthMask(GL_FALSE);
        glDrawBuffer(GL_NONE);
    }
    void end_queries() const {
        glDisable(GL_CULL_FACE);
        glDepthMask(GL_TRUE);
        const PixelRect& region = view_->region();
        glScissor(region.x0, region.y0, region.width(), region.height());
        check_gl("occlusion queries");
    }

    // Draws one body's back faces over its footprint `rect` inside `query`; returns the
    // program it drew with (pictures draw again with it).
    const Program& issue(const TriangleMesh& body, const Pose& pose, const PixelRect& rect, GLuint query) {
        const GpuMesh& gpu = upload(body);
        const Program& program = conservative_ ? conservative_body_.get() : body_.get();
        glUseProgram(program.id);
        set_matrix(program.clip_from_model, view_->clip_from_world() * pose.matrix());
        glUniform1i(program.write_depth, 0);
        if (conservative_) {
            set_conservative_uniforms(program, 1);
            glUniform1f(program.tolerance_depth, static_cast<float>(tolerance_ / view_->depth_range()));
            glDisable(GL_CULL_FACE);  // the geometry shader keeps back faces only
        } else {
            glUniform1f(program.depth_offset, static_cast<float>(2.0 * tolerance_ / view_->depth_range()));
            glEnable(GL_CULL_FACE);
            glCullFace(GL_FRONT);  // back faces only
        }
        // The query costs only the pixels of the body's footprint; counts are unchanged.
        glScissor(rect.x0, rect.y0, rect.width(), rect.height());
        glBindVertexArray(gpu.vao);
        glBeginQuery(GL_SAMPLES_PASSED, query);
        queries_issued.add();
        glDrawElements(GL_TRIANGLES, gpu.index_count, GL_UNSIGNED_INT, nullptr);
        triangles_drawn.add(static_cast<std::uint64_t>(gpu.index_count / 3));
        glEndQuery(GL_SAMPLES_PASSED);
        check_gl("occlusion query");
        return program;
    }

    // Waits for the query's result; a failed wait throws, never reads as 0.
    static GLuint64 read_query(GLuint query) {
        GLuint64 samples = 0;
        glGetQueryObjectui64v(query, GL_QUERY_RESULT, &samples);
        check_gl("occlusion query result");
        return samples;
    }

    // Grows the drawn rect to hold `rect` (inside the region), first clearing the depth of
    // the pixels it gains back to the far plane: pixels no query reads (outside every draw)
    // are never cleared, and a pass that draws nothing costs nothing.
    void extend_drawn(const PixelRect& rect) {
        const PixelRect grown = bounding_rect(drawn_, rect);
        if (grown.empty() || grown == drawn_) return;  // no pixel gained
        const auto clear = [this](int x0, int y0, int x1, int y1) {
            if (x1 <= x0 || y1 <= y0) return;
            glScissor(x0, y0, x1 - x0, y1 - y0);
            draw_far_plane();
            pixels_cleared.add(static_cast<std::uint64_t>(x1 - x0) * static_cast<std::uint64_t>(y1 - y0));
        };
        glEnable(GL_SCISSOR_TEST);
        glDrawBuffer(GL_NONE);
        begin_far_plane();
        if (drawn_.empty()) {
            clear(grown.x0, grown.y0, grown.x1, grown.y1);
        } else {  // the bands of `grown` around the old rect
            clear(grown.x0, grown.y0, grown.x1, drawn_.y0);
            clear(grown.x0, drawn_.y1, grown.x1, grown.y1);
            clear(grown.x0, drawn_.y0, drawn_.x0, drawn_.y1);
            clear(drawn_.x1, drawn_.y0, grown.x1, drawn_.y1);
        }
        glDisable(GL_DEPTH_CLAMP);
        const PixelRect& region = view_->region();
        glScissor(region.x0, region.y0, region.width(), region.height());
        check_gl("environment clear");
        drawn_ = grown;
    }

    // A scissored part of the depth buffer set to the far plane (1.0) by a triangle over the
    // whole viewport, drawn at the far plane without a test (depth clamped, so it is exactly
    // 1.0 and never clipped away). Not glClear: Mesa clears a scissored part by drawing a quad
    // with shaders of its own, which it builds at the first such clear, about 23 ms of a
    // process; this draw uses the environment's program. The callers set their state after.
    void begin_far_plane() {
        if (!far_plane_.vao) {
            TriangleMesh triangle;  // in clip coordinates, covering [-1, 1]^2 at z = 1
            triangle.vertices = {{-1, -1, 1}, {3, -1, 1}, {-1, 3, 1}};
            triangle.triangles = {{0, 1, 2}};
            fill_buffers(triangle, far_plane_);
        }
        const Program& program = env_unclipped_.get();
        glUseProgram(program.id);
        set_matrix(program.clip_from_model, Eigen::Matrix4d::Identity());
        glDisable(GL_CULL_FACE);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_ALWAYS);
        glDepthMask(GL_TRUE);
        glEnable(GL_DEPTH_CLAMP);
        glBindVertexArray(far_plane_.vao);
    }
    void draw_far_plane() const { glDrawElements(GL_TRIANGLES, far_plane_.index_count, GL_UNSIGNED_INT, nullptr); }

    void require_prepared() const {
        if (!view_) throw OracleFailure("the GL oracle was queried without a successful prepare()");
    }

    // The viewport is always the view's whole grid, so rasterization is that of the grid
    // whatever the framebuffer; the framebuffer need only hold the grid's corner up to the
    // far edges of the region, where every draw and query is scissored. llvmpipe bins the
    // framebuffer's 64-pixel tiles, and a query's begin and end go to every tile, so a
    // smaller framebuffer makes each query cheaper with the same counts.
    void ensure_framebuffer(const View& view) {
        if (view.width() > max_size_ || view.height() > max_size_)
            throw OracleFailure("the pixel grid " + std::to_string(view.width()) + "x" + std::to_string(view.height()) +
                                " exceeds this GL's limit of " + std::to_string(max_size_) + " pixels per edge");
        int width = view.region().x1, height = view.region().y1;
        // Kept at the largest the run reserved: views needing less (fast counts' coarse
        // grids) use a corner of it, where reallocating would cost more than their passes,
        // and a growth takes in every view reserved, so a run allocates once. A run whose
        // views all need far less than an earlier run's (half the pixels) gets a
        // buffer of its own size: every query pays for the buffer's tiles.
        const int run_width = std::max(width, std::min(reserved_width_, int(max_size_)));
        const int run_height = std::max(height, std::min(reserved_height_, int(max_size_)));
        const bool shrink = reserved_width_ > 0 && 2ll * run_width * run_height < 1ll * width_ * height_;
        if (width <= width_ && height <= height_ && !shrink) return;
        width = shrink ? run_width : std::max(run_width, width_);
        height = shrink ? run_height : std::max(run_height, height_);
        if (!fbo_) {
            glGenFramebuffers(1, &fbo_);
            glGenRenderbuffers(1, &depth_);
        }
        glBindRenderbuffer(GL_RENDERBUFFER, depth_);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
        buffer_allocations.add();
        glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
        width_ = width;
        height_ = height;
        if (colour_) attach_colour();  // pictures were drawn: keep their colour buffer the same size
        check_framebuffer();
    }
    // Colour is written only for pictures (per-pixel counts and depths): its buffer is made
    // when the first picture is drawn, at the depth buffer's size (llvmpipe zeroes every
    // buffer it allocates, so one that is never used costs a process its memset).
    void ensure_colour() {
        if (colour_) return;
        glGenRenderbuffers(1, &colour_);
        attach_colour();
        check_framebuffer();
    }
    void attach_colour() {
        glBindRenderbuffer(GL_RENDERBUFFER, colour_);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_R32F, width_, height_);
        buffer_allocations.add();
        glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
    }
    void check_framebuffer() const {
        check_gl("framebuffer allocation");
        const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE) {
            char hex[16];
            std::snprintf(hex, sizeof hex, "0x%04x", static_cast<unsigned>(status));
            throw OracleFailure(std::string("the framebuffer is incomplete (status ") + hex + ")");
        }
    }

    GpuMesh& upload(const TriangleMesh& mesh) {
        auto [it, inserted] = meshes_.try_emplace(fingerprint(mesh));
        if (!inserted) return it->second;
        try {
            fill_buffers(mesh, it->second);
        } catch (...) {
            meshes_.erase(it);  // never keep a half-made entry that would draw nothing
            throw;
        }
        return it->second;
    }

    static void fill_buffers(const TriangleMesh& mesh, GpuMesh& gpu) {
        std::vector<float> positions;
        positions.reserve(mesh.vertices.size() * 3);
        for (const auto& v : mesh.vertices)
            for (int k = 0; k < 3; ++k) positions.push_back(static_cast<float>(v[k]));
        glGenVertexArrays(1, &gpu.vao);
        glBindVertexArray(gpu.vao);
        glGenBuffers(1, &gpu.vbo);
        glBindBuffer(GL_ARRAY_BUFFER, gpu.vbo);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(positions.size() * sizeof(float)), positions.data(), GL_STATIC_DRAW);
        glGenBuffers(1, &gpu.ebo);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.ebo);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.triangles.size() * sizeof(mesh.triangles[0])),
                     mesh.triangles.data(), GL_STATIC_DRAW);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
        gpu.index_count = static_cast<GLsizei>(mesh.triangles.size() * 3);
        check_gl("mesh upload");
    }

    bool in_view(const TriangleMesh& mesh) const { return may_reach_view(*view_, clip_, mesh.bounds()); }

    // A mesh added to the environment (the target, for the gripper). Wholly inside the clip
    // region, a closed outward-wound one is drawn without its back faces: a ray from the near
    // plane enters it through a front face first, and a front and a back face that share a
    // silhouette edge cover the same pixel centres (the fill rule does not depend on the
    // winding), so the nearest depth is the same at every pixel centre, for half the
    // rasterizer's work (a scanned target of 16k triangles).
    void draw_environment(const TriangleMesh& mesh) {
        GpuMesh& gpu = upload(mesh);
        if (!gpu.closed) gpu.closed = !closed_mesh_defect(mesh);
        const bool clipped = !inside_clip(clip_, mesh.bounds());
        const Program& program = clipped ? env_.get() : env_unclipped_.get();
        glUseProgram(program.id);
        set_matrix(program.clip_from_model, view_->clip_from_world());
        if (clipped) set_clip_uniforms(program);
        draw_into_depth(gpu, "environment pass", *gpu.closed && !clipped);
    }

    // The state of every environment draw: depth written, nearest kept.
    static void begin_environment_draw() {
        glDisable(GL_CULL_FACE);  // the environment counts from both sides (open meshes, planes)
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDepthMask(GL_TRUE);
        glDrawBuffer(GL_NONE);
    }

    // Draws an environment mesh with the bound program into the depth buffer.
    static void draw_into_depth(const GpuMesh& gpu, const char* step, bool cull_back_faces = false) {
        begin_environment_draw();
        if (cull_back_faces) {
            glEnable(GL_CULL_FACE);
            glCullFace(GL_BACK);
        }
        glBindVertexArray(gpu.vao);
        glDrawElements(GL_TRIANGLES, gpu.index_count, GL_UNSIGNED_INT, nullptr);
        glDisable(GL_CULL_FACE);
        triangles_drawn.add(static_cast<std::uint64_t>(gpu.index_count / 3));
        check_gl(step);
    }

    const TriangleMesh& cut(const TriangleMesh& mesh) { return cut_.get(mesh, clip_, view_->resolution() / 8); }

    void set_conservative_uniforms(const Program& program, int cull) const {
        glUniform2f(program.viewport, static_cast<float>(view_->width()), static_cast<float>(view_->height()));
        glUniform1i(program.cull, cull);
    }

    // One environment mesh, already cut to the clip region, by the conservative rule.
    void draw_conservative_environment(const TriangleMesh& mesh) {
        if (mesh.triangles.empty()) return;
        draw_conservative_environment(upload(mesh));
    }
    void draw_conservative_environment(const GpuMesh& gpu) {
        const Program& program = conservative_env_.get();
        glUseProgram(program.id);
        set_matrix(program.clip_from_model, view_->clip_from_world());
        set_conservative_uniforms(program, 0);
        draw_into_depth(gpu, "conservative environment pass");
    }

    // This view's cells as one cut mesh, uploaded for this pass only (the selection changes
    // with every view, so it is not worth a cache entry).
    void draw_conservative_cells(const CellSet& cells) {
        if (!selector_ || selector_->fingerprint() != cells.fingerprint) selector_.emplace(cells);
        const TriangleMesh mesh = cut_cells(cells, selector_->select(*view_, clip_), clip_, view_->resolution() / 8);
        if (mesh.triangles.empty()) return;
        GpuMesh gpu;
        try {
            fill_buffers(mesh, gpu);
            draw_conservative_environment(gpu);
        } catch (...) {
            delete_buffers(gpu);
            throw;
        }
        delete_buffers(gpu);
    }

    static void delete_buffers(GpuMesh& gpu) {
        glDeleteVertexArrays(1, &gpu.vao);
        glDeleteBuffers(1, &gpu.vbo);
        glDeleteBuffers(1, &gpu.ebo);
    }

    void set_clip_uniforms(const Program& program) const {
        const Vec3 lo = clip_.workspace.min.array() - Clip::slack, hi = clip_.workspace.max.array() + Clip::slack;
        glUniform3f(program.clip_min, float(lo.x()), float(lo.y()), float(lo.z()));
        glUniform3f(program.clip_max, float(hi.x()), float(hi.y()), float(hi.z()));
        const Vec3 c = clip_.sphere_centre.value_or(Vec3::Zero());
        const double r = clip_.sphere_centre ? clip_.sphere_radius + Clip::slack : -1.0;
        glUniform4f(program.sphere, float(c.x()), float(c.y()), float(c.z()), float(r));
    }

    // The environment's chunks (built once per environment and clip) that this view can
    // reach, in one multi-draw per kind: inside the clip region without the discarding
    // shader (the cells' cubes there without their back faces), the others clipped per fragment.
    void draw_chunks(const Environment& env) {
        const GpuChunks& e = chunks_for(env);
        const ChunkSelection selection = e.chunks->select(*view_, tolerance_);
        if (selection.covered.empty()) return;
        extend_drawn(selection.covered);
        begin_environment_draw();
        glBindVertexArray(e.gpu.vao);
        std::vector<GLsizei> counts;
        std::vector<const void*> offsets;
        for (const auto* list : {&selection.closed, &selection.inside_clip, &selection.straddling}) {
            if (list->empty()) continue;
            const bool clipped = list == &selection.straddling;
            if (list == &selection.closed) {
                glEnable(GL_CULL_FACE);
                glCullFace(GL_BACK);
            } else {
                glDisable(GL_CULL_FACE);
            }
            counts.clear();
            offsets.clear();
            for (const std::uint32_t k : *list) {
                const EnvironmentChunk& c = e.chunks->chunks[k];
                counts.push_back(static_cast<GLsizei>(c.count));
                offsets.push_back(reinterpret_cast<const void*>(std::uintptr_t{c.first} * sizeof(std::uint32_t)));
            }
            const Program& program = clipped ? env_.get() : env_unclipped_.get();
            glUseProgram(program.id);
            set_matrix(program.clip_from_model, view_->clip_from_world());
            if (clipped) set_clip_uniforms(program);
            glMultiDrawElements(GL_TRIANGLES, counts.data(), GL_UNSIGNED_INT, offsets.data(),
                                static_cast<GLsizei>(counts.size()));
        }
        glDisable(GL_CULL_FACE);
        triangles_drawn.add(selection.triangles);
        check_gl("environment pass");
    }

    // The chunks of an environment, from the cache (the latest few environments) or built now.
    const GpuChunks& chunks_for(const Environment& env) {
        const std::uint64_t key = ChunkedEnvironment::key(env.meshes, env.cells, env.clip);
        const auto hit = std::find_if(environments_.begin(), environments_.end(), [&](const auto& e) { return e->chunks->key() == key; });
        if (hit != environments_.end()) {
            std::rotate(environments_.begin(), hit, hit + 1);  // the latest first
            return *environments_.front();
        }
        auto e = std::make_unique<GpuChunks>(GpuChunks{ChunkedEnvironment::shared(env.meshes, env.cells, env.clip), {}});
        try {
            upload_chunks(*e->chunks, e->gpu);
        } catch (...) {
            delete_buffers(e->gpu);
            throw;
        }
        if (environments_.size() == max_cached_environments) {
            delete_buffers(environments_.back()->gpu);
            environments_.pop_back();
        }
        environments_.insert(environments_.begin(), std::move(e));
        return *environments_.front();
    }

    // The chunks' buffers (the CPU copies stay: the free-space proof reads them).
    static void upload_chunks(const ChunkedEnvironment& chunks, GpuMesh& gpu) {
        glGenVertexArrays(1, &gpu.vao);
        glBindVertexArray(gpu.vao);
        glGenBuffers(1, &gpu.vbo);
        glBindBuffer(GL_ARRAY_BUFFER, gpu.vbo);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(chunks.positions.size() * sizeof(float)),
                     chunks.positions.data(), GL_STATIC_DRAW);
        glGenBuffers(1, &gpu.ebo);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.ebo);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(chunks.indices.size() * sizeof(std::uint32_t)),
                     chunks.indices.data(), GL_STATIC_DRAW);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
        gpu.index_count = static_cast<GLsizei>(chunks.indices.size());
        check_gl("environment chunks upload");
    }

    QueryPicture empty_picture(const PixelRect& rect) const {
        QueryPicture p;
        p.rect = rect;
        p.depth_range = static_cast<float>(view_->depth_range());
        return p;
    }

    // Two extra passes into the colour buffer over the picture's rect: passing fragments summed
    // per pixel (the query's count, pixel by pixel), then the farthest back-face depth.
    void fill_picture(const GpuMesh& gpu, const Program& program, const PixelRect& rect, GLuint64 samples,
                      QueryPicture& picture) {
        picture = empty_picture(rect);
        const auto n = static_cast<std::size_t>(rect.area());
        std::vector<float> buffer(n);
        const float range = picture.depth_range;
        glScissor(rect.x0, rect.y0, rect.width(), rect.height());
        const auto read = [&](GLenum format) {
            glReadPixels(rect.x0, rect.y0, rect.width(), rect.height(), format, GL_FLOAT, buffer.data());
        };
        glReadBuffer(GL_COLOR_ATTACHMENT0);
        read(GL_DEPTH_COMPONENT);
        picture.env_depth.resize(n);
        // Beyond the environment cut-off the plain passes do not draw the environment whole
        // (chunks behind it are left out): none is shown there, as the ray caster casts no farther.
        const double limit = conservative_ ? std::numeric_limits<double>::infinity() : view_->environment_cutoff(tolerance_);
        for (std::size_t i = 0; i < n; ++i)
            picture.env_depth[i] = buffer[i] >= 1.0f || buffer[i] * range > limit ? std::numeric_limits<float>::infinity()
                                                                                 : buffer[i] * range;

        glDrawBuffer(GL_COLOR_ATTACHMENT0);
        glEnable(GL_BLEND);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);  // scissored to the footprint
        glBlendEquation(GL_FUNC_ADD);
        glBlendFunc(GL_ONE, GL_ONE);
        glDrawElements(GL_TRIANGLES, gpu.index_count, GL_UNSIGNED_INT, nullptr);
        read(GL_RED);
        picture.occluded.resize(n);
        std::uint64_t total = 0;
        for (std::size_t i = 0; i < n; ++i) total += picture.occluded[i] = static_cast<std::uint32_t>(std::lround(buffer[i]));

        glClearColor(-1, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        glDisable(GL_DEPTH_TEST);
        glBlendEquation(GL_MAX);
        glUniform1i(program.write_depth, 1);
        glDrawElements(GL_TRIANGLES, gpu.index_count, GL_UNSIGNED_INT, nullptr);
        read(GL_RED);
        picture.body_depth.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            picture.body_depth[i] = buffer[i] < 0.0f ? std::numeric_limits<float>::infinity() : buffer[i] * range;

        glDisable(GL_BLEND);
        glEnable(GL_DEPTH_TEST);
        glDrawBuffer(GL_NONE);
        check_gl("query picture");
        if (total != samples)
            throw OracleFailure("query picture holds " + std::to_string(total) + " samples, the query " +
                                std::to_string(samples));
    }

    std::unique_ptr<GlContext> context_;
    ProgramBinaries binaries_;
    // After the context: deleted before it goes.
    LazyProgram env_{binaries_, env_vertex_shader, env_fragment_shader};
    LazyProgram env_unclipped_{binaries_, env_vertex_shader, env_unclipped_fragment_shader};
    LazyProgram body_{binaries_, body_vertex_shader, body_fragment_shader};
    LazyProgram conservative_env_{binaries_, env_vertex_shader, conservative_fragment(conservative_env_main),
                                  conservative_geometry()};
    LazyProgram conservative_body_{binaries_, env_vertex_shader, conservative_fragment(conservative_body_main),
                                   conservative_geometry()};
    bool conservative_next_ = false, conservative_ = false;  // set for the next prepare, and in force
    CutCache cut_;  // environment meshes cut to the clip region, for conservative passes
    // A world's environment and, with fast counts over many cells, a part per direction
    // (analysis/coarse_cells.hpp), and room for the next world's.
    static constexpr std::size_t max_cached_environments = 8;
    std::vector<std::unique_ptr<GpuChunks>> environments_;      // the latest first
    std::optional<CellSelector> selector_;  // of the latest cell set drawn
    std::vector<GLuint> queries_;  // occlusion query objects, as many as were ever in use at once
    std::size_t used_ = 0;         // of them, in use: the submitted ones, then a batch's while it runs
    std::vector<GLuint> pending_;  // per query submitted since the last collect(): its object, or 0 (no pixels)
    GLuint fbo_ = 0, depth_ = 0, colour_ = 0;
    GpuMesh far_plane_;  // the triangle that clears depth (begin_far_plane)
    GLint max_size_ = 0;
    GLint subpixel_bits_ = 0;  // GL_SUBPIXEL_BITS
    int width_ = 0, height_ = 0;
    int reserved_width_ = 0, reserved_height_ = 0;  // the far corner of every view the run reserved
    bool prepared_since_reserve_ = false;  // the next reserve() starts another run
    std::optional<View> view_;  // of the latest prepare()
    PixelRect drawn_;           // inside its region, every pixel drawn into since, cleared before (empty: none)
    Clip clip_;
    double tolerance_ = 0.0;
    std::unique_ptr<gl::ScenePainter> painter_;  // made by the first render(); before context_ goes
    std::unordered_map<std::uint64_t, GpuMesh> meshes_;  // by fingerprint()
};

}  // namespace

std::unique_ptr<Oracle> make_gl_oracle(GlBackend backend) { return std::make_unique<GlOracle>(backend); }

}  // namespace visaccess
