#pragma once
// The commands on point-cloud files themselves:
//   visaccess convert-cloud IN OUT [--data ascii|binary|binary_compressed]
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace visaccess {

// convert-cloud's arguments as given (checked by cmd_convert_cloud).
struct ConvertCloudArguments {
    std::string in, out;
    std::optional<std::string> data;
};
// Its options, help and footer on its CLI11 command.
void add_convert_cloud_options(CLI::App& command, ConvertCloudArguments& arguments);

// Returns the exit code; errors are thrown (UsageError, InputError, ...) for main's
// report_current_error.
int cmd_convert_cloud(const ConvertCloudArguments& arguments);

}  // namespace visaccess
