#include "cli/command_line.hpp"

// What each command does (the descriptions its --help shows) and the parser of every
// command's options, with the checks of the analysis commands' values.

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <tuple>
#include <vector>

#include <CLI/CLI.hpp>

#include "visaccess/core/error.hpp"

namespace fs = std::filesystem;

namespace visaccess {
namespace {

// What each command does, beside the options CLI11 lists; the usage line and the options
// are generated from the parser below, so they cannot drift from it.
const char* main_description = R"(Visibility-based grasp accessibility analysis (occlusion queries, orthographic views).

Exit codes: 0 done, 1 failure (or unmet expectations for check), 2 bad input, 3 no GL.)";

const char* analyze_description = R"(Runs the accessibility analysis of each SCENE (a visaccess/scene-1 file, or a folder: its
*.yaml files in name order) and prints, for each access direction in priority order:
retrievable, gripper samples tried, accessible; and the chosen access. Exit code 0
whatever the answer. Several scenes run in one process on one oracle; a scene with bad
input is reported and the others still run (the exit code is then 2).)";

const char* compare_description = R"(Runs the analysis on the GL oracle and asks every query of the ray caster too, on the same
pixel grid. Prints each query's two counts and their difference. Verdicts (zero against
non-zero) must agree exactly, counts within the oracle-agreement tolerance (4 samples +
0.5 %, see engine/compare/tolerance.hpp). On a disagreement writes a PNG of the query's
footprint (magenta: GL only, cyan: ray caster only, red: both, yellow: both with
different layer counts) into DIR (default
visaccess-compare/SCENE_NAME) and exits 1. With quality or clearance, the ray caster also
runs its own bisections: their stand-offs, overlaps and clearances must end within one
pixel of GL's (one-pixel tolerance), the verdicts and the chosen access exactly.

With --exact, decides every query the analysis makes on the exact geometry instead (FCL:
each back face swept toward the camera from the contact tolerance past the workspace, the
environment cut to the clip region; engine/exact/exact_sweep.hpp), for both oracles in both
modes (plain and conservative), and lists each false accept (the oracle says free, the
exact geometry says the sweep meets something) and false reject, with its query and the
obstacle responsible. Exits 1 when the scene's own mode (analysis.conservative, or
--conservative) has a false accept; the other mode's are reported only.)";

const char* render_description = R"(Draws the scene as a person sees it: a perspective, shaded picture through the chosen
oracle (GL by default; --oracle raycast draws it with rays) with the workspace as thin
lines, planes (tan), obstacles (grey), octree cells (by level), a capture's points (by
what the pipeline made of them: plane, object, obstacle) and its sensor's frustum, the
objects (blue) and the target (gold). With --result or --analyze, each access direction
as an arrow coming at the target (green accessible, orange retrievable but no gripper
sample fits, red not retrievable, grey not evaluated) and the gripper at the chosen
sample. World axes (x red, y green, z blue) at the origin, a scale bar along the
workspace's front edge, a caption (scene, target, answer, renderer, camera) and a legend.
The same scene, camera and oracle give the same PNG bytes, whatever LP_NUM_THREADS.)";

const char* diff_description = R"(Compares two visaccess/result-1 files: settings, verdicts, samples tried and the chosen
access exactly; occluded-sample counts within the tolerance (default golden: 4 samples +
0.5 %); stand-offs and clearances within one pixel, overlaps within one pixel over the
finger length (exact: equal). With verdicts (a result of fast counts against one of full
counts), counts only as zero or not, and bisected values exactly; settings.counts is not
compared. Timings, renderer and oracle are not compared. Prints one
line per difference; exit 1 when they differ. A file that is no complete visaccess/result-1
result (a member missing, of the wrong kind or unknown) is bad input: exit 2, naming it.)";

const char* check_description = R"(Checks the scene's expect: block against a fresh analysis, or against a result JSON
written earlier by analyze (--result). Prints each expectation; exit 1 when any is unmet.)";

// Scene arguments as files: a folder stands for its *.yaml files, in name order (so a
// batch's order, and its output, do not depend on the file system).
std::vector<std::string> expand_scene_arguments(const std::vector<std::string>& args) {
    std::vector<std::string> scenes;
    for (const std::string& a : args) {
        if (!fs::is_directory(a)) {
            scenes.push_back(a);
            continue;
        }
        std::vector<std::string> found;
        for (const auto& entry : fs::directory_iterator(a))
            if (entry.is_regular_file() && entry.path().extension() == ".yaml") found.push_back(entry.path().string());
        if (found.empty()) throw UsageError("'" + a + "' is a folder without *.yaml scenes");
        std::sort(found.begin(), found.end());
        scenes.insert(scenes.end(), found.begin(), found.end());
    }
    return scenes;
}

