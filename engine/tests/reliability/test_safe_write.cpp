// write_file_atomically and safe_file_name (core/safe_write.hpp), issue 11 defects 7 and 8:
// the target gets all of the data or keeps its old content, nothing is written through a
// symlink, a folder or an impossible target is bad input (UsageError), a failure midway
// leaves no temporary, and a user's name never becomes more than one path component.
#include <pthread.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "check.hpp"
#include "visaccess/core/error.hpp"
#include "visaccess/core/safe_write.hpp"

using namespace visaccess;
namespace fs = std::filesystem;

namespace {

struct Scratch {
    fs::path dir;
    Scratch() {
        dir = fs::temp_directory_path() / ("visaccess_test_safe_write_" + std::to_string(::getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    ~Scratch() {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
};

const fs::path& scratch() {
    static const Scratch s;
    return s.dir;
}

std::string contents(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Files in `dir` other than `except`: a temporary left behind shows up here.
std::size_t others(const fs::path& dir, const std::string& except) {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir)) n += e.path().filename() != except;
    return n;
}

fs::path fresh_folder(const std::string& name) {
    const fs::path d = scratch() / name;
    fs::create_directories(d);
    return d;
}

}  // namespace

TEST_CASE(writes_all_of_the_data_and_leaves_no_temporary) {
    const fs::path d = fresh_folder("plain");
    const std::string data(1 << 20, 'x');
    write_file_atomically(d / "out.json", data);
    CHECK(contents(d / "out.json") == data);
    write_file_atomically(d / "out.json", "second");
    CHECK_EQ(contents(d / "out.json"), std::string("second"));
    CHECK_EQ(others(d, "out.json"), 0u);
}

TEST_CASE(creates_missing_parent_folders) {
    const fs::path target = scratch() / "deep" / "er" / "out.json";
    write_file_atomically(target, "{}\n");
    CHECK_EQ(contents(target), std::string("{}\n"));
}

TEST_CASE(a_folder_target_is_bad_input_and_left_alone) {
    const fs::path d = fresh_folder("folder_target");
    fs::create_directories(d / "result");
    CHECK_THROWS(UsageError, write_file_atomically(d / "result", "data"));
    CHECK(fs::is_directory(d / "result"));
    CHECK_EQ(others(d, "result"), 0u);  // no result.tmp or any other temporary
}

TEST_CASE(a_parent_that_is_a_file_is_bad_input) {
    const fs::path d = fresh_folder("parent_file");
    std::ofstream(d / "file") << "not a folder";
    CHECK_THROWS(UsageError, write_file_atomically(d / "file" / "out.json", "data"));
    CHECK_EQ(contents(d / "file"), std::string("not a folder"));
}

TEST_CASE(the_old_guessable_temporary_name_is_never_followed) {
    // Before: --json F wrote F.tmp, following a symlink planted there.
    const fs::path d = fresh_folder("planted");
    fs::create_symlink(d / "victim", d / "out.json.tmp");
    write_file_atomically(d / "out.json", "data");
    CHECK(!fs::exists(d / "victim"));
    CHECK_EQ(contents(d / "out.json"), std::string("data"));
}

TEST_CASE(a_symlink_target_is_replaced_not_written_through) {
    const fs::path d = fresh_folder("symlink_target");
    std::ofstream(d / "victim") << "precious";
    fs::create_symlink(d / "victim", d / "out.json");
    write_file_atomically(d / "out.json", "data");
    CHECK_EQ(contents(d / "victim"), std::string("precious"));
    CHECK(!fs::is_symlink(d / "out.json"));
    CHECK_EQ(contents(d / "out.json"), std::string("data"));
}

TEST_CASE(a_failure_midway_keeps_the_old_file_and_removes_the_temporary) {
    // A file-size limit makes write() fail with EFBIG halfway through, as a full disk would.
    const fs::path d = fresh_folder("midway");
    write_file_atomically(d / "out.json", "old");
    struct sigaction ignore {}, previous {};
    ignore.sa_handler = SIG_IGN;
    sigaction(SIGXFSZ, &ignore, &previous);
    rlimit old_limit{};
    getrlimit(RLIMIT_FSIZE, &old_limit);
    rlimit small = old_limit;
    small.rlim_cur = 4096;
    setrlimit(RLIMIT_FSIZE, &small);
    bool threw_runtime_error = false;
    try {
        write_file_atomically(d / "out.json", std::string(1 << 16, 'y'));
    } catch (const UsageError&) {
    } catch (const std::runtime_error& e) {
        threw_runtime_error = std::string(e.what()).find("cannot write") != std::string::npos;
    }
    setrlimit(RLIMIT_FSIZE, &old_limit);
    sigaction(SIGXFSZ, &previous, nullptr);
    CHECK(threw_runtime_error);  // a machine failure (exit 1), not bad input
    CHECK_EQ(contents(d / "out.json"), std::string("old"));
    CHECK_EQ(others(d, "out.json"), 0u);
}

TEST_CASE(a_read_only_folder_is_bad_input) {
    const fs::path d = fresh_folder("read_only");
    fs::permissions(d, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read | fs::perms::group_exec |
                           fs::perms::others_read | fs::perms::others_exec);
    if (::geteuid() != 0) {
        CHECK_THROWS(UsageError, write_file_atomically(d / "out.json", "data"));
    } else {
        // Root writes into any folder: the write is tried by a child that has given up root
        // for nobody (65534), to whom the folder (r-x for all) is read-only too. Its exit
        // code: 0 refused as bad input, 1 written, 2 another exception, 3 no way to drop root.
        std::fflush(nullptr);
        const pid_t child = ::fork();
        REQUIRE(child >= 0);
        if (child == 0) {
            if (::setgid(65534) != 0 || ::setuid(65534) != 0 || ::geteuid() == 0) ::_exit(3);
            try {
                write_file_atomically(d / "out.json", "data");
                ::_exit(1);
            } catch (const UsageError&) {
                ::_exit(0);
            } catch (...) {
                ::_exit(2);
            }
        }
        int status = 0;
        REQUIRE(::waitpid(child, &status, 0) == child);
        REQUIRE(WIFEXITED(status));
        if (WEXITSTATUS(status) == 3) {
            fs::permissions(d, fs::perms::owner_all);
            SKIP("running as root, and this process may not change its user to nobody");
        }
        CHECK_EQ(WEXITSTATUS(status), 0);
    }
    CHECK(!fs::exists(d / "out.json"));
    fs::permissions(d, fs::perms::owner_all);
}

TEST_CASE(the_signal_mask_is_restored) {
    sigset_t before, after;
    pthread_sigmask(SIG_SETMASK, nullptr, &before);
    write_file_atomically(fresh_folder("mask") / "out.json", "data");
    pthread_sigmask(SIG_SETMASK, nullptr, &after);
    for (int s : {SIGINT, SIGTERM, SIGHUP}) CHECK_EQ(sigismember(&after, s), sigismember(&before, s));
}

// Set by the SIGTERM handler below: whether the target was there, whole, when it ran.
char g_target[4096];
off_t g_expected_size = 0;
volatile sig_atomic_t g_received = 0, g_whole_at_delivery = 0;

TEST_CASE(a_signal_during_the_write_arrives_after_the_rename) {
    // A helper thread sends SIGTERM to this thread as soon as the temporary exists. Held
    // back, it runs its handler only once the target is complete (stat is async-signal-safe).
    const fs::path d = fresh_folder("signal");
    const fs::path target = d / "out.json";
    std::snprintf(g_target, sizeof g_target, "%s", target.c_str());
    const std::string data(64 << 20, 'z');
    g_expected_size = static_cast<off_t>(data.size());
    struct sigaction handler {}, previous {};
    handler.sa_handler = [](int) {
        g_received = 1;
        struct stat st {};
        g_whole_at_delivery = ::stat(g_target, &st) == 0 && st.st_size == g_expected_size;
    };
    sigaction(SIGTERM, &handler, &previous);
    const pthread_t writer = pthread_self();
    bool saw_temporary = false;
    std::thread helper([&] {
        const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
        while (!saw_temporary && std::chrono::steady_clock::now() < until) {
            std::error_code ec;
            for (const auto& e : fs::directory_iterator(d, ec))
                if (e.path().extension() == ".tmp") saw_temporary = true;
        }
        if (saw_temporary) pthread_kill(writer, SIGTERM);
    });
    write_file_atomically(target, data);
    helper.join();
    // A signal sent in the last instant may still be on its way: wait for it, briefly.
    for (int i = 0; i < 1000 && saw_temporary && !g_received; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    sigaction(SIGTERM, &previous, nullptr);
    REQUIRE(saw_temporary);
    CHECK_EQ(static_cast<int>(g_received), 1);
    CHECK_EQ(static_cast<int>(g_whole_at_delivery), 1);
    CHECK_EQ(others(d, "out.json"), 0u);
}

TEST_CASE(safe_file_names_are_one_plain_component) {
    CHECK_EQ(safe_file_name("paper_cereal_box"), std::string("paper_cereal_box"));
    CHECK_EQ(safe_file_name("../../x"), std::string("_.._.._x"));
    CHECK_EQ(safe_file_name("/etc/passwd"), std::string("_etc_passwd"));
    CHECK_EQ(safe_file_name(""), std::string("_"));
    CHECK_EQ(safe_file_name("."), std::string("_."));
    CHECK_EQ(safe_file_name(".."), std::string("_.."));
    CHECK_EQ(safe_file_name(std::string("a\0b", 3)), std::string("a_b"));
    CHECK_EQ(safe_file_name("caf\xc3\xa9 box"), std::string("caf___box"));
    CHECK_EQ(safe_file_name(std::string(500, 'n')).size(), 100u);
    CHECK_EQ(safe_file_name("." + std::string(500, 'n')).size(), 100u);
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
