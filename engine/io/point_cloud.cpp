#include "visaccess/io/point_cloud.hpp"

// Every byte of a cloud file is treated as hostile: the whole file is read into memory once,
// every count is checked against the bytes that are actually there before anything is
// allocated or looped over, and binary records are decoded with memcpy at checked offsets.
//
// Non-finite coordinates are errors, with one exception: in an organised PCD (HEIGHT > 1)
// a point with a non-finite x, y or z is a pixel without a return, and it is skipped, as
// PCL's removeNaNFromPointCloud does (it tests std::isfinite on x, y and z).

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <memory>
#include <new>
#include <string>
#include <string_view>

#include "clouds/cloud_common.hpp"
#include "clouds/cloud_formats.hpp"
#include "clouds/cloud_text.hpp"

namespace visaccess {
namespace {

using detail::advise_huge_pages;
using detail::errno_text;

struct FileBytes {
    std::unique_ptr<char[]> data;
    std::size_t size = 0;
    std::string_view view() const { return {data.get(), size}; }
};

class FdCloser {
public:
    explicit FdCloser(int fd) : fd_(fd) {}
    ~FdCloser() { ::close(fd_); }
    FdCloser(const FdCloser&) = delete;
    FdCloser& operator=(const FdCloser&) = delete;

private:
    int fd_;
};

FileBytes read_whole_file(const std::filesystem::path& file, const SourceLocation& named_at) {
    const auto fail = [&](const std::string& why) {
        throw InputError(named_at, "cannot read point cloud '" + file.string() + "': " + why);
    };
    // O_NONBLOCK: opening a FIFO must not wait for a writer (it is refused just below).
    const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) fail(errno_text(errno));
    const FdCloser closer(fd);
    struct stat st {};
    if (::fstat(fd, &st) != 0) fail(errno_text(errno));
    if (!S_ISREG(st.st_mode)) fail("not a regular file");
    FileBytes bytes;
    const auto expected = static_cast<std::size_t>(st.st_size);
    try {
        bytes.data = std::make_unique_for_overwrite<char[]>(expected);
    } catch (const std::bad_alloc&) {
        fail("too large to read into memory (" + std::to_string(expected) + " bytes)");
    }
    advise_huge_pages(bytes.data.get(), expected);
    // A file that shrinks while being read gives what was there; one that grows, its old size.
    while (bytes.size < expected) {
        const ssize_t n = ::read(fd, bytes.data.get() + bytes.size, expected - bytes.size);
        if (n < 0) {
            if (errno == EINTR) continue;
            fail(errno_text(errno));
        }
        if (n == 0) break;
        bytes.size += static_cast<std::size_t>(n);
    }
    return bytes;
}

std::string lowercase(std::string s) {
    for (char& c : s)
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return s;
}

}  // namespace

PointCloud read_point_cloud(const std::filesystem::path& file, const SourceLocation& named_at) {
    const std::string extension = lowercase(file.extension().string());
    if (extension != ".ply" && extension != ".pcd" && extension != ".xyz")
        throw InputError(named_at, "point cloud '" + file.string() + "' has " +
                                       (extension.empty() ? std::string("no extension")
                                                          : "an unknown extension " + detail::shown(extension)) +
                                       " (expected .ply, .pcd or .xyz)");
    const FileBytes bytes = read_whole_file(file, named_at);
    const std::string name = file.string();
    if (extension == ".ply") return detail::read_ply(name, bytes.view());
    if (extension == ".pcd") return detail::read_pcd(name, bytes.view());
    return detail::read_xyz(name, bytes.view());
}

}  // namespace visaccess
