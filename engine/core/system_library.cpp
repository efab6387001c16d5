#include "visaccess/core/system_library.hpp"

#include <dlfcn.h>

#include <cstdlib>

namespace visaccess {

SystemLibrary::SystemLibrary(const char* what, const char* file, const char* override_variable, const char* install_hint,
                             Fail fail)
    : what_(what), fail_(fail) {
    const char* chosen = std::getenv(override_variable);
    file_ = chosen && *chosen ? chosen : file;
    // Never closed: Mesa keeps threads and state past its last context, Embree its TBB.
    if (!dlopen(file_.c_str(), RTLD_NOW | RTLD_GLOBAL)) {
        const char* why = dlerror();
        fail_(what_ + ": cannot load " + file_ + " (" + (why ? why : "dlopen failed") + "); " + install_hint +
              ", or name the library with " + override_variable);
    }
}

void* SystemLibrary::address(const char* name) const {
    void* p = dlsym(RTLD_DEFAULT, name);
    if (!p) fail_(what_ + ": " + file_ + " has no " + name);
    return p;
}

}  // namespace visaccess
