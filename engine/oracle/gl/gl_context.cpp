#include "visaccess/oracle/gl/gl_context.hpp"

#include <glad/gl.h>

#include <cstdlib>

#include "visaccess/core/error.hpp"

namespace visaccess {

void no_context(const std::string& message) { throw ContextUnavailable(message); }

const char* to_string(GlBackend backend) { return backend == GlBackend::osmesa ? "osmesa" : "egl"; }

GlBackend default_gl_backend() {
#ifdef VISACCESS_HAVE_OSMESA
    return GlBackend::osmesa;
#else
    return GlBackend::egl;
#endif
}

void GlContext::load_gl(void* (*get_proc)(const char*)) {
    const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(get_proc));
    if (version == 0) throw ContextUnavailable(std::string(to_string(backend_)) + ": could not load OpenGL entry points");
    if (GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 33)
        throw ContextUnavailable(std::string(to_string(backend_)) + ": OpenGL 3.3 core is required, got " +
                                 std::to_string(GLAD_VERSION_MAJOR(version)) + "." +
                                 std::to_string(GLAD_VERSION_MINOR(version)));
    const auto text = [](GLenum name) {
        const auto* s = reinterpret_cast<const char*>(glGetString(name));
        return std::string(s ? s : "?");
    };
    renderer_ = text(GL_RENDERER) + ", " + text(GL_VERSION);
}

void default_rasterizer_threads() { ::setenv("LP_NUM_THREADS", "0", /*overwrite=*/0); }

std::unique_ptr<GlContext> make_gl_context(GlBackend backend) {
    default_rasterizer_threads();
    switch (backend) {
    case GlBackend::osmesa:
#ifdef VISACCESS_HAVE_OSMESA
        return make_osmesa_context();
#else
        throw ContextUnavailable("osmesa: this build has no OSMesa backend (configured with VISACCESS_WITH_OSMESA=OFF)");
#endif
    case GlBackend::egl:
#ifdef VISACCESS_HAVE_EGL
        return make_egl_context();
#else
        throw ContextUnavailable("egl: this build has no EGL backend (configured with VISACCESS_WITH_EGL=OFF)");
#endif
    }
    throw ContextUnavailable("unknown GL backend");
}

}  // namespace visaccess
