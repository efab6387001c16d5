#include "visaccess/oracle/gl/gl_scene_render.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "visaccess/core/error.hpp"
#include "visaccess/oracle/gl/gl_checks.hpp"

namespace visaccess::gl {
namespace {

// Positions arrive as offsets from the eye (float keeps them exact near the camera).
const char* vertex_shader = R"(#version 330 core
layout(location = 0) in vec3 offset;
layout(location = 1) in vec3 colour_in;
uniform mat4 clip_from_eye_offset;
flat out vec3 colour;
void main() {
    gl_Position = clip_from_eye_offset * vec4(offset, 1.0);
    colour = colour_in;
})";

const char* fragment_shader = R"(#version 330 core
flat in vec3 colour;
out vec4 fragment;
void main() { fragment = vec4(colour, 1.0); })";

// Framebuffer objects of one picture, deleted on every way out.
struct PictureTarget {
    GLuint fbo = 0, colour = 0, depth = 0;
    PictureTarget(int w, int h) {
        glGenFramebuffers(1, &fbo);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        glGenRenderbuffers(1, &colour);
        glBindRenderbuffer(GL_RENDERBUFFER, colour);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
        glGenRenderbuffers(1, &depth);
        glBindRenderbuffer(GL_RENDERBUFFER, depth);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, w, h);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    }
    ~PictureTarget() {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glDeleteFramebuffers(1, &fbo);
        glDeleteRenderbuffers(1, &colour);
        glDeleteRenderbuffers(1, &depth);
    }
};

}  // namespace

ScenePainter::ScenePainter() {
    const GLuint v = compile(GL_VERTEX_SHADER, vertex_shader), f = compile(GL_FRAGMENT_SHADER, fragment_shader);
    program_ = glCreateProgram();
    glAttachShader(program_, v);
    glAttachShader(program_, f);
    glLinkProgram(program_);
    glDeleteShader(v);
    glDeleteShader(f);
    GLint ok = 0;
    glGetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (!ok) throw OracleFailure("linking the scene picture program failed");
    clip_from_eye_offset_ = glGetUniformLocation(program_, "clip_from_eye_offset");
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    check_gl("scene picture set-up");
}

ScenePainter::~ScenePainter() {
    glDeleteBuffers(1, &vbo_);
    glDeleteVertexArrays(1, &vao_);
    glDeleteProgram(program_);
}

RenderedFrame ScenePainter::paint(const ShadedScene& scene, const PerspectiveCamera& camera) {
    GLint max_size = 0, dims[2] = {0, 0};
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
    max_size = std::min({max_size, dims[0], dims[1]});
    if (camera.width < 1 || camera.height < 1 || camera.width > max_size || camera.height > max_size)
        throw OracleFailure("a " + std::to_string(camera.width) + " x " + std::to_string(camera.height) +
                            " picture is beyond this GL's largest framebuffer (" + std::to_string(max_size) + ")");

    // Interleaved offset (3 floats) and colour (3 floats in [0, 1]) per corner.
    std::vector<float> data;
    data.reserve(scene.triangles.size() * 18);
    for (std::size_t i = 0; i < scene.triangles.size(); ++i) {
        for (const Vec3& p : scene.triangles[i]) {
            const Vec3 q = p - camera.eye;
            data.insert(data.end(), {float(q.x()), float(q.y()), float(q.z())});
            for (std::uint8_t c : scene.colours[i]) data.push_back(c / 255.0f);
        }
    }
    const PictureTarget target(camera.width, camera.height);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw OracleFailure("the scene picture's framebuffer is incomplete");
    glViewport(0, 0, camera.width, camera.height);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_CULL_FACE);  // both sides: planes and open meshes are seen from either
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_CLAMP);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDrawBuffer(GL_COLOR_ATTACHMENT0);
    glClearColor(scene.background[0] / 255.0f, scene.background[1] / 255.0f, scene.background[2] / 255.0f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glUseProgram(program_);
    const std::array<float, 16> m = camera.clip_from_eye_offset();
    glUniformMatrix4fv(clip_from_eye_offset_, 1, GL_FALSE, m.data());
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STREAM_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<const void*>(3 * sizeof(float)));
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(scene.triangles.size() * 3));
    check_gl("drawing the scene picture");

    const std::size_t n = static_cast<std::size_t>(camera.width) * camera.height;
    std::vector<std::uint8_t> rgb(n * 3);
    std::vector<float> depth(n);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, camera.width, camera.height, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
    glReadPixels(0, 0, camera.width, camera.height, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindVertexArray(0);
    glDrawBuffer(GL_NONE);
    check_gl("reading the scene picture back");

    // GL's rows go up; pictures' go down. Window depth back to distance along the view axis.
    RenderedFrame frame;
    frame.width = camera.width;
    frame.height = camera.height;
    frame.rgb.resize(n * 3);
    frame.depth.resize(n);
    const double a = (camera.far + camera.near) / (camera.far - camera.near);
    const double b = 2.0 * camera.far * camera.near / (camera.far - camera.near);
    for (int y = 0; y < camera.height; ++y) {
        const std::size_t from = static_cast<std::size_t>(camera.height - 1 - y) * camera.width, to = static_cast<std::size_t>(y) * camera.width;
        std::copy_n(rgb.begin() + from * 3, camera.width * 3, frame.rgb.begin() + to * 3);
        for (int x = 0; x < camera.width; ++x) {
            const float d = depth[from + x];
            frame.depth[to + x] = d >= 1.0f ? RenderedFrame::nothing : static_cast<float>(b / (a - (2.0 * d - 1.0)));
        }
    }
    return frame;
}

}  // namespace visaccess::gl
