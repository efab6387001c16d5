#pragma once
// The commands that look at a scene's world model rather than analyse it:
//   visaccess octree SCENE --out cells.ply      the emitted octree cells, for any viewer
//   visaccess capture SCENE --camera ... --out cloud.ply   a simulated range capture
#include <string>
#include <vector>

namespace visaccess {

extern const char* const octree_help;
extern const char* const capture_help;

// Each takes the arguments after the command's name and returns the exit code; errors are
// thrown (UsageError, InputError, ...) for main's report_current_error.
int cmd_octree(const std::vector<std::string>& args);
int cmd_capture(const std::vector<std::string>& args);

}  // namespace visaccess
