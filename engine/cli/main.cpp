// visaccess: the command line. Exit codes: 0 analysis done (whatever the answer),
// 1 anything else, 2 bad input, 3 no GL context.
#include <algorithm>
#include <cerrno>
#include <tuple>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "visaccess/analysis/analysis.hpp"
#include "visaccess/analysis/expectation.hpp"
#include "visaccess/analysis/grasp_output.hpp"
#include "visaccess/analysis/result_json.hpp"
#include "visaccess/analysis/work_bound.hpp"
#include "cli/cloud_commands.hpp"
#include "cli/moveit_commands.hpp"
#include "cli/map_command.hpp"
#include "cli/world_commands.hpp"
#include "visaccess/compare/paired_oracle.hpp"
#include "visaccess/compare/result_diff.hpp"
#include "visaccess/core/error.hpp"
#include "visaccess/core/process_memory.hpp"
#include "visaccess/core/safe_write.hpp"
#if VISACCESS_WITH_EXACT
#include "visaccess/exact/query_judge.hpp"
#else
#include <unistd.h>
#endif
#include "visaccess/io/scene_loader.hpp"
#include "visaccess/oracle/gl/gl_oracle.hpp"
#include "visaccess/world/query_bodies.hpp"
#include "visaccess/oracle/raycast/raycast_oracle.hpp"
#include "visaccess/report/contact_sheet.hpp"
#include "visaccess/report/query_picture.hpp"
#include "visaccess/report/scene_picture.hpp"
#include "visaccess/report/summary.hpp"

namespace fs = std::filesystem;
using namespace visaccess;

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

