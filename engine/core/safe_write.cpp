#include "visaccess/core/safe_write.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <random>
#include <stdexcept>

#include "visaccess/core/error.hpp"

namespace visaccess {
namespace fs = std::filesystem;

namespace {

// Failures that say the target can never be written as given (bad input, exit 2), as
// against failures of the machine midway (exit 1).
bool is_bad_target(int error) {
    switch (error) {
        case EACCES: case EPERM: case EROFS: case ENAMETOOLONG: case ENOTDIR: case EISDIR: case ELOOP: case ENOENT:
        case EEXIST:
            return true;
        default:
            return false;
    }
}

[[noreturn]] void fail(const fs::path& target, const std::string& what, int error) {
    const std::string message = "cannot write '" + target.string() + "': " + what + ": " + std::strerror(error);
    if (is_bad_target(error)) throw UsageError(message);
    throw std::runtime_error(message);
}

// Holds SIGINT, SIGTERM and SIGHUP back for its lifetime; one that arrives meanwhile is
// delivered when it ends, after the temporary has been renamed or removed.
class HeldSignals {
public:
    HeldSignals() {
        sigset_t held;
        sigemptyset(&held);
        for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&held, s);
        pthread_sigmask(SIG_BLOCK, &held, &previous_);
    }
    ~HeldSignals() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }
    HeldSignals(const HeldSignals&) = delete;
    HeldSignals& operator=(const HeldSignals&) = delete;

private:
    sigset_t previous_;
};

// The temporary file: closed and removed unless committed (renamed over the target).
class Temporary {
public:
    Temporary(const fs::path& target) : target_(target) {
        const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
        // NAME_MAX is 255 on Linux: a long target name is cut in its temporary's name.
        std::string stem = target.filename().string();
        if (stem.size() > 200) stem.resize(200);
        std::random_device entropy;
        std::uniform_int_distribution<int> pick(0, 61);
        static constexpr char alphabet[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
        for (int attempt = 0; attempt < 100; ++attempt) {
            std::string suffix(6, 'x');
            for (char& c : suffix) c = alphabet[pick(entropy)];
            path_ = folder / ("." + stem + "." + suffix + ".tmp");
            // O_EXCL | O_NOFOLLOW: never an existing file, never through a symlink.
            fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
            if (fd_ >= 0) return;
            if (errno != EEXIST) fail(target_, "cannot create a temporary file in '" + folder.string() + "'", errno);
        }
        fail(target_, "no free temporary name in '" + folder.string() + "' after 100 tries", EEXIST);
    }
    ~Temporary() {
        if (fd_ >= 0) ::close(fd_);
        if (!committed_) ::unlink(path_.c_str());
    }
    Temporary(const Temporary&) = delete;
    Temporary& operator=(const Temporary&) = delete;

    void write(std::string_view data) {
        while (!data.empty()) {
            const ssize_t n = ::write(fd_, data.data(), data.size());
            if (n < 0) {
                if (errno == EINTR) continue;
                fail(target_, "writing '" + path_.string() + "'", errno);
            }
            data.remove_prefix(static_cast<std::size_t>(n));
        }
    }

    void commit() {
        // The data reaches the disk before the name does: after a crash the target is
        // either the old file or the whole new one, never empty.
        if (::fsync(fd_) != 0) fail(target_, "syncing '" + path_.string() + "'", errno);
        const int fd = fd_;
        fd_ = -1;
        if (::close(fd) != 0) fail(target_, "closing '" + path_.string() + "'", errno);
        if (::rename(path_.c_str(), target_.c_str()) != 0) fail(target_, "renaming '" + path_.string() + "' over it", errno);
        committed_ = true;
        // The rename itself is made durable by syncing the folder; some file systems cannot
        // sync a folder (EINVAL), and the file is whole either way, so this is best effort.
        const fs::path folder = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
        const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        if (dir >= 0) {
            ::fsync(dir);
            ::close(dir);
        }
    }

private:
    fs::path target_, path_;
    int fd_ = -1;
    bool committed_ = false;
};

}  // namespace

void write_file_atomically(const fs::path& target, std::string_view data) {
    if (target.empty() || !target.has_filename()) throw UsageError("cannot write '" + target.string() + "': not a file name");
    std::error_code ec;
    if (fs::is_directory(target, ec)) throw UsageError("cannot write '" + target.string() + "': it is a folder");
    if (target.has_parent_path()) {
        fs::create_directories(target.parent_path(), ec);
        if (ec) fail(target, "cannot create the folder '" + target.parent_path().string() + "'", ec.value());
        if (!fs::is_directory(target.parent_path(), ec))
            throw UsageError("cannot write '" + target.string() + "': '" + target.parent_path().string() + "' is not a folder");
    }
    const HeldSignals held;
    Temporary tmp(target);
    tmp.write(data);
    tmp.commit();
}

std::string safe_file_name(std::string_view name) {
    std::string out;
    for (const char c : name) {
        const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                           c == '_' || c == '.';
        out += plain ? c : '_';
        if (out.size() == 100) break;
    }
    // "", ".", ".." and hidden names: a leading '_' makes each an ordinary name.
    if (out.empty() || out[0] == '.') out.insert(out.begin(), '_');
    if (out.size() > 100) out.resize(100);
    return out;
}

}  // namespace visaccess
