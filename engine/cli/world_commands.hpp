#pragma once
// The commands that look at a scene's world model rather than analyse it:
//   visaccess octree SCENE --out cells.ply      the emitted octree cells, for any viewer
//   visaccess capture SCENE --camera ... --out cloud.ply   a simulated range capture
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace visaccess {

extern const char* const octree_help;

// capture's options as given (checked by cmd_capture, with the messages the tests pin).
struct CaptureArguments {
    std::string scene, camera, out;
    std::optional<std::string> look_at, width, height, fov, noise, seed, max_range;
};
// capture's options, help and footer on its CLI11 command.
void add_capture_options(CLI::App& command, CaptureArguments& arguments);

// Each takes the arguments after the command's name and returns the exit code; errors are
// thrown (UsageError, InputError, ...) for main's report_current_error.
// "1,2.5,-3" as numbers; UsageError naming `flag` for anything else.
std::vector<double> parse_number_list(const std::string& flag, const std::string& text);

int cmd_octree(const std::vector<std::string>& args);
int cmd_capture(const CaptureArguments& arguments);

}  // namespace visaccess
