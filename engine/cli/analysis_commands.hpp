#pragma once
// The commands on the analysis's options (cli/command_line.hpp), each in its own file:
//   visaccess analyze SCENE...          analyze_command.cpp
//   visaccess check SCENE               check_command.cpp
//   visaccess compare SCENE [--exact]   compare_command.cpp
//   visaccess render SCENE --out PNG    render_command.cpp
//   visaccess diff EXPECTED ACTUAL      diff_command.cpp
// Each returns the exit code; errors are thrown (UsageError, InputError, ...) for main's
// report_current_error.
#include "cli/command_line.hpp"

namespace visaccess {

int cmd_analyze(const CommandLine& o);
int cmd_check(const CommandLine& o);
// argv is the whole command line (--exact re-runs it in visaccess-exact).
int cmd_compare(const CommandLine& o, char** argv);
int cmd_render(const CommandLine& o);
int cmd_diff(const CommandLine& o);

}  // namespace visaccess
