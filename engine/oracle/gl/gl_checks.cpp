#include "visaccess/oracle/gl/gl_checks.hpp"

#include <string>

#include "visaccess/core/error.hpp"

namespace visaccess::gl {
namespace {

const char* gl_error_name(GLenum e) {
    switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "unknown GL error";
    }
}

// The first error message of GL's debug output since the last check (debug builds).
std::string& debug_message() {
    static std::string message;
    return message;
}

#ifndef NDEBUG
void GLAD_API_PTR on_debug_message(GLenum, GLenum type, GLuint, GLenum, GLsizei, const GLchar* text, const void*) {
    if (type == GL_DEBUG_TYPE_ERROR && debug_message().empty()) debug_message() = text;
}
#endif

}  // namespace

// Checked after every step in every build: a failed step must never read as "0 samples".
// Debug builds also report the driver's own words, through KHR_debug where it is offered.
void check_gl(const char* step) {
    const GLenum e = glGetError();
    std::string detail;
    detail.swap(debug_message());
    if (e != GL_NO_ERROR || !detail.empty()) {
        while (glGetError() != GL_NO_ERROR) {}
        throw OracleFailure(std::string("OpenGL error ") + (e != GL_NO_ERROR ? gl_error_name(e) : "(debug output)") +
                            " in " + step + (detail.empty() ? "" : ": " + detail));
    }
}

void enable_debug_output() {
#ifndef NDEBUG
    if (GLAD_GL_KHR_debug) {
        glEnable(GL_DEBUG_OUTPUT);
        glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);  // the message arrives inside the failing call
        glDebugMessageCallback(on_debug_message, nullptr);
    }
#endif
}

GLuint compile(GLenum type, const std::string& text) {
    const GLuint s = glCreateShader(type);
    const char* source = text.c_str();
    glShaderSource(s, 1, &source, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        throw OracleFailure(std::string("GLSL compile failed: ") + log);
    }
    return s;
}

void clear_debug_message() { debug_message().clear(); }

}  // namespace visaccess::gl
