#pragma once
// The GL oracle's class, shared by its files: set-up, environment passes, queries, pictures.
#include <glad/gl.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "visaccess/core/timers.hpp"
#include "visaccess/oracle/cell_selection.hpp"
#include "visaccess/oracle/conservative_environment.hpp"
#include "visaccess/oracle/environment_chunks.hpp"
#include "visaccess/oracle/gl/gl_context.hpp"
#include "visaccess/oracle/gl/gl_oracle_programs.hpp"
#include "visaccess/oracle/gl/gl_scene_render.hpp"
#include "visaccess/oracle/oracle.hpp"

namespace visaccess::gl {

extern Counter triangles_drawn;  // gl_oracle.cpp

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

inline void set_matrix(GLint location, const Eigen::Matrix4d& m) {
    const Eigen::Matrix4f f = m.cast<float>();
    glUniformMatrix4fv(location, 1, GL_FALSE, f.data());  // Eigen is column-major, as GL
}

class GlOracle final : public Oracle {
public:
    explicit GlOracle(GlBackend backend);
    ~GlOracle() override;

    std::string name() const override { return "gl"; }
    // The CPU proofs leave room for a vertex snapped to 1/256 pixel (query_proof.hpp): a
    // rasterizer with a coarser sub-pixel grid (GL allows 4 bits) draws every query.
    bool counts_on_the_grid() const override { return subpixel_bits_ >= 8; }
    RenderedFrame render(const ShadedScene& scene, const PerspectiveCamera& camera) override;
    std::string renderer() const override;
    const GlContext& context() const { return *context_; }
    void set_conservative(bool on) override { conservative_next_ = on; }
    void reserve(const View& view) override;

    // gl_environment_passes.cpp
    void prepare(const View& view, const Environment& env, double contact_tolerance) override;
    void add_to_environment(const TriangleMesh& mesh) override;

    // gl_occlusion_queries.cpp
    std::uint64_t occluded_samples(const TriangleMesh& body, const Pose& pose, QueryPicture* picture) override;
    std::vector<std::uint64_t> batch_occluded_samples(std::span<const BodyQuery> queries) override;
    void submit(std::span<const BodyQuery> queries) override;
    std::vector<std::uint64_t> collect() override;

private:
    // gl_oracle.cpp: the framebuffer and the meshes' buffers.
    void ensure_framebuffer(const View& view);
    void ensure_colour();
    void attach_colour();
    void check_framebuffer() const;
    GpuMesh& upload(const TriangleMesh& mesh);
    static void fill_buffers(const TriangleMesh& mesh, GpuMesh& gpu);
    static void delete_buffers(GpuMesh& gpu);

    // gl_environment_passes.cpp
    void require_prepared() const;
    void extend_drawn(const PixelRect& rect);
    void begin_far_plane();
    void draw_far_plane() const;
    bool in_view(const TriangleMesh& mesh) const;
    void draw_environment(const TriangleMesh& mesh);
    static void begin_environment_draw();
    static void draw_into_depth(const GpuMesh& gpu, const char* step, bool cull_back_faces = false);
    const TriangleMesh& cut(const TriangleMesh& mesh);
    void set_conservative_uniforms(const Program& program, int cull) const;
    void draw_conservative_environment(const TriangleMesh& mesh);
    void draw_conservative_environment(const GpuMesh& gpu);
    void draw_conservative_cells(const CellSet& cells);
    void set_clip_uniforms(const Program& program) const;
    void draw_chunks(const Environment& env);
    const GpuChunks& chunks_for(const Environment& env);
    static void upload_chunks(const ChunkedEnvironment& chunks, GpuMesh& gpu);

    // gl_occlusion_queries.cpp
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
    void forget_submitted();
    std::vector<GLuint> issue_all(std::span<const BodyQuery> queries);
    std::vector<std::uint64_t> read_all(const std::vector<GLuint>& issued);
    GLuint take_query();
    PixelRect footprint(const TriangleMesh& body, const Pose& pose) const;
    static void begin_queries();
    void end_queries() const;
    const Program& issue(const TriangleMesh& body, const Pose& pose, const PixelRect& rect, GLuint query);
    static GLuint64 read_query(GLuint query);

    // gl_query_picture.cpp
    QueryPicture empty_picture(const PixelRect& rect) const;
    void fill_picture(const GpuMesh& gpu, const Program& program, const PixelRect& rect, GLuint64 samples,
                      QueryPicture& picture);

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

}  // namespace visaccess::gl
