#pragma once
// A current OpenGL 3.3 core context with its entry points loaded through the context's
// own GetProcAddress. One per process (the loaded entry points are global).
#include <memory>
#include <string>

namespace visaccess {

enum class GlBackend { osmesa, egl };

const char* to_string(GlBackend backend);
// The backend used when none is asked for: OSMesa when built, else EGL.
GlBackend default_gl_backend();

class GlContext {
public:
    virtual ~GlContext() = default;
    GlBackend backend() const { return backend_; }
    // "Mesa llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa 22.3.6", from GL itself.
    const std::string& renderer() const { return renderer_; }

protected:
    explicit GlContext(GlBackend backend) : backend_(backend) {}
    // Loads GL through `get_proc` and reads the renderer; throws ContextUnavailable.
    void load_gl(void* (*get_proc)(const char*));

private:
    GlBackend backend_;
    std::string renderer_;
};

// Throws ContextUnavailable naming what is missing (a backend not built, no display, no GL 3.3).
// Sets llvmpipe's threads first (default_rasterizer_threads).
std::unique_ptr<GlContext> make_gl_context(GlBackend backend);

// LP_NUM_THREADS=0 where the environment does not set it: llvmpipe then rasterizes on the
// thread that draws instead of its own threads. An analysis waits for each query's count,
// and on these small draws waking llvmpipe's threads (from idle, on a VM's vCPUs most of
// all) costs more than they save: README, "Rasterizer threads". A value set is kept (the
// counts are the same whatever it is). Mesa reads it when it makes its first screen, once a
// process: it takes effect before the process's first context only.
void default_rasterizer_threads();

// Throws ContextUnavailable(message): how a backend's missing library fails (exit 3).
[[noreturn]] void no_context(const std::string& message);

// Backend factories, defined where the backend is built.
std::unique_ptr<GlContext> make_osmesa_context();
std::unique_ptr<GlContext> make_egl_context();

}  // namespace visaccess
