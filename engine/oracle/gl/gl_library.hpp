#pragma once
// A GL system library (libOSMesa, libEGL) opened at run time rather than linked: a machine
// without it still starts visaccess (the ray caster, diff), and a GL command ends with exit 3
// naming the missing library instead of the dynamic loader's exit 127 before main.
#include <string>

namespace visaccess {

class GlLibrary {
public:
    // Opens `file` (a soname, or a path), or the file named by the environment variable
    // `override_variable` when set. Global symbols, so that an LD_PRELOAD library still
    // interposes them as it would a linked one. Throws ContextUnavailable with `install_hint`.
    GlLibrary(const char* backend, const char* file, const char* override_variable, const char* install_hint);

    // The entry point `name`, as the process resolves it (a preloaded definition first);
    // throws ContextUnavailable when there is none.
    template <typename F>
    F function(const char* name) const {
        return reinterpret_cast<F>(address(name));
    }

private:
    void* address(const char* name) const;
    std::string backend_, file_;
};

}  // namespace visaccess
