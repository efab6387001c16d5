#pragma once
// The commands on point-cloud files themselves:
//   visaccess convert-cloud IN OUT [--data ascii|binary|binary_compressed]
#include <string>
#include <vector>

namespace visaccess {

extern const char* const convert_cloud_help;

// Takes the arguments after the command's name and returns the exit code; errors are thrown
// (UsageError, InputError, ...) for main's report_current_error.
int cmd_convert_cloud(const std::vector<std::string>& args);

}  // namespace visaccess
