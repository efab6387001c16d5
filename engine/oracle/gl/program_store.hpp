#pragma once
// Linked GL programs kept on disk between processes (ARB_get_program_binary). Mesa's first
// glCompileShader in a process builds the IR of every GLSL built-in function, about 20 ms
// on llvmpipe whether or not its own shader cache holds the shader; a program read back
// with glProgramBinary compiles nothing. The driver checks what it reads (Mesa embeds its
// build's identity), so a binary from another driver or version is refused and the program
// compiled again; the key below keeps such binaries apart in the first place.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace visaccess {

struct ProgramBinary {
    std::uint32_t format = 0;  // the driver's GLenum binary format
    std::string bytes;
};

class ProgramBinaryStore {
public:
    // The folder $VISACCESS_CACHE_DIR, else $XDG_CACHE_HOME/visaccess, else
    // $HOME/.cache/visaccess, each with programs/ under it; no store when
    // MESA_SHADER_CACHE_DISABLE is set true (a measurement without Mesa's cache is one
    // without this one too) or when no folder can be named.
    static ProgramBinaryStore from_environment();
    explicit ProgramBinaryStore(std::optional<std::filesystem::path> folder = std::nullopt) : folder_(std::move(folder)) {}

    bool enabled() const { return folder_.has_value(); }
    const std::optional<std::filesystem::path>& folder() const { return folder_; }

    // `key` names the driver (vendor, renderer, version) and holds the program's sources:
    // the file is found by its digest and used only when the whole key it holds is equal.
    // Nothing on any failure (missing, unreadable, truncated, another key).
    std::optional<ProgramBinary> load(const std::string& key) const;
    // Best effort and atomic (a concurrent reader sees the old file or the new one): a
    // store that cannot be written costs the next process a compile, nothing more.
    void store(const std::string& key, const ProgramBinary& binary) const noexcept;

    // The file that holds (or would hold) `key`'s program.
    std::filesystem::path file_for(const std::string& key) const;

private:
    std::optional<std::filesystem::path> folder_;
};

}  // namespace visaccess
