#pragma once
// The project's source folder, for tests that read its scenes, goldens and data.
#include <cstdlib>
#include <filesystem>

namespace visaccess::test {

inline std::filesystem::path source_dir() {
    // ctest sets VISACCESS_TEST_DATA (engine/tests/data); run by hand, this file's folder.
    if (const char* d = std::getenv("VISACCESS_TEST_DATA")) return std::filesystem::path(d) / ".." / ".." / "..";
    return std::filesystem::path(__FILE__).parent_path() / ".." / "..";
}

}  // namespace visaccess::test
