// visaccess: the command line. Exit codes: 0 analysis done (whatever the answer),
// 1 anything else, 2 bad input, 3 no GL context.
// main parses the command line (cli/command_line.cpp) and runs the command it names.
#include "cli/analysis_commands.hpp"
#include "cli/cloud_commands.hpp"
#include "cli/command_line.hpp"
#include "cli/map_command.hpp"
#include "cli/moveit_commands.hpp"
#include "cli/world_commands.hpp"
#include "visaccess/core/error.hpp"
#include "visaccess/core/process_memory.hpp"

using namespace visaccess;

int main(int argc, char** argv) {
    prefer_huge_pages_for_the_heap();
    try {
        int help_exit = -1;
        const CommandLine o = parse_command_line(argc, argv, help_exit);
        if (help_exit >= 0) return help_exit;
        if (o.command == "analyze") return cmd_analyze(o);
        if (o.command == "compare") return cmd_compare(o, argv);
        if (o.command == "diff") return cmd_diff(o);
        if (o.command == "render") return cmd_render(o);
        if (o.command == "capture") return cmd_capture(o.capture);
        if (o.command == "octree") return cmd_octree(o.octree);
        if (o.command == "convert-cloud") return cmd_convert_cloud(o.convert_cloud);
        if (o.command == "export-moveit") return cmd_export_moveit(o.export_moveit);
        if (o.command == "map") return cmd_map(o.map, argv);
        return cmd_check(o);
    } catch (...) {
        return report_current_error("visaccess");
    }
}
