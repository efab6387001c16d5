#include "atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <random>
#include <stdexcept>

#include "cloud_common.hpp"

namespace visaccess::detail {

AtomicFile::AtomicFile(const std::filesystem::path& target) : target_(target) {
    const std::filesystem::path folder = target.parent_path();
    static std::atomic<std::uint64_t> serial{0};
    std::uint64_t seed = static_cast<std::uint64_t>(::getpid()) << 32;
    seed ^= static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
    try {
        seed ^= static_cast<std::uint64_t>(std::random_device{}()) << 16;
    } catch (const std::exception&) {
        // No entropy source: the pid, the clock and the serial still make names unique here.
    }
    std::mt19937_64 random(seed + serial.fetch_add(1));
    for (int attempt = 0; attempt < 100; ++attempt) {
        char suffix[17];
        std::snprintf(suffix, sizeof suffix, "%016llx", static_cast<unsigned long long>(random()));
        std::string temp_name = ".";  // hidden, and never matching the target's extension
        temp_name += target.filename().string();
        temp_name += '.';
        temp_name += suffix;
        temp_name += ".tmp";
        temp_ = folder / temp_name;
        // O_EXCL: never write into a file someone else created; mode 0666 less the umask, as any new file.
        fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (fd_ >= 0) return;
        if (errno != EEXIST) fail("cannot create a temporary file in the target's folder");
    }
    fail("cannot find an unused temporary file name in the target's folder");
}

AtomicFile::~AtomicFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!committed_) ::unlink(temp_.c_str());
}

void AtomicFile::write(const char* data, std::size_t size) {
    while (size > 0) {
        const ssize_t n = ::write(fd_, data, size);
        if (n < 0) {
            if (errno == EINTR) continue;
            fail("write failed");
        }
        data += n;
        size -= static_cast<std::size_t>(n);
    }
}

void AtomicFile::commit() {
    if (::fsync(fd_) != 0) fail("fsync failed");
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) fail("close failed");
    if (::rename(temp_.c_str(), target_.c_str()) != 0) fail("cannot rename the temporary file over it");
    committed_ = true;
    // Make the rename itself durable; a folder that cannot be synced changes nothing above.
    const std::filesystem::path folder = target_.parent_path().empty() ? "." : target_.parent_path();
    const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
}

void AtomicFile::fail(const std::string& what) {
    const int error = errno;
    throw std::runtime_error("cannot write point cloud '" + target_.string() + "': " + what + ": " +
                             errno_text(error));
}

}  // namespace visaccess::detail