// The options shared by the commands that analyse a scene, as given (checked in parse()).
struct RawOptions {
    std::string backend, threads, max_queries, max_pixels;
};

void add_analysis_options(CLI::App& c, CommandLine& o, RawOptions& raw) {
    c.add_option("--oracle", o.oracle, "gl: OpenGL occlusion queries (default), raycast: the Embree ray caster");
    c.add_option("--backend", raw.backend,
                 "osmesa|egl: the GL context (default osmesa when built; egl uses a GPU device when present, "
                 "unless VISACCESS_EGL_DEVICE=software)");
    c.add_option("--mode", o.mode, "near|far: override analysis.mode");
    c.add_option("--counts", o.counts,
                 "full|fast: override analysis.counts (fast: the same verdicts, blocked objects proved on the CPU "
                 "where they can be (marked proved), else blocked counts from a 3x coarser grid where it decides "
                 "(marked coarse); README, Fast counts)")->type_name("full|fast");
    c.add_option("--priority", o.priorities,
                 "NAME=P: replace the priority of the target's access NAME (repeatable; over analysis.priorities)")
        ->expected(1)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)->type_name("NAME=P");
    c.add_option("--resolution", o.resolution, "override analysis.resolution (metres per pixel)")->type_name("R");
    c.add_flag("--conservative", o.conservative,
               "analysis.conservative: true (no sweep that meets the environment reported free, however thin "
               "the obstacle; README, Conservative mode)");
    c.add_option("--threads", raw.threads, "ray-caster threads (default: all cores); counts do not depend on it")->type_name("N");
    c.add_option("--max-queries", raw.max_queries,
                 "refuse, before any rendering, a scene that may ask more than N occlusion queries (default 100000; "
                 "1 per access instance + 1 per contact sample, more with quality or clearance)")->type_name("N");
    c.add_option("--max-pixels", raw.max_pixels,
                 "refuse a scene whose passes and queries may cover more than N pixels in all (default 1000000000; "
                 "see README, Limits)")->type_name("N");
}

// CLI11 parses; the values are checked here, with the messages the tests pin, and a
// leftover argument (allow_extras) is named the way a user reads it.
void check_leftovers(const CLI::App& c, const std::string& command) {
    for (const std::string& a : c.remaining()) {
        if (!a.empty() && a[0] == '-') throw UsageError("unknown option '" + a + "' for " + command + " (try --help)");
        throw UsageError("unexpected argument '" + a + "'");
    }
}

}  // namespace

