// OSMesa: Mesa's off-screen context (llvmpipe on the CPU). Removed from Mesa 25.1; EGL
// is its successor.
#include <GL/osmesa.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "visaccess/core/error.hpp"
#include "visaccess/core/system_library.hpp"
#include "visaccess/oracle/gl/gl_context.hpp"

namespace visaccess {
namespace {

// libOSMesa's entry points, opened once (system_library.hpp: a missing library is exit 3).
struct OsmesaApi {
    SystemLibrary library{"osmesa", "libOSMesa.so.8", "VISACCESS_OSMESA_LIBRARY", "install libosmesa6", no_context};
    decltype(&OSMesaCreateContextAttribs) create_context = library.function<decltype(create_context)>("OSMesaCreateContextAttribs");
    decltype(&OSMesaMakeCurrent) make_current = library.function<decltype(make_current)>("OSMesaMakeCurrent");
    decltype(&OSMesaGetProcAddress) get_proc_address = library.function<decltype(get_proc_address)>("OSMesaGetProcAddress");
    decltype(&OSMesaDestroyContext) destroy_context = library.function<decltype(destroy_context)>("OSMesaDestroyContext");
};

const OsmesaApi& osmesa() {
    static const OsmesaApi api;  // a throw leaves it unmade: the next call tries again
    return api;
}

class OsmesaContext final : public GlContext {
public:
    OsmesaContext() : GlContext(GlBackend::osmesa) {
        // Mesa 22's OSMesa crashes (SIGSEGV inside OSMesaCreateContextAttribs) when
        // GALLIUM_DRIVER names a driver it lacks, instead of failing: asked first.
        const char* driver = std::getenv("GALLIUM_DRIVER");
        if (driver && *driver && std::string(driver) != "llvmpipe" && std::string(driver) != "softpipe")
            throw ContextUnavailable(std::string("osmesa: GALLIUM_DRIVER=") + driver +
                                     " names no driver that OSMesa has (llvmpipe, softpipe)");
        const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0,
                               OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                               OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
        const OsmesaApi& api = osmesa();
        context_ = api.create_context(attribs, nullptr);
        if (!context_) throw ContextUnavailable("osmesa: OSMesaCreateContextAttribs failed (no OpenGL 3.3 core profile)");
        // Rendering goes to our own framebuffer object; this buffer only makes the context current.
        buffer_.assign(4, 0);
        if (!api.make_current(context_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
            api.destroy_context(context_);
            throw ContextUnavailable("osmesa: OSMesaMakeCurrent failed");
        }
        try {
            load_gl([](const char* name) { return reinterpret_cast<void*>(osmesa().get_proc_address(name)); });
        } catch (...) {
            api.destroy_context(context_);  // the destructor does not run for a throwing constructor
            throw;
        }
    }
    ~OsmesaContext() override { osmesa().destroy_context(context_); }

private:
    OSMesaContext context_ = nullptr;
    std::vector<unsigned char> buffer_;
};

}  // namespace

std::unique_ptr<GlContext> make_osmesa_context() { return std::make_unique<OsmesaContext>(); }

}  // namespace visaccess
