#pragma once
// visaccess export-moveit SCENE --out FILE.scene: the scene's world as a MoveIt planning scene.
#include <string>
#include <vector>

namespace visaccess {

extern const char* const export_moveit_help;

// The arguments after the command's name; returns the exit code, throws for main's
// report_current_error (UsageError, InputError, ...).
int cmd_export_moveit(const std::vector<std::string>& args);

}  // namespace visaccess