CommandLine parse_command_line(int argc, char** argv, int& help_exit) {
    CommandLine o;
    RawOptions raw;
    CLI::App app(main_description, "visaccess");
    app.require_subcommand(0, 1);
    app.set_help_all_flag("--help-all", "every command's options");
    CLI::App* analyze = app.add_subcommand("analyze", "analyse scenes; prints a table, writes the result JSON");
    CLI::App* check = app.add_subcommand("check", "analyse a scene (or read a result) and check its expect: block");
    CLI::App* compare = app.add_subcommand("compare", "run the GL oracle and the ray caster query by query; pictures of disagreements");
    CLI::App* diff = app.add_subcommand("diff", "compare two result JSONs (a golden and a fresh result): verdicts exact, counts within tolerance");
    CLI::App* render = app.add_subcommand("render", "a perspective, shaded PNG of the scene (and of its analysis: arrows, the gripper)");
    // The world-model and cloud commands' options are their own (cli/world_commands.hpp,
    // cli/cloud_commands.hpp); CLI11 parses them and writes their help like every command's.
    CLI::App* octree = app.add_subcommand("octree", "write the scene's emitted octree cells as a PLY (centres, sizes, colour by level)");
    add_octree_options(*octree, o.octree);
    CLI::App* capture = app.add_subcommand("capture", "simulate a range sensor on the scene's geometry; write the sensor-frame cloud as a PLY");
    add_capture_options(*capture, o.capture);
    CLI::App* convert_cloud =
        app.add_subcommand("convert-cloud", "read a point cloud (PLY, PCD, XYZ) and write its points as PLY, PCD (any DATA) or XYZ");
    add_convert_cloud_options(*convert_cloud, o.convert_cloud);
    CLI::App* export_moveit =
        app.add_subcommand("export-moveit", "write the scene's objects, planes, obstacles and octree cells as a MoveIt .scene file");
    add_export_moveit_options(*export_moveit, o.export_moveit);
    CLI::App* map = app.add_subcommand("map", "the target's accessibility map over the sphere of directions: JSON, PNG, SVG");
    add_map_options(*map, o.map);
    CLI::App* help = app.add_subcommand("help", "the options of a command");
    std::string help_topic;
    help->add_option("COMMAND", help_topic);

    analyze->footer(analyze_description);
    analyze->add_option("SCENE", o.scenes, "scene files or folders of them")->required();
    add_analysis_options(*analyze, o, raw);
    analyze->add_option("--json", o.json_out, "write the visaccess/result-1 JSON (- : stdout; the table then goes to stderr); one scene")
        ->type_name("FILE|-");
    analyze->add_option("--grasp", o.grasp_out,
                        "write the chosen access as a moveit_msgs/Grasp in YAML (- : stdout; the table then goes to stderr); "
                        "one scene (docs/formats.md, Grasp)")
        ->type_name("FILE|-");
    analyze->add_option("--json-dir", o.json_dir, "write each scene's result JSON to DIR/SCENE_FILE_STEM.json (any number of scenes)")
        ->type_name("DIR");
    analyze->add_option("--images", o.images,
                        "write a PNG of every query (environment depth | back faces | occluded in red), replacing the q*.png "
                        "pictures of an earlier run there, and scene.png (visaccess render's picture of the scene and its "
                        "answer); with several scenes into DIR/SCENE_FILE_STEM/")
        ->type_name("DIR");
    analyze->add_option("--scene-pictures", o.scene_pictures,
                        "write each scene's picture (as visaccess render --analyze draws it) to DIR/SCENE_FILE_STEM.png, and "
                        "DIR/index.html: a contact sheet of them all, each with its answer and a link to its result JSON "
                        "(with --json-dir)")
        ->type_name("DIR");
    analyze->add_flag("--strip", o.strip, "leave timings and machine-specific fields out of the JSON (as goldens keep it)");

    check->footer(check_description);
    check->add_option("SCENE", o.scenes, "the scene file")->required();
    check->add_option("--result", o.result_in, "check this result JSON instead of a fresh analysis")->type_name("FILE");
    add_analysis_options(*check, o, raw);

    compare->footer(compare_description);
    compare->add_option("SCENE", o.scenes, "the scene file")->required();
    compare->add_option("--images", o.images, "where the pictures of disagreements go")->type_name("DIR");
    compare->add_flag("--exact", o.exact, "decide every query on the exact geometry (FCL) instead of the ray caster");
    add_analysis_options(*compare, o, raw);

    diff->footer(diff_description);
    diff->add_option("RESULTS", o.files, "EXPECTED ACTUAL: two result files, a golden and a fresh one")->expected(2)->required();
    diff->add_option("--tolerance", o.tolerance, "golden (default), agreement, exact, or verdicts (fast counts against full)")
        ->type_name("golden|agreement|exact|verdicts");
    diff->add_option("--exact-on", o.exact_on,
                     "a file naming the renderer the expected result was made on (golden/renderer.txt): where "
                     "ACTUAL's renderer is that one, counts must be equal (tolerance exact)")
        ->type_name("FILE");

    render->footer(render_description);
    render->add_option("SCENE", o.scenes, "the scene file")->required();
    render->add_option("--out", o.picture_out, "the PNG to write")->type_name("FILE.png")->required();
    render->add_option("--camera", o.camera, "the eye, metres, world frame (default: above and in front of the workspace)")
        ->type_name("X,Y,Z");
    render->add_option("--look-at", o.look_at, "the point looked at (default: the workspace's centre)")->type_name("X,Y,Z");
    render->add_option("--width", o.width, "the 3-D view's width in pixels, 16 to 4096 (default 1024)")->type_name("W");
    render->add_option("--height", o.height, "the 3-D view's height in pixels, 16 to 4096 (default 768)")->type_name("H");
    render->add_option("--result", o.result_in, "draw this result JSON's verdicts and chosen grasp (of this scene)")->type_name("FILE");
    render->add_flag("--analyze", o.analyze_first, "analyse the scene first and draw its verdicts and chosen grasp");
    add_analysis_options(*render, o, raw);

    for (CLI::App* c : {analyze, check, compare, diff, render, capture, octree, convert_cloud, export_moveit, map})
        c->allow_extras();
    if (argc < 2) throw UsageError("no command (try 'visaccess --help')");
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        help_exit = 0;
        std::cout << app.help();
        return o;
    } catch (const CLI::CallForAllHelp&) {
        help_exit = 0;
        std::cout << app.help("", CLI::AppFormatMode::All);
        return o;
    } catch (const CLI::ParseError& e) {
        // An unknown command, a missing value or argument: bad usage, exit 2.
        const auto* parsed = app.get_subcommands().empty() ? nullptr : app.get_subcommands().front();
        if (!parsed && !app.remaining().empty())
            throw UsageError("unknown command '" + app.remaining().front() + "'");
        const std::string what = e.what();
        if (parsed == diff && what.find("RESULTS") != std::string::npos)
            throw UsageError("diff needs two result files, EXPECTED and ACTUAL");
        if (parsed && what.find("SCENE is required") != std::string::npos)
            throw UsageError(parsed->get_name() + " needs a SCENE file");
        if (parsed && what.find("--out is required") != std::string::npos)
            throw UsageError(parsed->get_name() + " needs --out " + (parsed == render ? "FILE.png" : parsed == export_moveit ? "FILE.scene" : "FILE.ply"));
        if (parsed == convert_cloud && (what.find("IN is required") != std::string::npos ||
                                        what.find("OUT is required") != std::string::npos))
            throw UsageError("convert-cloud needs IN and OUT files");
        if (parsed == capture && what.find("--camera is required") != std::string::npos)
            throw UsageError("capture needs --camera POSE (try --help)");
        throw UsageError(what);
    }
    if (app.get_subcommands().empty()) {
        if (!app.remaining().empty()) throw UsageError("unknown command '" + app.remaining().front() + "'");
        throw UsageError("no command (try 'visaccess --help')");
    }
    const CLI::App* parsed = app.get_subcommands().front();
    o.command = parsed->get_name();
    if (parsed == help) {
        help_exit = 0;
        const CLI::App* topic = nullptr;
        for (const CLI::App* c : app.get_subcommands({})) if (c->get_name() == help_topic) topic = c;
        std::cout << (topic ? topic->help("visaccess") : app.help());
        return o;
    }
    check_leftovers(*parsed, o.command);
    if (parsed == capture || parsed == octree || parsed == convert_cloud || parsed == export_moveit || parsed == map)
        return o;  // they check their own values

    if (o.oracle != "gl" && o.oracle != "raycast") throw UsageError("--oracle must be gl or raycast");
    if (!raw.backend.empty()) {
        if (raw.backend == "osmesa") o.backend = GlBackend::osmesa;
        else if (raw.backend == "egl") o.backend = GlBackend::egl;
        else throw UsageError("--backend must be osmesa or egl");
    }
    if (!raw.threads.empty()) {
        char* end = nullptr;
        const long t = std::strtol(raw.threads.c_str(), &end, 10);
        if (*end || t < 1 || t > 1024) throw UsageError("--threads must be a whole number from 1 to 1024");
        o.threads = static_cast<unsigned>(t);
    }
    for (const auto& [flag, text, limit] : {std::tuple{"--max-queries", &raw.max_queries, &o.limits.max_queries},
                                            std::tuple{"--max-pixels", &raw.max_pixels, &o.limits.max_pixels}}) {
        if (text->empty()) continue;
        char* end = nullptr;
        errno = 0;
        const unsigned long long n = std::strtoull(text->c_str(), &end, 10);
        if ((*text)[0] == '-' || *end || errno == ERANGE || n < 1)
            throw UsageError(std::string(flag) + " must be a whole number above zero, got '" + *text + "'");
        *limit = n;
    }
    if (o.backend && o.oracle != "gl" && o.command != "compare") throw UsageError("--backend applies to --oracle gl only");
    if (o.threads && o.oracle != "raycast" && o.command != "compare") throw UsageError("--threads applies to --oracle raycast only");
    if (o.command != "diff") {
        if (o.command != "analyze" && o.scenes.size() > 1) throw UsageError("unexpected argument '" + o.scenes[1] + "'");
        o.scenes = expand_scene_arguments(o.scenes);
        o.scene = o.scenes.front();
    }
    if (o.command == "analyze") {
        if (o.json_out && o.json_dir) throw UsageError("--json and --json-dir do not go together");
        if (o.scenes.size() > 1 && o.json_out)
            throw UsageError("--json names one file, for one scene; with " + std::to_string(o.scenes.size()) +
                             " scenes use --json-dir DIR");
        if (o.scenes.size() > 1 && o.grasp_out)
            throw UsageError("--grasp names one file, for one scene; it was given " + std::to_string(o.scenes.size()) + " scenes");
        if (o.grasp_out && o.json_out && *o.grasp_out == "-" && *o.json_out == "-")
            throw UsageError("--json - and --grasp - would both write to stdout: name a file for one of them");
    }
    return o;
}

}  // namespace visaccess
