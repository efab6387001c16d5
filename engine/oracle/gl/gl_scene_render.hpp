#pragma once
// The GL oracle's scene pictures (Oracle::render): flat-coloured triangles, depth test
// LESS, into a framebuffer of its own; the oracle's framebuffer and buffers are untouched.
#include <glad/gl.h>

#include "visaccess/oracle/shaded_render.hpp"

namespace visaccess::gl {

class ScenePainter {
public:
    ScenePainter();  // needs the oracle's context current; compiles its program
    ~ScenePainter();
    ScenePainter(const ScenePainter&) = delete;
    ScenePainter& operator=(const ScenePainter&) = delete;
    // Throws OracleFailure on any GL error or a picture beyond the renderbuffer limit.
    RenderedFrame paint(const ShadedScene& scene, const PerspectiveCamera& camera);

private:
    GLuint program_ = 0, vao_ = 0, vbo_ = 0;
    GLint clip_from_eye_offset_ = -1;
};

}  // namespace visaccess::gl