struct Options {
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

void add_analysis_options(CLI::App& c, Options& o, RawOptions& raw) {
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

Options parse(int argc, char** argv, int& help_exit) {
    Options o;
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

void apply_overrides(const Options& o, World& world) {
    if (o.mode) {
        if (*o.mode == "near") world.settings.mode = Mode::near;
        else if (*o.mode == "far") world.settings.mode = Mode::far;
        else throw UsageError("--mode must be near or far");
    }
    if (o.counts) {
        if (*o.counts == "full") world.settings.counts = Counts::full;
        else if (*o.counts == "fast") world.settings.counts = Counts::fast;
        else throw UsageError("--counts must be full or fast");
    }
    if (o.resolution) {
        char* end = nullptr;
        const double r = std::strtod(o.resolution->c_str(), &end);
        if (*end || !(r > 0) || !std::isfinite(r)) throw UsageError("--resolution must be a number above zero (metres)");
        if (auto defect = grid_defect(world.workspace, r)) throw UsageError("--resolution " + *o.resolution + ": " + *defect);
        world.settings.resolution = r;
    }
    for (const std::string& p : o.priorities) {
        const auto eq = p.rfind('=');  // a name may hold '=', a number not
        const std::string name = p.substr(0, eq == std::string::npos ? 0 : eq);
        const std::string value = eq == std::string::npos ? "" : p.substr(eq + 1);
        char* end = nullptr;
        const double priority = std::strtod(value.c_str(), &end);
        if (eq == std::string::npos || name.empty() || value.empty() || *end || !std::isfinite(priority))
            throw UsageError("--priority " + p + ": expected NAME=P with P a finite number");
        if (!set_priority(world, name, priority))
            throw UsageError("--priority " + p + ": the target '" + world.target_object().id + "' has no access '" + name + "'");
    }
    // The side tolerance's default follows the mode: a scene fine in plain mode may erode a
    // thin body inside out in conservative mode. The loader checked the scene's own value.
    const double side = side_tolerance(world.settings);
    if (o.conservative) world.settings.conservative = true;
    if (side_tolerance(world.settings) != side)
        if (auto defect = side_erosion_defect(world)) throw UsageError(world.source + ": " + *defect);
}

// Refused before any rendering (and before a GL context is made): a scene that asks for
// more work than the limits allow, with the count, the limit and the option that raises it.
void check_work(const Options& o, const World& world) {
    WorkBound w = query_bound(world);
    const std::uint64_t per_sample = queries_per_sample(world);
    const std::string of = " (" + std::to_string(w.access) + " access instances, " + std::to_string(w.samples) +
                           " contact samples at " + std::to_string(per_sample) + (per_sample == 1 ? " query" : " queries") +
                           " each)";
    if (w.queries > o.limits.max_queries)
        throw UsageError(o.scene + ": the analysis may ask up to " + std::to_string(w.queries) + " occlusion queries" + of +
                         "; the limit is " + std::to_string(o.limits.max_queries) + " (raise it with --max-queries N)");
    w = analysis_work_bound(world);
    if (w.pixels > o.limits.max_pixels)
        throw UsageError(o.scene + ": the analysis may cover up to " + std::to_string(w.pixels) + " pixels" + of +
                         "; the limit is " + std::to_string(o.limits.max_pixels) + " (raise it with --max-pixels N)");
}

std::unique_ptr<Oracle> make_oracle(const Options& o) {
    if (o.oracle == "raycast") return make_raycast_oracle(o.threads);
    return make_gl_oracle(o.backend.value_or(default_gl_backend()));
}

// A unique temporary beside the target, synced, then renamed (core/safe_write.hpp): a
// reader never sees half a file, and no temporary is left behind.
void write_atomically(const fs::path& path, const std::string& text) { write_file_atomically(path, text); }

void load(const Options& o, World& world) {
    world = load_scene(o.scene);
    apply_overrides(o, world);
}

// `oracle` is made on first use and kept: a batch of scenes shares one oracle (one GL context).
AnalysisResult run_analysis(const Options& o, World& world, std::unique_ptr<Oracle>& oracle,
                            const AnalysisOptions& options = {}) {
    load(o, world);
    check_work(o, world);
    if (!oracle) oracle = make_oracle(o);
    return analyse(world, *oracle, options);
}

// A picture's name says the query: the sample, and a stand-off or growth step in micrometres.
std::string sample_suffix(const QueryId& id) {
    std::string suffix = id.sample ? "_s" + std::to_string(*id.sample) : "";
    const auto um = [](double m) { return std::to_string(std::llround(m * 1e6)) + "um"; };
    if (id.stand_off > 0) suffix += "_back" + um(id.stand_off);
    if (id.grown > 0) suffix += "_grown" + um(id.grown);
    if (id.coarse) suffix += "_coarse";
    return suffix;
}

// The message of the exception being handled (call from a catch block).
std::string current_error_text() {
    try {
        throw;
    } catch (const std::exception& e) {
        return e.what();
    } catch (...) {
        return "unknown failure";
    }
}

// With --scene-pictures: the scene's picture, and its entry on the contact sheet.
ContactSheetEntry write_scene_picture(const Options& o, const World& world, const AnalysisResult& r, Oracle& oracle) {
    const fs::path dir(*o.scene_pictures);
    const std::string stem = fs::path(o.scene).stem().string();
    write_png(dir / (stem + ".png"), render_scene_picture(world, &r, oracle).image);
    ContactSheetEntry e{world.name, o.scene, stem + ".png", scene_answer(&r), "", false};
    if (o.json_out && *o.json_out != "-") e.result = fs::relative(fs::absolute(*o.json_out), fs::absolute(dir)).string();
    return e;
}

int analyze_one(const Options& o, std::unique_ptr<Oracle>& oracle, std::vector<ContactSheetEntry>* sheet = nullptr) {
    // Refused before the analysis runs, not after it.
    if (o.json_out && *o.json_out != "-" && fs::is_directory(*o.json_out))
        throw UsageError("--json " + *o.json_out + ": it is a folder; name a file to write the result to");
    if (o.grasp_out && *o.grasp_out != "-" && fs::is_directory(*o.grasp_out))
        throw UsageError("--grasp " + *o.grasp_out + ": it is a folder; name a file to write the grasp to");
    World world;
    AnalysisOptions options;
    std::size_t pictures = 0;
    if (o.images) {
        fs::create_directories(*o.images);
        // Pictures of an earlier run (ours, by name) would mix with these: they go first.
        const std::regex ours(R"(q[0-9]{2,}_.*\.png)");
        for (const auto& entry : fs::directory_iterator(*o.images))
            if (entry.is_regular_file() && std::regex_match(entry.path().filename().string(), ours)) fs::remove(entry.path());
        options.pictures = true;
        options.observer = [&](const QueryId& id, const View& view, std::uint64_t, const QueryPicture* picture) {
            write_png(fs::path(*o.images) / query_picture_name(pictures++, id.direction, id.body, sample_suffix(id)),
                      render_query_picture(*picture, {world.name, id.direction, id.body, id.sample, view.resolution(),
                                                              id.stand_off, id.grown}));
        };
    }
    const AnalysisResult r = run_analysis(o, world, oracle, options);
    // The scene and its answer as a person sees them, beside the pictures of its queries.
    if (o.images) write_png(fs::path(*o.images) / "scene.png", render_scene_picture(world, &r, *oracle, {}).image);
    if (sheet) sheet->push_back(write_scene_picture(o, world, r, *oracle));
    const bool json_to_stdout = o.json_out && *o.json_out == "-";
    const bool grasp_to_stdout = o.grasp_out && *o.grasp_out == "-";
    std::ostream& out = json_to_stdout || grasp_to_stdout ? std::cerr : std::cout;
    print_summary(out, r);
    if (o.images) out << "wrote " << pictures << " query pictures and scene.png to " << *o.images << "\n";
    if (o.json_out) {
        const std::string text = (o.strip ? stripped_result_json(r) : Json(r)).dump(2) + "\n";
        if (json_to_stdout) std::cout << text;
        else write_atomically(*o.json_out, text);
    }
    if (o.grasp_out) {
        // The chosen access as a moveit_msgs/Grasp (analysis/grasp_output.hpp).
        const std::optional<Grasp> grasp = chosen_grasp(world, r);
        if (grasp)
            for (const std::string& note : grasp->notes) std::cerr << "visaccess: warning: " << world.name << ": " << note << "\n";
        const std::string text = grasp_yaml(grasp);
        if (grasp_to_stdout) std::cout << text;
        else write_atomically(*o.grasp_out, text);
    }
    return 0;
}

// analyze SCENE...: every scene in this process on one oracle, in the order given. With
// --json-dir each result goes to DIR/STEM.json; a scene's bad input is reported and the
// batch goes on (exit 2 at the end); no GL context (exit 3) ends it.
int cmd_analyze(const Options& o) {
    std::map<std::string, std::string> stems;
    for (const std::string& scene : o.scenes) {
        const std::string stem = fs::path(scene).stem().string();
        if (!stems.emplace(stem, scene).second && (o.json_dir || (o.images && o.scenes.size() > 1)))
            throw UsageError("'" + scene + "' and '" + stems[stem] + "' would write the same " + stem + ".json");
    }
    if (o.json_dir) fs::create_directories(*o.json_dir);
    if (o.scene_pictures) fs::create_directories(*o.scene_pictures);
    std::vector<ContactSheetEntry> sheet;
    // The contact sheet lists every scene asked for, a failed one with its error.
    const auto write_sheet = [&] {
        if (!o.scene_pictures) return;
        write_atomically(fs::path(*o.scene_pictures) / "index.html", contact_sheet_html("visaccess scenes", sheet));
    };
    std::unique_ptr<Oracle> oracle;
    const auto one = [&](const std::string& scene) {
        Options run = o;
        run.scene = scene;
        const std::string stem = fs::path(scene).stem().string();
        if (o.json_dir) run.json_out = (fs::path(*o.json_dir) / (stem + ".json")).string();
        if (o.images && o.scenes.size() > 1) run.images = (fs::path(*o.images) / stem).string();
        return analyze_one(run, oracle, o.scene_pictures ? &sheet : nullptr);
    };
    if (o.scenes.size() == 1) {
        const int rc = one(o.scenes.front());
        write_sheet();
        return rc;
    }
    int worst = 0;
    std::size_t failed = 0;
    for (const std::string& scene : o.scenes) {
        int rc = 0;
        try {
            rc = one(scene);
        } catch (...) {
            const std::string error = current_error_text();
            rc = report_current_error("visaccess");
            if (rc == 3) return rc;  // no GL: no other scene can run either
            sheet.push_back({fs::path(scene).stem().string(), scene, "", error, "", true});
        }
        failed += rc != 0;
        worst = std::max(worst, rc);
    }
    write_sheet();
    std::cout << "analysed " << o.scenes.size() << " scenes, " << failed << " with errors\n";
    return worst;
}

int cmd_check(const Options& o) {
    World world;
    AnalysisResult result;
    if (o.result_in) {
        load(o, world);
        result = read_result_file(*o.result_in);
        // A result of another scene, or of other settings, says nothing about this one.
        const std::pair<const char*, std::pair<Json, Json>> own[] = {
            {"scene", {result.scene, world.name}},
            {"target", {result.target, world.target_object().id}},
            {"settings", {result.settings, world.settings}}};
        for (const auto& [key, values] : own)
            if (values.first != values.second)
                throw UsageError("'" + *o.result_in + "' is not a result of " + o.scene + " with these settings (its '" +
                                 key + "' is " + values.first.dump() + ", expected " + values.second.dump() + ")");
    } else {
        std::unique_ptr<Oracle> oracle;
        result = run_analysis(o, world, oracle);
    }
    if (!world.expect) {
        std::cerr << o.scene << ": error: the scene has no expect: block\n";
        return 1;
    }
    int unmet = 0;
    for (const auto& c : check_expectations(*world.expect, result)) {
        std::cout << (c.met ? "  ok    " : "  FAIL  ") << c.what << ": expected " << c.expected << ", got " << c.actual << "\n";
        unmet += !c.met;
    }
    std::cout << world.name << ": " << (unmet ? std::to_string(unmet) + " expectation(s) unmet" : "all expectations met") << "\n";
    return unmet ? 1 : 0;
}

#if VISACCESS_WITH_EXACT
// compare --exact: every query of both oracles, in both modes, against the exact geometry.
int cmd_compare_exact(const Options& o, char**) {
    if (o.images) throw UsageError("--images and --exact do not go together");
    World world;
    load(o, world);
    const bool own_mode = world.settings.conservative;
    std::printf("%-8s %-13s %8s %14s %14s\n", "oracle", "mode", "queries", "false accepts", "false rejects");
    std::vector<std::string> findings;
    std::size_t failures = 0;
    for (const bool conservative : {false, true}) {
        World w = world;
        seal_meshes(w);  // a copied world's meshes start unsealed (world.hpp)
        w.settings.conservative = conservative;
        // The mode's own side tolerance (its default follows the mode): the judge erodes the
        // bodies as the oracles of that mode do.
        if (auto defect = side_erosion_defect(w)) throw UsageError(w.source + ": " + (conservative ? "conservative" : "plain") + " mode: " + *defect);
        QueryJudge judge(w, SweepMethod::continuous);
        for (const std::string oracle : {"gl", "raycast"}) {
            Options run = o;
            run.oracle = oracle;
            const std::unique_ptr<Oracle> oracle_of_run = make_oracle(run);
            std::size_t queries = 0, accepts = 0, rejects = 0;
            const std::string mode = conservative ? "conservative" : "plain";
            AnalysisOptions options;
            options.observer = [&](const QueryId& id, const View&, std::uint64_t occluded, const QueryPicture*) {
                const SweepVerdict& exact = judge.verdict(id);
                const ExactAgreement a = judge_query(occluded, exact);
                char line[512];
                const std::string query = id.direction + " " + id.body + (id.sample ? " sample " + std::to_string(*id.sample) : "");
                if (a == ExactAgreement::false_accept) {
                    std::snprintf(line, sizeof line, "FALSE ACCEPT  %s %s q%02zu %s: 0 samples; exact: meets %s %.3g mm in front of a back face",
                                  oracle.c_str(), mode.c_str(), queries, query.c_str(), exact.obstacle.c_str(), 1e3 * exact.distance);
                    findings.push_back(line);
                    ++accepts;
                    failures += conservative == own_mode;
                } else if (a == ExactAgreement::false_reject) {
                    std::snprintf(line, sizeof line, "false reject  %s %s q%02zu %s: %llu samples; exact: free", oracle.c_str(),
                                  mode.c_str(), queries, query.c_str(), static_cast<unsigned long long>(occluded));
                    findings.push_back(line);
                    ++rejects;
                }
                ++queries;
            };
            analyse(w, *oracle_of_run, options);
            std::printf("%-8s %-13s %8zu %14zu %14zu\n", oracle.c_str(), mode.c_str(), queries, accepts, rejects);
        }
    }
    for (const std::string& f : findings) std::printf("%s\n", f.c_str());
    std::printf("%s: %s in its own mode (%s)\n", world.name.c_str(),
                failures ? (std::to_string(failures) + " false accept(s)").c_str() : "no false accept",
                own_mode ? "conservative" : "plain");
    return failures ? 1 : 0;
}

#else
// compare --exact in visaccess-exact, the same command line built with the exact checker
// (FCL): FCL's libraries take about 9 ms to load, which every other command would pay.
// Runs it with the same arguments in this process's place.
int cmd_compare_exact(const Options&, char** argv) {
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    const fs::path checker = (ec ? fs::path(argv[0]).parent_path() : self.parent_path()) / "visaccess-exact";
    execv(checker.c_str(), argv);
    throw std::runtime_error("compare --exact runs " + checker.string() + " (visaccess with the exact checker): " +
                             std::strerror(errno));
}
#endif

int cmd_compare(const Options& o, char** argv) {
    if (o.exact) return cmd_compare_exact(o, argv);
    World world;
    load(o, world);
    check_work(o, world);
    Options gl_options = o;
    gl_options.oracle = "gl";
    const std::unique_ptr<Oracle> gl = make_oracle(gl_options);
    auto raycast = make_raycast_oracle(o.threads);
    PairedOracle paired(*gl, *raycast, oracle_agreement);
    // The scene's name is the user's text: made a safe file name, it cannot climb out.
    const fs::path dir = o.images ? fs::path(*o.images) : fs::path("visaccess-compare") / safe_file_name(world.name);
    std::printf("%-5s %-10s %-8s %6s %10s %10s %8s %9s  %s\n", "query", "direction", "body", "sample", "gl", "raycast",
                "diff", "allowed", "verdict");
    std::size_t queries = 0, disagreements = 0;
    AnalysisOptions options;
    options.cpu_proofs = false;  // fast counts too: every query is asked of both oracles
    options.observer = [&](const QueryId& id, const View& view, std::uint64_t, const QueryPicture*) {
        const QueryPair& q = paired.pair(view, id.query);
        const long long diff = static_cast<long long>(q.secondary) - static_cast<long long>(q.primary);
        std::string verdict = q.agrees() ? "agree" : !q.verdicts_agree ? "VERDICTS DIFFER" : "COUNTS DIFFER";
        if (!q.agrees()) {
            fs::create_directories(dir);
            const fs::path png = dir / query_picture_name(queries, id.direction, id.body, sample_suffix(id) + "_diff");
            write_png(png, render_difference_picture(*q.primary_picture, *q.secondary_picture));
            verdict += " -> " + png.string();
            ++disagreements;
        }
        std::printf("q%02zu   %-10s %-8s %6s %10llu %10llu %+8lld %9llu  %s\n", queries, id.direction.c_str(), id.body.c_str(),
                    id.sample ? std::to_string(*id.sample).c_str() : "-", static_cast<unsigned long long>(q.primary),
                    static_cast<unsigned long long>(q.secondary), diff,
                    static_cast<unsigned long long>(oracle_agreement.allowed(q.primary, q.secondary)), verdict.c_str());
        ++queries;
    };
    const AnalysisResult gl_result = analyse(world, paired, options);
    // Bisections follow GL's answers above; the ray caster's own bisections must end within
    // a step of them (compare/tolerance.hpp), and the verdicts and the choice must be the same.
    if (world.settings.quality || world.settings.clearance) {
        const auto lines = diff_results(gl_result, analyse(world, *raycast), oracle_agreement, one_pixel);
        for (const auto& l : lines) std::printf("bisected  %s\n", l.c_str());
        std::printf("%s: stand-offs, overlaps and clearances of GL and the ray caster's own bisections: %s (tolerance %s)\n",
                    world.name.c_str(), lines.empty() ? "agree" : (std::to_string(lines.size()) + " differ").c_str(), one_pixel.name);
        disagreements += lines.size();
    }
    std::printf("%s: %zu queries, %s (gl: %s; tolerance %s: %llu samples + %.1f %%)\n", world.name.c_str(), queries,
                disagreements ? (std::to_string(disagreements) + " disagree").c_str() : "all agree", gl->renderer().c_str(),
                oracle_agreement.name, static_cast<unsigned long long>(oracle_agreement.absolute), 100 * oracle_agreement.relative);
    return disagreements ? 1 : 0;
}

// A point given as X,Y,Z on the command line.
Vec3 parse_point(const std::string& flag, const std::string& text) {
    const std::vector<double> v = parse_number_list(flag, text);
    if (v.size() != 3) throw UsageError(flag + " expects X,Y,Z");
    return Vec3(v[0], v[1], v[2]);
}

ScenePictureOptions scene_picture_options(const Options& o) {
    ScenePictureOptions p;
    if (o.width < 16 || o.width > 4096 || o.height < 16 || o.height > 4096)
        throw UsageError("--width and --height must be from 16 to 4096 pixels");
    p.width = o.width, p.height = o.height;
    if (o.camera) p.eye = parse_point("--camera", *o.camera);
    if (o.look_at) p.look_at = parse_point("--look-at", *o.look_at);
    const Vec3 eye = p.eye.value_or(Vec3::Constant(NAN)), at = p.look_at.value_or(Vec3::Constant(NAN));
    if (p.eye && p.look_at && (eye - at).norm() < 1e-9) throw UsageError("--camera and --look-at are the same point");
    return p;
}

int cmd_render(const Options& o) {
    std::string ext = fs::path(*o.picture_out).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext != ".png") throw UsageError("--out writes a PNG: name a .png file, got '" + *o.picture_out + "'");
    if (o.result_in && o.analyze_first) throw UsageError("--result and --analyze do not go together");
    const ScenePictureOptions options = scene_picture_options(o);
    World world;
    load(o, world);
    std::unique_ptr<Oracle> oracle;
    std::optional<AnalysisResult> result;
    if (o.result_in) {
        result = read_result_file(*o.result_in);
        if (result->scene != world.name || result->target != world.target_object().id)
            throw UsageError("--result " + *o.result_in + " is of scene '" + result->scene + "', target '" + result->target +
                             "', not of '" + world.name + "', target '" + world.target_object().id + "'");
    } else if (o.analyze_first) {
        check_work(o, world);
        oracle = make_oracle(o);
        result = analyse(world, *oracle);
    }
    if (!oracle) oracle = make_oracle(o);
    const ScenePicture picture = render_scene_picture(world, result ? &*result : nullptr, *oracle, options);
    write_png(*o.picture_out, picture.image);
    std::cout << picture.caption[0] << "\n" << picture.caption[1] << "\nwrote " << *o.picture_out << " ("
              << picture.image.width << " x " << picture.image.height << ")\n";
    return 0;
}

int cmd_diff(const Options& o) {
    const std::string& expected_path = o.files[0];
    if (!fs::exists(expected_path)) {
        std::cerr << expected_path << ": error: no such result. If it is a fixture's golden, create it with "
                  << "'scripts/bless " << fs::path(expected_path).stem().string() << "' and review the diff\n";
        return 1;
    }
    std::string t = o.tolerance.value_or("golden");
    const AnalysisResult expected = read_result_file(expected_path), actual = read_result_file(o.files[1]);
    if (o.exact_on) {
        // Goldens are blessed on one renderer: there a count that moves by one sample is a
        // change to explain, not noise. Other renderers keep the tolerance asked for.
        std::ifstream in(*o.exact_on);
        std::string blessed;
        if (!in || !std::getline(in, blessed) || blessed.empty())
            throw UsageError("--exact-on " + *o.exact_on + ": cannot read a renderer's name from it (scripts/bless writes it)");
        if (actual.renderer == blessed) t = "exact";
    }
    const CountTolerance* tolerance = t == "golden" ? &golden_counts : t == "agreement" ? &oracle_agreement
                                    : t == "exact" ? &exact_counts : t == "verdicts" ? &verdicts_only : nullptr;
    if (!tolerance) throw UsageError("--tolerance must be golden, agreement, exact or verdicts");
    const BisectionTolerance& lengths = tolerance == &exact_counts || tolerance == &verdicts_only ? exact_bisection : one_pixel;
    const auto lines = diff_results(expected, actual, *tolerance, lengths);
    for (const auto& l : lines) std::cout << "  " << l << "\n";
    std::cout << expected_path << " vs " << o.files[1] << ": "
              << (lines.empty() ? "same" : std::to_string(lines.size()) + " difference(s)") << " (tolerance "
              << tolerance->name << ")\n";
    return lines.empty() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
    prefer_huge_pages_for_the_heap();
    try {
        int help_exit = -1;
        const Options o = parse(argc, argv, help_exit);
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
