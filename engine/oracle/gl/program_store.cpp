#include "visaccess/oracle/gl/program_store.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <strings.h>

#include "visaccess/core/safe_write.hpp"

namespace visaccess {
namespace {

constexpr char magic[] = "visaccess-program-binary 1\n";

bool set_true(const char* value) {
    if (!value) return false;
    for (const char* yes : {"1", "true", "yes", "on"})
        if (strcasecmp(value, yes) == 0) return true;
    return false;
}

std::optional<std::filesystem::path> nonempty_path(const char* value) {
    if (!value || !*value) return std::nullopt;
    return std::filesystem::path(value);
}

std::uint64_t digest(const std::string& text) {  // FNV-1a: a file name, not a check
    std::uint64_t h = 1469598103934665603ull;
    for (const unsigned char c : text) h = (h ^ c) * 1099511628211ull;
    return h;
}

void append_u64(std::string& out, std::uint64_t v) {
    for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

// Reads a little-endian u64 at `at`, advancing it; false past the end.
bool read_u64(const std::string& in, std::size_t& at, std::uint64_t& v) {
    if (in.size() < at || in.size() - at < 8) return false;
    v = 0;
    for (int i = 0; i < 8; ++i) v |= std::uint64_t(static_cast<unsigned char>(in[at + i])) << (8 * i);
    at += 8;
    return true;
}

}  // namespace

ProgramBinaryStore ProgramBinaryStore::from_environment() {
    if (set_true(std::getenv("MESA_SHADER_CACHE_DISABLE"))) return ProgramBinaryStore();
    std::optional<std::filesystem::path> root = nonempty_path(std::getenv("VISACCESS_CACHE_DIR"));
    if (!root) {
        if (auto xdg = nonempty_path(std::getenv("XDG_CACHE_HOME")))
            root = *xdg / "visaccess";
        else if (auto home = nonempty_path(std::getenv("HOME")))
            root = *home / ".cache" / "visaccess";
    }
    if (!root) return ProgramBinaryStore();
    return ProgramBinaryStore(*root / "programs");
}

std::filesystem::path ProgramBinaryStore::file_for(const std::string& key) const {
    char name[32];
    std::snprintf(name, sizeof name, "%016llx.bin", static_cast<unsigned long long>(digest(key)));
    return folder_.value_or(std::filesystem::path()) / name;
}

std::optional<ProgramBinary> ProgramBinaryStore::load(const std::string& key) const {
    if (!folder_) return std::nullopt;
    std::ifstream file(file_for(key), std::ios::binary);
    if (!file) return std::nullopt;
    const std::string in((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    const std::size_t magic_size = sizeof magic - 1;
    if (in.compare(0, magic_size, magic) != 0) return std::nullopt;
    std::size_t at = magic_size;
    std::uint64_t key_size = 0, format = 0, size = 0;
    if (!read_u64(in, at, key_size) || in.size() - at < key_size || in.compare(at, key_size, key) != 0 ||
        key_size != key.size())
        return std::nullopt;
    at += key_size;
    if (!read_u64(in, at, format) || !read_u64(in, at, size) || size == 0 || in.size() - at != size) return std::nullopt;
    return ProgramBinary{static_cast<std::uint32_t>(format), in.substr(at)};
}

void ProgramBinaryStore::store(const std::string& key, const ProgramBinary& binary) const noexcept {
    if (!folder_ || binary.bytes.empty()) return;
    try {
        std::string out(magic);
        append_u64(out, key.size());
        out += key;
        append_u64(out, binary.format);
        append_u64(out, binary.bytes.size());
        out += binary.bytes;
        write_file_atomically(file_for(key), out);
    } catch (...) {  // a read-only or full cache folder: the next process compiles again
    }
}

}  // namespace visaccess
