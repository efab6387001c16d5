// What makes a visaccess process start fast: linked GL programs kept between processes
// (program_store.hpp) and the heap on huge pages (process_memory.hpp); and what makes its
// analyses wait less: llvmpipe rasterizing on the drawing thread (gl_context.hpp).
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "check.hpp"
#include "scratch_dir.hpp"
#include "visaccess/analysis/analysis.hpp"
#include "visaccess/compare/result_diff.hpp"
#include "visaccess/compare/tolerance.hpp"
#include "visaccess/core/process_memory.hpp"
#include "visaccess/core/timers.hpp"
#include "visaccess/io/scene_loader.hpp"
#include "visaccess/oracle/gl/gl_oracle.hpp"
#include "visaccess/oracle/gl/program_store.hpp"

using namespace visaccess;
namespace fs = std::filesystem;

namespace {

// Sets (or, with nullptr, unsets) an environment variable for the scope.
struct ScopedEnv {
    std::string name;
    std::optional<std::string> old;
    ScopedEnv(const char* n, const char* value) : name(n) {
        if (const char* o = std::getenv(n)) old = o;
        value ? ::setenv(n, value, 1) : ::unsetenv(n);
    }
    ~ScopedEnv() { old ? ::setenv(name.c_str(), old->c_str(), 1) : ::unsetenv(name.c_str()); }
};

std::string read_all(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write_all(const fs::path& p, const std::string& data) { std::ofstream(p, std::ios::binary) << data; }

// The threads llvmpipe started to rasterize in this process ("llvmpipe-0", "llvmpipe-1", ...).
std::size_t llvmpipe_threads() {
    std::size_t n = 0;
    for (const auto& task : fs::directory_iterator("/proc/self/task"))
        if (read_all(task.path() / "comm").rfind("llvmpipe-", 0) == 0) ++n;
    return n;
}

// A GL oracle on OSMesa, or a skip where there is none.
std::unique_ptr<Oracle> osmesa_oracle() {
    try {
        return make_gl_oracle(GlBackend::osmesa);
    } catch (const ContextUnavailable& e) {
        SKIP(std::string("no osmesa context: ") + e.what());
    }
}

}  // namespace

TEST_CASE(a_program_binary_is_read_back_only_under_its_whole_key) {
    const test::ScratchDir t("test_start_up");
    const ProgramBinaryStore store(t.dir / "programs");
    const ProgramBinary binary{0x8764, std::string("\x01\x00\x02 binary", 10)};
    CHECK(!store.load("driver\nsources").has_value());  // nothing kept yet
    store.store("driver\nsources", binary);
    const auto back = store.load("driver\nsources");
    CHECK(back.has_value());
    CHECK_EQ(back->format, binary.format);
    CHECK(back->bytes == binary.bytes);

    // A file found under another key's name (a digest collision, a renamed file) is not it.
    fs::copy_file(store.file_for("driver\nsources"), store.file_for("driver\nother sources"));
    CHECK(!store.load("driver\nother sources").has_value());
    // Cut short, or grown, or not ours: nothing.
    const std::string whole = read_all(store.file_for("driver\nsources"));
    for (const std::string& bad : {whole.substr(0, whole.size() - 1), whole + "x", std::string("not a binary"),
                                   std::string()}) {
        write_all(store.file_for("driver\nsources"), bad);
        CHECK(!store.load("driver\nsources").has_value());
    }
    // A folder that cannot be made (a file is in its way) is no failure: nothing is kept.
    write_all(t.dir / "blocked", "a file");
    const ProgramBinaryStore blocked(t.dir / "blocked" / "programs");
    blocked.store("k", binary);
    CHECK(!blocked.load("k").has_value());
}

TEST_CASE(the_store_folder_follows_the_environment) {
    ScopedEnv disable("MESA_SHADER_CACHE_DISABLE", nullptr);
    {
        ScopedEnv a("VISACCESS_CACHE_DIR", "/somewhere"), b("XDG_CACHE_HOME", "/xdg"), c("HOME", "/home/u");
        CHECK(ProgramBinaryStore::from_environment().folder() == fs::path("/somewhere/programs"));
    }
    {
        ScopedEnv a("VISACCESS_CACHE_DIR", ""), b("XDG_CACHE_HOME", "/xdg"), c("HOME", "/home/u");
        CHECK(ProgramBinaryStore::from_environment().folder() == fs::path("/xdg/visaccess/programs"));
    }
    {
        ScopedEnv a("VISACCESS_CACHE_DIR", nullptr), b("XDG_CACHE_HOME", nullptr), c("HOME", "/home/u");
        CHECK(ProgramBinaryStore::from_environment().folder() == fs::path("/home/u/.cache/visaccess/programs"));
    }
    {
        ScopedEnv a("VISACCESS_CACHE_DIR", nullptr), b("XDG_CACHE_HOME", nullptr), c("HOME", nullptr);
        CHECK(!ProgramBinaryStore::from_environment().enabled());
    }
    for (const char* off : {"true", "1", "TRUE", "yes"}) {
        ScopedEnv a("VISACCESS_CACHE_DIR", "/somewhere"), b("MESA_SHADER_CACHE_DISABLE", off);
        CHECK(!ProgramBinaryStore::from_environment().enabled());
    }
    ScopedEnv a("VISACCESS_CACHE_DIR", "/somewhere"), b("MESA_SHADER_CACHE_DISABLE", "false");
    CHECK(ProgramBinaryStore::from_environment().enabled());
}

// Three oracles in turn on one fresh folder: the first compiles and keeps its programs, the
// second reads them, the third finds them damaged (the driver refuses them) and compiles
// again; all three count alike, in plain and in conservative mode (a geometry shader).
TEST_CASE(gl_programs_kept_by_one_oracle_are_read_by_the_next_and_count_alike) {
    const test::ScratchDir t("test_start_up");
    ScopedEnv dir("VISACCESS_CACHE_DIR", t.dir.c_str()), enabled("MESA_SHADER_CACHE_DISABLE", nullptr);
    World world = load_scene(std::string(VISACCESS_SCENES) + "/paper_cereal_box.yaml");
    const auto run = [&](std::uint64_t& compiled, std::uint64_t& read) {
        std::unique_ptr<Oracle> gl;
        try {
            gl = make_gl_oracle(GlBackend::osmesa);
        } catch (const ContextUnavailable& e) {
            SKIP(std::string("no osmesa context: ") + e.what());
        }
        const StatsSnapshot before = StatsSnapshot::now();
        std::vector<AnalysisResult> results;
        for (const bool conservative : {false, true}) {
            world.settings.conservative = conservative;
            results.push_back(analyse(world, *gl));
        }
        const StatsSnapshot spent = StatsSnapshot::now().since(before);
        compiled = spent.counter("gl.programs_compiled");
        read = spent.counter("gl.programs_read");
        return results;
    };
    std::uint64_t compiled = 0, read = 0;
    const auto first = run(compiled, read);
    CHECK(compiled >= 3u);  // the environment's, the body's, conservative mode's
    CHECK_EQ(read, 0u);
    std::size_t files = 0;
    for (const auto& entry : fs::directory_iterator(t.dir / "programs")) files += entry.is_regular_file();
    CHECK_EQ(files, compiled);

    const auto second = run(compiled, read);
    CHECK_EQ(compiled, 0u);
    CHECK_EQ(read, files);
    for (const auto& entry : fs::directory_iterator(t.dir / "programs")) {  // the last bytes flipped
        std::string bytes = read_all(entry.path());
        for (std::size_t i = bytes.size() - 16; i < bytes.size(); ++i) bytes[i] = static_cast<char>(~bytes[i]);
        write_all(entry.path(), bytes);
    }
    const auto third = run(compiled, read);
    CHECK_EQ(compiled, files);
    CHECK_EQ(read, 0u);
    for (std::size_t i = 0; i < first.size(); ++i) {
        CHECK(diff_results(first[i], second[i], exact_counts).empty());
        CHECK(diff_results(first[i], third[i], exact_counts).empty());
    }
}

// The heap's free top is marked for huge pages, and a large block comes from it, not from
// a mapping of its own.
TEST_CASE(the_heap_is_marked_for_huge_pages) {
    ScopedEnv tunables("GLIBC_TUNABLES", nullptr);
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
    SKIP("a sanitizer's allocator stands in for glibc's malloc here");
#endif
    const std::string thp = read_all("/sys/kernel/mm/transparent_hugepage/enabled");
    if (thp.empty() || thp.find("[never]") != std::string::npos)
        SKIP("this kernel offers no transparent huge pages (" + thp + ")");
    prefer_huge_pages_for_the_heap();
    const std::size_t size = std::size_t{8} << 20;
    char* block = static_cast<char*>(std::malloc(size));
    CHECK(block != nullptr);
    // Its head may lie below the first 2 MiB boundary of the marked part: its middle is in it.
    const auto at = reinterpret_cast<std::uintptr_t>(block) + size / 2;
    std::istringstream smaps(read_all("/proc/self/smaps"));
    std::string mapping;
    bool inside = false, eligible = false;
    for (std::string l; std::getline(smaps, l);) {
        unsigned long from = 0, to = 0;
        if (std::sscanf(l.c_str(), "%lx-%lx ", &from, &to) == 2) {
            inside = from <= at && at < to;
            if (inside) mapping = l;
        } else if (inside && l.rfind("THPeligible:", 0) == 0) {
            eligible = l.find('1') != std::string::npos;
        }
    }
    std::printf("block at %p in: %s\n", static_cast<void*>(block), mapping.c_str());
    CHECK(mapping.find("[heap]") != std::string::npos);  // not a mapping of its own
    CHECK(eligible);
    std::free(block);
}

// Unset, LP_NUM_THREADS becomes 0 before the first context: llvmpipe starts no threads of
// its own (each case runs in a process of its own, so this oracle makes the first screen).
TEST_CASE(llvmpipe_rasterizes_on_the_drawing_thread_where_LP_NUM_THREADS_is_unset) {
    const ScopedEnv lp("LP_NUM_THREADS", nullptr);
    const auto gl = osmesa_oracle();
    const char* set = std::getenv("LP_NUM_THREADS");
    CHECK(set != nullptr);
    CHECK_EQ(std::string(set ? set : ""), std::string("0"));
    CHECK_EQ(llvmpipe_threads(), std::size_t{0});
}

// A value the user set is llvmpipe's: two threads of its own.
TEST_CASE(an_LP_NUM_THREADS_set_is_kept) {
    const ScopedEnv lp("LP_NUM_THREADS", "2");
    const auto gl = osmesa_oracle();
    CHECK_EQ(std::string(std::getenv("LP_NUM_THREADS")), std::string("2"));
    CHECK_EQ(llvmpipe_threads(), std::size_t{2});
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
