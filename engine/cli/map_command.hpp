#pragma once
// visaccess map SCENE ...: the target's accessibility map (analysis/access_map.hpp), its
// JSON and pictures; with --exact (in visaccess-exact) each direction also on FCL.
#include <string>
#include <vector>

namespace visaccess {

extern const char* const map_help;

// The arguments after `map`; argv is the whole command line (--exact re-runs it in visaccess-exact).
int cmd_map(const std::vector<std::string>& args, char** argv);

}  // namespace visaccess
