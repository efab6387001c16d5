#include "visaccess/oracle/gl/gl_library.hpp"

#include <dlfcn.h>

#include <cstdlib>

#include "visaccess/core/error.hpp"

namespace visaccess {

GlLibrary::GlLibrary(const char* backend, const char* file, const char* override_variable, const char* install_hint)
    : backend_(backend) {
    const char* chosen = std::getenv(override_variable);
    file_ = chosen && *chosen ? chosen : file;
    // Never closed: Mesa keeps threads and state past its last context.
    if (!dlopen(file_.c_str(), RTLD_NOW | RTLD_GLOBAL)) {
        const char* why = dlerror();
        throw ContextUnavailable(backend_ + ": cannot load " + file_ + " (" + (why ? why : "dlopen failed") + "); " +
                                 install_hint + ", or name the library with " + override_variable);
    }
}

void* GlLibrary::address(const char* name) const {
    void* p = dlsym(RTLD_DEFAULT, name);
    if (!p) throw ContextUnavailable(backend_ + ": " + file_ + " has no " + name);
    return p;
}

}  // namespace visaccess
