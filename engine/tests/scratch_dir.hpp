#pragma once
// A folder of a test's own under the system's temporary folder, named after the test and
// the process (so parallel ctest entries never share one), empty when made and removed,
// with whatever it holds, when it goes.
#include <filesystem>
#include <string>
#include <system_error>
#include <unistd.h>

namespace visaccess::test {

struct ScratchDir {
    std::filesystem::path dir;
    explicit ScratchDir(const std::string& name)
        : dir(std::filesystem::temp_directory_path() / ("visaccess_" + name + "_" + std::to_string(::getpid()))) {
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    ~ScratchDir() {
        std::error_code ignored;
        std::filesystem::remove_all(dir, ignored);
    }
};

}  // namespace visaccess::test
