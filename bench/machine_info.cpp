#include "machine_info.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <regex>
#include <thread>

namespace visaccess::bench {
namespace {

std::string first_match(const std::string& text, const std::regex& re) {
    std::smatch m;
    return std::regex_search(text, m, re) ? m[1].str() : "unknown";
}

// The first line a command prints, "" when it fails.
std::string command_line(const std::string& command) {
    std::unique_ptr<FILE, int (*)(FILE*)> p(popen(command.c_str(), "r"), pclose);
    if (!p) return "";
    char buf[256] = {};
    if (!std::fgets(buf, sizeof buf, p.get())) return "";
    std::string s = buf;
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    return s;
}

}  // namespace

std::string shell_quoted(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

MachineInfo describe_machine(const std::string& gl_renderer, const std::string& source_dir) {
    MachineInfo m;
    std::ifstream cpuinfo("/proc/cpuinfo");
    for (std::string line; std::getline(cpuinfo, line);)
        if (line.rfind("model name", 0) == 0) {
            m.cpu = line.substr(line.find(':') + 2);
            break;
        }
    if (m.cpu.empty()) m.cpu = "unknown";
    m.cores = std::thread::hardware_concurrency();
    m.mesa = first_match(gl_renderer, std::regex(R"(Mesa ([0-9][0-9.a-z-]*))"));
    m.llvm = first_match(gl_renderer, std::regex(R"(LLVM ([0-9][0-9.]*))"));
    const char* lp = std::getenv("LP_NUM_THREADS");
    m.lp_num_threads = lp ? lp : "unset: 0 (visaccess's default: llvmpipe rasterizes on the drawing thread)";
    const std::string dir = shell_quoted(source_dir);
    m.commit = command_line("git -C " + dir + " rev-parse --short HEAD 2>/dev/null");
    if (m.commit.empty()) m.commit = "unknown (not a git checkout)";
    else if (!command_line("git -C " + dir + " status --porcelain --untracked-files=no 2>/dev/null").empty())
        m.commit += "+dirty";
    return m;
}

Json to_json(const MachineInfo& m) {
    return {{"cpu", m.cpu}, {"cores", m.cores}, {"mesa", m.mesa}, {"llvm", m.llvm},
            {"lp_num_threads", m.lp_num_threads}, {"commit", m.commit}};
}

}  // namespace visaccess::bench
