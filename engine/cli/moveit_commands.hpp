#pragma once
// visaccess export-moveit SCENE --out FILE.scene: the scene's world as a MoveIt planning scene.
#include <string>

#include <CLI/CLI.hpp>

namespace visaccess {

// export-moveit's arguments as given (checked by cmd_export_moveit).
struct ExportMoveitArguments {
    std::string scene, out;
};
// Its options, help and footer on its CLI11 command.
void add_export_moveit_options(CLI::App& command, ExportMoveitArguments& arguments);

// Returns the exit code, throws for main's report_current_error (UsageError, InputError, ...).
int cmd_export_moveit(const ExportMoveitArguments& arguments);

}  // namespace visaccess
