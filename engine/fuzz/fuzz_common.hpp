#pragma once
// Shared by the libFuzzer targets (and their replays under ctest): a scratch workspace in
// which the bundled data resolves, and the rule that decides what a finding is.
//
// Workspace (one per process, removed at exit):
//   W/scenes/            fuzzed scenes are written here (as scenes/*.yaml sit in the repo)
//   W/scenes/objects/    links to every file of scenes/objects and engine/tests/data/objects
//   W/scenes/grippers/   links to every file of scenes/grippers and engine/tests/data/grippers
//   W/scenes/meshes, clouds, capture_sources -> the repo's folders
//   W/objects, W/grippers, W/meshes -> the ones above (engine/tests/data/scenes name ../objects/...)
// so that the seeds (the bundled scenes, objects and grippers) load as they do in the repo,
// and the fuzzer mutates from inputs that reach deep into the loaders.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>

#include <unistd.h>

#include "visaccess/core/error.hpp"

namespace visaccess::fuzz {

namespace fs = std::filesystem;

inline void link_each_file(const fs::path& from, const fs::path& into) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(from, ec))
        if (e.is_regular_file()) fs::create_symlink(e.path(), into / e.path().filename(), ec);
}

class Workspace {
public:
    Workspace() {
        const fs::path source = VISACCESS_SOURCE_DIR;
        root_ = fs::temp_directory_path() / ("visaccess_fuzz_" + std::to_string(::getpid()));
        fs::remove_all(root_);
        fs::create_directories(root_ / "scenes" / "objects");
        fs::create_directories(root_ / "scenes" / "grippers");
        for (const char* sub : {"objects", "grippers"}) {
            link_each_file(source / "scenes" / sub, root_ / "scenes" / sub);
            link_each_file(source / "engine" / "tests" / "data" / sub, root_ / "scenes" / sub);
            fs::create_directory_symlink(root_ / "scenes" / sub, root_ / sub);
        }
        for (const char* sub : {"meshes", "clouds", "capture_sources"})
            fs::create_directory_symlink(source / "scenes" / sub, root_ / "scenes" / sub);
        fs::create_directory_symlink(root_ / "scenes" / "meshes", root_ / "meshes");
    }
    ~Workspace() {
        std::error_code ec;
        fs::remove_all(root_, ec);
    }
    const fs::path& root() const { return root_; }
    fs::path scenes() const { return root_ / "scenes"; }

private:
    fs::path root_;
};

inline const Workspace& workspace() {
    static const Workspace w;
    return w;
}

inline void write_file(const fs::path& path, std::string_view data) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(data.data(), static_cast<std::streamsize>(data.size()));
    if (!out) {
        std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
        std::abort();
    }
}

inline std::string_view bytes(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

// Bad input must come back as an InputError or a UsageError (exit 2). Anything else - a
// std::exception of another kind (exit 1 for what is the user's mistake), a crash, a
// sanitizer report, a hang or an allocation beyond libFuzzer's limit - is a finding.
template <typename F>
void expect_only_input_errors(F&& run) {
    try {
        run();
    } catch (const InputError&) {
    } catch (const UsageError&) {
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fuzz finding: an exception other than InputError/UsageError: %s\n", e.what());
        std::abort();
    }
}

}  // namespace visaccess::fuzz
