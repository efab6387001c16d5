#pragma once
// A system library opened at run time rather than linked (libOSMesa, libEGL, Embree): a
// machine without it still starts visaccess, a command that needs it ends naming the
// missing library instead of the dynamic loader's exit 127 before main, and a command that
// does not need it never pays for its loading (libOSMesa's alone is about 80 ms).
#include <string>

namespace visaccess {

class SystemLibrary {
public:
    // Throws the caller's kind of error (no GL context: exit 3) with the message.
    using Fail = void (*)(const std::string& message);

    // Opens `file` (a soname, or a path), or the file named by the environment variable
    // `override_variable` when set. Global symbols, so that an LD_PRELOAD library still
    // interposes them as it would a linked one. Fails with `install_hint` when it cannot.
    SystemLibrary(const char* what, const char* file, const char* override_variable, const char* install_hint, Fail fail);

    // The entry point `name`, as the process resolves it (a preloaded definition first);
    // fails when there is none.
    template <typename F>
    F function(const char* name) const {
        return reinterpret_cast<F>(address(name));
    }

private:
    void* address(const char* name) const;
    std::string what_, file_;
    Fail fail_;
};

}  // namespace visaccess
