#pragma once
// Internal to the cloud writers (not installed).
#include <cstddef>
#include <filesystem>
#include <string>

namespace visaccess::detail {

// A file written beside its target and renamed over it, so a reader sees the old file or the
// whole new one, never a part. Removed on every path that does not commit. Failures throw
// std::runtime_error ("cannot write point cloud 'TARGET': ...").
class AtomicFile {
public:
    explicit AtomicFile(const std::filesystem::path& target);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    void write(const char* data, std::size_t size);
    void commit();

private:
    [[noreturn]] void fail(const std::string& what);
    std::filesystem::path target_;
    std::filesystem::path temp_;
    int fd_ = -1;
    bool committed_ = false;  // the temporary exists from the constructor's return until then
};

}  // namespace visaccess::detail
