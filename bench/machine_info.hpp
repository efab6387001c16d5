#pragma once
// What a timing report must say about the machine it ran on.
#include <string>

#include "visaccess/report/result_json.hpp"

namespace visaccess::bench {

struct MachineInfo {
    std::string cpu;             // /proc/cpuinfo's model name
    unsigned cores = 0;          // hardware threads
    std::string mesa, llvm;      // from the GL renderer string
    std::string lp_num_threads;  // the variable, or how llvmpipe chooses without it
    std::string commit;          // of the source tree, "+dirty" when it has changes
};

// `gl_renderer` as gl_renderer() gives it: "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa 22.3.6".
MachineInfo describe_machine(const std::string& gl_renderer, const std::string& source_dir);
Json to_json(const MachineInfo& m);

// `s` as one word for /bin/sh (single-quoted), for the commands the report runs.
std::string shell_quoted(const std::string& s);

}  // namespace visaccess::bench
