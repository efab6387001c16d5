#pragma once
// `compare --exact` and `map --exact` run in visaccess-exact, the same command line built
// with the exact checker (FCL): FCL's libraries take about 9 ms to load, which every other
// command would pay. This runs it with the same arguments in this process's place.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace visaccess {

// Beside this executable (or argv[0]'s folder where /proc/self/exe cannot be read);
// `command` names the command in the error when it cannot be run.
[[noreturn]] inline void run_exact_checker(const char* command, char** argv) {
    std::error_code ec;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
    const std::filesystem::path checker =
        (ec ? std::filesystem::path(argv[0]).parent_path() : self.parent_path()) / "visaccess-exact";
    execv(checker.c_str(), argv);
    throw std::runtime_error(std::string(command) + " --exact runs " + checker.string() +
                             " (visaccess with the exact checker): " + std::strerror(errno));
}

}  // namespace visaccess
