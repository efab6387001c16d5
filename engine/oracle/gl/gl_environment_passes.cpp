// The GL oracle's environment passes: what a view's queries test against, drawn into the depth buffer.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <vector>

#include "visaccess/core/error.hpp"
#include "visaccess/core/timers.hpp"
#include "visaccess/oracle/gl/gl_checks.hpp"
#include "visaccess/oracle/gl/gl_oracle_impl.hpp"

namespace visaccess::gl {
namespace {

Counter pixels_cleared("gl.depth_pixels_cleared");  // by environment passes, before their draws

}  // namespace

void GlOracle::prepare(const View& view, const Environment& env, double contact_tolerance) {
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

void GlOracle::add_to_environment(const TriangleMesh& mesh) {
    require_prepared();
    if (!in_view(mesh)) return;
    if (conservative_) {
        draw_conservative_environment(cut(mesh));
    } else {
        extend_drawn(intersection(view_->footprint(mesh.bounds()), view_->region()));
        draw_environment(mesh);
    }
}

void GlOracle::require_prepared() const {
    if (!view_) throw OracleFailure("the GL oracle was queried without a successful prepare()");
}

// Grows the drawn rect to hold `rect` (inside the region), first clearing the depth of
// the pixels it gains back to the far plane: pixels no query reads (outside every draw)
// are never cleared, and a pass that draws nothing costs nothing.
void GlOracle::extend_drawn(const PixelRect& rect) {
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
void GlOracle::begin_far_plane() {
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

void GlOracle::draw_far_plane() const { glDrawElements(GL_TRIANGLES, far_plane_.index_count, GL_UNSIGNED_INT, nullptr); }

bool GlOracle::in_view(const TriangleMesh& mesh) const { return may_reach_view(*view_, clip_, mesh.bounds()); }

// A mesh added to the environment (the target, for the gripper). Wholly inside the clip
// region, a closed outward-wound one is drawn without its back faces: a ray from the near
// plane enters it through a front face first, and a front and a back face that share a
// silhouette edge cover the same pixel centres (the fill rule does not depend on the
// winding), so the nearest depth is the same at every pixel centre, for half the
// rasterizer's work (a scanned target of 16k triangles).
void GlOracle::draw_environment(const TriangleMesh& mesh) {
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
void GlOracle::begin_environment_draw() {
    glDisable(GL_CULL_FACE);  // the environment counts from both sides (open meshes, planes)
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDrawBuffer(GL_NONE);
}

// Draws an environment mesh with the bound program into the depth buffer.
void GlOracle::draw_into_depth(const GpuMesh& gpu, const char* step, bool cull_back_faces) {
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

const TriangleMesh& GlOracle::cut(const TriangleMesh& mesh) { return cut_.get(mesh, clip_, view_->resolution() / 8); }

void GlOracle::set_conservative_uniforms(const Program& program, int cull) const {
    glUniform2f(program.viewport, static_cast<float>(view_->width()), static_cast<float>(view_->height()));
    glUniform1i(program.cull, cull);
}

// One environment mesh, already cut to the clip region, by the conservative rule.
void GlOracle::draw_conservative_environment(const TriangleMesh& mesh) {
    if (mesh.triangles.empty()) return;
    draw_conservative_environment(upload(mesh));
}

void GlOracle::draw_conservative_environment(const GpuMesh& gpu) {
    const Program& program = conservative_env_.get();
    glUseProgram(program.id);
    set_matrix(program.clip_from_model, view_->clip_from_world());
    set_conservative_uniforms(program, 0);
    draw_into_depth(gpu, "conservative environment pass");
}

// This view's cells as one cut mesh, uploaded for this pass only (the selection changes
// with every view, so it is not worth a cache entry).
void GlOracle::draw_conservative_cells(const CellSet& cells) {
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

void GlOracle::set_clip_uniforms(const Program& program) const {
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
void GlOracle::draw_chunks(const Environment& env) {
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
const GpuChunks& GlOracle::chunks_for(const Environment& env) {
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
void GlOracle::upload_chunks(const ChunkedEnvironment& chunks, GpuMesh& gpu) {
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

}  // namespace visaccess::gl
