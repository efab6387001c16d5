// The GL oracle's set-up and its buffers: the context, the framebuffer, the meshes' vertex buffers.
#include "visaccess/oracle/gl/gl_oracle.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "visaccess/core/error.hpp"
#include "visaccess/core/timers.hpp"
#include "visaccess/oracle/gl/gl_checks.hpp"
#include "visaccess/oracle/gl/gl_oracle_impl.hpp"

namespace visaccess {
namespace gl {

// Triangles sent to the rasterizer by environment passes and queries (pictures not counted).
Counter triangles_drawn("gl.triangles_drawn");

namespace {

Counter buffer_allocations("gl.framebuffer_allocations");  // depth and colour buffers (llvmpipe zeroes each)

}  // namespace

GlOracle::GlOracle(GlBackend backend) : context_(make_gl_context(backend)) {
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

GlOracle::~GlOracle() {
    for (auto& [mesh, gpu] : meshes_) delete_buffers(gpu);
    for (auto& e : environments_) delete_buffers(e->gpu);
    if (!queries_.empty()) glDeleteQueries(static_cast<GLsizei>(queries_.size()), queries_.data());
    delete_buffers(far_plane_);
    glDeleteFramebuffers(1, &fbo_);
    glDeleteRenderbuffers(1, &depth_);
    glDeleteRenderbuffers(1, &colour_);
}

RenderedFrame GlOracle::render(const ShadedScene& scene, const PerspectiveCamera& camera) {
    if (!painter_) painter_ = std::make_unique<gl::ScenePainter>();
    RenderedFrame frame = painter_->paint(scene, camera);
    // Queries on the environment prepared before go on where it was drawn.
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    if (view_) glViewport(0, 0, view_->width(), view_->height());
    check_gl("returning from a scene picture");
    return frame;
}

std::string GlOracle::renderer() const {
    return std::string(to_string(context().backend())) + ": " + context().renderer();
}

void GlOracle::reserve(const View& view) {
    if (prepared_since_reserve_) {  // another run (Oracle::reserve)
        reserved_width_ = reserved_height_ = 0;
        prepared_since_reserve_ = false;
    }
    reserved_width_ = std::max(reserved_width_, view.region().x1);
    reserved_height_ = std::max(reserved_height_, view.region().y1);
}

// The viewport is always the view's whole grid, so rasterization is that of the grid
// whatever the framebuffer; the framebuffer need only hold the grid's corner up to the
// far edges of the region, where every draw and query is scissored. llvmpipe bins the
// framebuffer's 64-pixel tiles, and a query's begin and end go to every tile, so a
// smaller framebuffer makes each query cheaper with the same counts.
void GlOracle::ensure_framebuffer(const View& view) {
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
void GlOracle::ensure_colour() {
    if (colour_) return;
    glGenRenderbuffers(1, &colour_);
    attach_colour();
    check_framebuffer();
}

void GlOracle::attach_colour() {
    glBindRenderbuffer(GL_RENDERBUFFER, colour_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_R32F, width_, height_);
    buffer_allocations.add();
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
}

void GlOracle::check_framebuffer() const {
    check_gl("framebuffer allocation");
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        char hex[16];
        std::snprintf(hex, sizeof hex, "0x%04x", static_cast<unsigned>(status));
        throw OracleFailure(std::string("the framebuffer is incomplete (status ") + hex + ")");
    }
}

GpuMesh& GlOracle::upload(const TriangleMesh& mesh) {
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

void GlOracle::fill_buffers(const TriangleMesh& mesh, GpuMesh& gpu) {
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

void GlOracle::delete_buffers(GpuMesh& gpu) {
    glDeleteVertexArrays(1, &gpu.vao);
    glDeleteBuffers(1, &gpu.vbo);
    glDeleteBuffers(1, &gpu.ebo);
}

}  // namespace gl

std::unique_ptr<Oracle> make_gl_oracle(GlBackend backend) { return std::make_unique<gl::GlOracle>(backend); }

}  // namespace visaccess
