#pragma once
// visaccess map SCENE ...: the target's accessibility map (analysis/access_map.hpp), its
// JSON and pictures; with --exact (in visaccess-exact) each direction also on FCL.
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace visaccess {

// map's options as given (checked by cmd_map, with the messages the tests pin).
struct MapCommandLine {
    std::string scene;
    std::optional<std::string> directions, oracle, backend, threads, counts, resolution, json;
    std::vector<std::string> direction, out;
    bool hemisphere = false, conservative = false, strip = false, exact = false;
};
// Its options, help and footer on its CLI11 command.
void add_map_options(CLI::App& command, MapCommandLine& arguments);

// argv is the whole command line (--exact re-runs it in visaccess-exact).
int cmd_map(const MapCommandLine& arguments, char** argv);

}  // namespace visaccess
