#pragma once
// The visaccess command line as parsed (CommandLine): the options of the commands that
// analyse a scene (analyze, check, compare, render) and of diff, checked when parsed; the
// other commands' as given, for them to check (cli/world_commands.hpp, cloud_commands.hpp,
// moveit_commands.hpp, map_command.hpp).
#include <optional>
#include <string>
#include <vector>

#include "cli/cloud_commands.hpp"
#include "cli/map_command.hpp"
#include "cli/moveit_commands.hpp"
#include "cli/world_commands.hpp"
#include "visaccess/analysis/work_bound.hpp"
#include "visaccess/oracle/gl/gl_context.hpp"
#include "visaccess/report/scene_picture.hpp"

namespace visaccess {

struct CommandLine {
    std::string command;
    std::string scene;                // the scene of this run
    std::vector<std::string> scenes;  // analyze: every scene asked for, folders expanded
    std::string oracle = "gl";
    std::optional<GlBackend> backend;
    std::optional<std::string> json_out, grasp_out, json_dir, result_in, mode, counts, resolution, images, tolerance, exact_on;
    std::vector<std::string> files;  // diff's two results
    std::vector<std::string> priorities;  // --priority NAME=P, in the order given
    unsigned threads = 0;
    WorkLimits limits;
    bool strip = false, conservative = false, exact = false;
    // render
    std::optional<std::string> picture_out, camera, look_at, scene_pictures;
    int width = ScenePictureOptions{}.width, height = ScenePictureOptions{}.height;
    bool analyze_first = false;
    // The world-model and cloud commands' own options (cli/world_commands.hpp, cloud_commands.hpp).
    CaptureArguments capture;
    OctreeArguments octree;
    ConvertCloudArguments convert_cloud;
    ExportMoveitArguments export_moveit;
    MapCommandLine map;
};

// Parses and checks argv (UsageError, exit 2, for bad usage). Where it printed help instead
// (--help, --help-all, help COMMAND), help_exit is set to the exit code (0).
CommandLine parse_command_line(int argc, char** argv, int& help_exit);

}  // namespace visaccess
