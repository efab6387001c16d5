// EGL without a window: a hardware EGL device when one is present (a GPU), else Mesa's
// surfaceless platform (llvmpipe). There is no default framebuffer; we render to an FBO.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "visaccess/core/error.hpp"
#include "visaccess/core/system_library.hpp"
#include "visaccess/oracle/gl/gl_context.hpp"

namespace visaccess {
namespace {

// libEGL's entry points, opened once (system_library.hpp: a missing library is exit 3).
struct EglApi {
    SystemLibrary library{"egl", "libEGL.so.1", "VISACCESS_EGL_LIBRARY", "install libegl1 and libegl-mesa0", no_context};
    decltype(&eglGetProcAddress) get_proc_address = library.function<decltype(get_proc_address)>("eglGetProcAddress");
    decltype(&eglQueryString) query_string = library.function<decltype(query_string)>("eglQueryString");
    decltype(&eglInitialize) initialize = library.function<decltype(initialize)>("eglInitialize");
    decltype(&eglBindAPI) bind_api = library.function<decltype(bind_api)>("eglBindAPI");
    decltype(&eglChooseConfig) choose_config = library.function<decltype(choose_config)>("eglChooseConfig");
    decltype(&eglCreateContext) create_context = library.function<decltype(create_context)>("eglCreateContext");
    decltype(&eglMakeCurrent) make_current = library.function<decltype(make_current)>("eglMakeCurrent");
    decltype(&eglGetError) get_error = library.function<decltype(get_error)>("eglGetError");
    decltype(&eglDestroyContext) destroy_context = library.function<decltype(destroy_context)>("eglDestroyContext");
    decltype(&eglTerminate) terminate = library.function<decltype(terminate)>("eglTerminate");
};

const EglApi& egl() {
    static const EglApi api;  // a throw leaves it unmade: the next call tries again
    return api;
}

template <typename F>
F egl_proc(const char* name) {
    return reinterpret_cast<F>(egl().get_proc_address(name));
}

bool has_extension(const char* list, const char* name) {
    if (!list) return false;
    const std::size_t n = std::strlen(name);
    for (const char* p = std::strstr(list, name); p; p = std::strstr(p + 1, name))
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

// The first EGL device that is not Mesa's software device, if any.
EGLDisplay hardware_device_display(PFNEGLGETPLATFORMDISPLAYEXTPROC get_display) {
    const char* client = egl().query_string(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!has_extension(client, "EGL_EXT_device_enumeration") || !has_extension(client, "EGL_EXT_platform_device"))
        return EGL_NO_DISPLAY;
    auto query_devices = egl_proc<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
    auto device_string = egl_proc<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
    if (!query_devices || !device_string) return EGL_NO_DISPLAY;
    EGLDeviceEXT devices[16];
    EGLint count = 0;
    if (!query_devices(16, devices, &count)) return EGL_NO_DISPLAY;
    for (EGLint i = 0; i < count; ++i) {
        if (has_extension(device_string(devices[i], EGL_EXTENSIONS), "EGL_MESA_device_software")) continue;
        EGLDisplay d = get_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        if (d != EGL_NO_DISPLAY && egl().initialize(d, nullptr, nullptr)) return d;
    }
    return EGL_NO_DISPLAY;
}

class EglContext final : public GlContext {
public:
    EglContext() : GlContext(GlBackend::egl) {
        auto get_display = egl_proc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
        if (!get_display) throw ContextUnavailable("egl: eglGetPlatformDisplayEXT is missing (no EGL_EXT_platform_base)");
        // VISACCESS_EGL_DEVICE=software keeps to Mesa's llvmpipe even where a GPU is present
        // (so OSMesa and EGL can be compared sample for sample).
        const char* device = std::getenv("VISACCESS_EGL_DEVICE");
        const bool software_only = device && std::string(device) == "software";
        display_ = software_only ? EGL_NO_DISPLAY : hardware_device_display(get_display);
        if (display_ == EGL_NO_DISPLAY) {
            display_ = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
            if (display_ == EGL_NO_DISPLAY || !egl().initialize(display_, nullptr, nullptr))
                throw ContextUnavailable("egl: no GPU EGL device and no surfaceless platform (is libegl-mesa0 installed?)");
        }
        if (!egl().bind_api(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API) failed");
        const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
        EGLConfig config = nullptr;
        EGLint configs = 0;
        if (!egl().choose_config(display_, config_attribs, &config, 1, &configs) || configs < 1) {
            if (!has_extension(egl().query_string(display_, EGL_EXTENSIONS), "EGL_KHR_no_config_context"))
                fail("no EGL config renders OpenGL");
            config = EGL_NO_CONFIG_KHR;
        }
        const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                          EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                          EGL_NONE};
        context_ = egl().create_context(display_, config, EGL_NO_CONTEXT, context_attribs);
        if (context_ == EGL_NO_CONTEXT) fail("eglCreateContext failed (no OpenGL 3.3 core profile)");
        if (!egl().make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
            fail("eglMakeCurrent without a surface failed (no EGL_KHR_surfaceless_context)");
        try {
            load_gl([](const char* name) { return reinterpret_cast<void*>(egl().get_proc_address(name)); });
        } catch (...) {
            release();  // the destructor does not run for a throwing constructor
            throw;
        }
    }
    ~EglContext() override { release(); }

private:
    [[noreturn]] void fail(const std::string& what) {
        const EGLint code = egl().get_error();
        release();
        char hex[16];
        std::snprintf(hex, sizeof hex, "0x%04x", static_cast<unsigned>(code));
        throw ContextUnavailable("egl: " + what + " (EGL error " + hex + ")");
    }
    void release() {
        if (display_ == EGL_NO_DISPLAY) return;
        egl().make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (context_ != EGL_NO_CONTEXT) egl().destroy_context(display_, context_);
        egl().terminate(display_);
        display_ = EGL_NO_DISPLAY;
    }

    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<GlContext> make_egl_context() { return std::make_unique<EglContext>(); }

}  // namespace visaccess
