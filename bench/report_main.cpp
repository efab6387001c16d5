// visaccess-report: the paper's Table I reproduced and extended, in one run on one
// machine: GL on OSMesa and on EGL, the Embree ray caster and the FCL peer side by side,
// the method's floor, scaling sweeps with plots, and overview pictures. Writes
// table1.md, table1.csv, table1.json, plots/*.svg and overviews/*.png. Timings are
// reported, never asserted.
//
// One GL context per process: the EGL column and each LP_NUM_THREADS point of the sweep
// are measured by this program run again as a child (--part), which writes JSON.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

#include "visaccess/analysis/analysis.hpp"
#include "bench_options.hpp"
#include "bench_scenes.hpp"
#include "visaccess/analysis/result_json.hpp"
#include "visaccess/compare/result_diff.hpp"
#include "visaccess/core/error.hpp"
#include "visaccess/core/safe_write.hpp"
#include "visaccess/core/timers.hpp"
#include "fcl_methods.hpp"
#include "fcl_peer.hpp"
#include "floor.hpp"
#include "visaccess/io/scene_loader.hpp"
#include "machine_info.hpp"
#include "visaccess/oracle/gl/gl_oracle.hpp"
#include "visaccess/oracle/raycast/raycast_oracle.hpp"
#include "visaccess/report/query_picture.hpp"
#include "report_maps.hpp"
#include "report_sweeps.hpp"
#include "report_writers.hpp"
#include "svg_plot.hpp"

using namespace visaccess;
using namespace visaccess::bench;
namespace fs = std::filesystem;

namespace {

const char* description = R"(Measures the paper's Table I on this machine and writes, into DIR (default out/report):
  table1.md, table1.csv, table1.json   the table: rows as the paper's, columns GL on OSMesa and
                                       on EGL, the ray caster, the FCL peer and the FCL columns
  fcl_columns.csv                      every FCL column against GL fast counts, scene by scene
  plots/*.svg                          time against resolution, boxes in and out of the sweeps
                                       (10 to 10000), cloud points (10k to 1M), LP_NUM_THREADS
  overviews/*.png                      every direction of an analysis, as the paper's Figs. 4 and 5
  maps/*.png, maps/*.svg               accessibility maps of the paper fixture and a captured scene
Each column is run once to warm up, then N times (default 15; --quick: 5, and fewer sweep
points), interleaved; each sweep point 5 times (--quick: 2), fewer where analyses are slow.
A progress line per step goes to stderr; the headline rows go to stdout at the end. SCENES defaults to the source tree's scenes/. --fixtures DIR adds a
table of the result JSONs there (visaccess analyze --json of every bundled scene).
)";

struct Args {
    bool quick = false;
    int repeat = 15;
    fs::path out = "out/report";
    fs::path scenes = fs::path(VISACCESS_SOURCE_DIR) / "scenes";
    std::string part;  // internal: "egl" or "threads"
    fs::path part_json;
    unsigned threads = 0;
    std::optional<fs::path> fixtures;  // result JSONs of the bundled scenes
};

// measure_oracle_rows' steps: one per contender (its context), one per interleaved row.
constexpr int interleaved_oracle_rows = 10;
int oracle_row_steps(std::size_t contenders) { return static_cast<int>(contenders) + interleaved_oracle_rows; }

// The capture pipeline's timings of one captured fixture, run by run.
struct CaptureTimes {
    std::string scene;
    std::vector<double> load_ms = {}, planes_ms = {}, objects_ms = {}, octree_ms = {};
    CaptureSummary summary = {};
    std::size_t cells = 0;
};

Contender gl_contender(GlBackend b) {
    return {b == GlBackend::osmesa ? "gl_osmesa" : "gl_egl", b == GlBackend::osmesa ? "GL, OSMesa" : "GL, EGL",
            [b] { return make_gl_oracle(b); }};
}
Contender raycast_contender() {
    return {"raycast", "ray caster", [] { return make_raycast_oracle(); }};
}
Contender fcl_contender(SweepMethod m) {
    const bool c = m == SweepMethod::continuous;
    return {c ? "fcl_continuous" : "fcl_discrete", c ? "FCL, continuous" : "FCL, discrete",
            [m] { return std::make_unique<FclPeerOracle>(m); }};
}
// FCL as its users call it (fcl_methods.hpp): continuousCollide, MoveIt-style discrete poses.
Contender fcl_user_contender(FclUserMethod m) {
    return {method_key(m), method_title(m), [m] { return std::make_unique<FclUserOracle>(m); }};
}

// The worlds every part measures, at the paper's setting.
struct Worlds {
    fs::path paper_path, cloud_path;
    World paper, paper_quality, paper_fast, clutter, clutter_fast, cloud, cloud_fast;
};

Worlds load_worlds(const Args& a) {
    Worlds w;
    w.paper_path = a.scenes / "paper_cereal_box.yaml";
    w.cloud_path = a.scenes / "captured_shelf.yaml";
    w.paper = load_scene(w.paper_path);
    // Set in code: the loader refused quality: true before the quality analysis existed.
    w.paper_quality = w.paper;
    w.paper_quality.settings.quality = true;
    w.paper_fast = with_fast_counts(w.paper);
    w.clutter = with_boxes(w.paper, 1000, Placement::in_sweeps, 11);
    w.clutter.name = "paper_cereal_box + 1000 boxes";
    w.clutter_fast = with_fast_counts(w.clutter);
    w.cloud = load_scene(w.cloud_path);
    w.cloud.settings.resolution = w.paper.settings.resolution;  // the paper's 0.05 cm
    w.cloud_fast = with_fast_counts(w.cloud);
    return w;
}

// Rows measured on oracles, each contender's cells: {row: {contender: cell}}.
Json measure_oracle_rows(const std::vector<Contender>& contenders, const Worlds& w, const RepeatPlan& plan, Progress& progress) {
    Json rows = Json::object();
    for (const Contender& c : contenders) {
        progress("context creation and cold analysis: " + c.title);
        // Creation alone, then a fresh oracle's first analysis (shaders, JIT, buffers, BVHs).
        std::vector<double> create, cold;
        double first_create = 0;
        for (int i = 0; i < plan.warmup + plan.repeat; ++i) {
            const Stopwatch t;
            auto o = c.make();
            const double ms = t.elapsed_ms();
            const Stopwatch t2;
            analyse(w.paper, *o);
            if (i == 0) first_create = ms;
            if (i >= plan.warmup) create.push_back(ms), cold.push_back(t2.elapsed_ms());
        }
        rows["context"][c.key] = timing_cell(summarize(create), {});
        rows["context"][c.key]["first_in_process_ms"] = first_create;
        rows["cold"][c.key] = timing_cell(summarize(cold), {});
    }
    std::vector<std::unique_ptr<Oracle>> oracles;
    for (const Contender& c : contenders) oracles.push_back(c.make());
    // `pixel_oracles_only`: a row the FCL peer has no part in (fast counts are a pixel grid's).
    const auto interleaved = [&](const std::string& row, const std::string& what, const std::function<void(Oracle&)>& work,
                                 bool pixel_oracles_only = false) {
        progress(what);
        std::vector<std::size_t> measured;
        std::vector<std::function<void()>> runs;
        for (std::size_t k = 0; k < contenders.size(); ++k)
            if (!pixel_oracles_only || contenders[k].key.rfind("fcl", 0) != 0) {
                measured.push_back(k);
                runs.push_back([&work, o = oracles[k].get()] { work(*o); });
            }
        const auto m = measure_interleaved(plan, runs);
        for (std::size_t n = 0; n < measured.size(); ++n)
            rows[row][contenders[measured[n]].key] = timing_cell(m[n].summary(), m[n].last_run);
    };
    interleaved("analysis", "accessibility test (paper fixture)", [&](Oracle& o) { analyse(w.paper, o); });
    interleaved("quality", "accessibility test with quality: true", [&](Oracle& o) { analyse(w.paper_quality, o); });
    interleaved("fast", "accessibility test with fast counts", [&](Oracle& o) { analyse(w.paper_fast, o); }, true);
    interleaved("floor", "the floor (paper fixture)", [&](Oracle& o) { run_floor(w.paper, o); });
    interleaved("clutter", "1000 boxes: analysis", [&](Oracle& o) { analyse(w.clutter, o); });
    interleaved("clutter_fast", "1000 boxes: fast counts", [&](Oracle& o) { analyse(w.clutter_fast, o); }, true);
    interleaved("clutter_floor", "1000 boxes: floor", [&](Oracle& o) { run_floor(w.clutter, o); });
    interleaved("cloud", "point-cloud scene: analysis", [&](Oracle& o) { analyse(w.cloud, o); });
    interleaved("cloud_fast", "point-cloud scene: fast counts", [&](Oracle& o) { analyse(w.cloud_fast, o); }, true);
    interleaved("cloud_floor", "point-cloud scene: floor", [&](Oracle& o) { run_floor(w.cloud, o); });
    return rows;
}

// This program again, as a child with its own GL context; its JSON back.
Json run_part(const Args& a, const std::string& part, const std::string& env, unsigned threads = 0) {
    const fs::path json = fs::temp_directory_path() / ("visaccess-report-" + part + "-" + std::to_string(::getpid()) + "-" +
                                                        std::to_string(threads) + ".json");
    std::string cmd = env + " " + shell_quoted(fs::read_symlink("/proc/self/exe").string()) + " --part " + part + " --part-json " +
                      shell_quoted(json.string()) + " --scenes " + shell_quoted(a.scenes.string()) + " --repeat " +
                      std::to_string(a.repeat) + (a.quick ? " --quick" : "");
    if (threads) cmd += " --threads " + std::to_string(threads);
    const int rc = std::system(cmd.c_str());
    if (rc != 0) throw OracleFailure("the " + part + " part (" + env + ") failed, exit status " + std::to_string(rc));
    std::ifstream in(json);
    Json j = Json::parse(in);
    fs::remove(json);
    return j;
}

double median_of(const Json& rows, const std::string& row, const std::string& col) {
    return rows[row][col]["median"].get<double>();
}

// An overview of an analysis: every direction's object query picture (environment with
// the target outlined and its verdict), as the paper's Figs. 4 and 5.
Json write_overview(const fs::path& out, const World& world, Oracle& oracle, const std::string& file) {
    std::vector<OverviewPanel> panels;
    AnalysisOptions options;
    options.pictures = true;
    options.observer = [&](const QueryId& id, const View& view, std::uint64_t occluded, const QueryPicture* picture) {
        if (id.body == "object") panels.push_back({id.direction, *picture, view.resolution(), occluded, ""});
    };
    const AnalysisResult r = analyse(world, oracle, options);
    for (OverviewPanel& p : panels)
        for (const DirectionResult& d : r.directions) {
            if (d.name != p.direction) continue;
            std::size_t fits = 0;
            for (const GripperTrial& t : d.gripper) fits += t.accessible;
            const std::string tried = std::to_string(fits) + " of " + std::to_string(d.gripper.size()) + " samples";
            p.verdict = !d.retrievable ? "blocked: " + std::to_string(p.occluded) + " samples occluded"
                        : d.accessible ? "accessible: gripper fits at " + tried
                                       : "retrievable; gripper blocked at " + tried;
        }
    fs::create_directories(out / "overviews");
    write_png(out / "overviews" / file, render_overview(world.name, panels));
    return {{"scene", world.name}, {"file", "overviews/" + file}};
}

// One line per bundled scene's result (visaccess analyze --json), in file-name order.
Json fixture_summaries(const fs::path& dir) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    Json out = Json::array();
    for (const fs::path& f : files) {
        const AnalysisResult r = read_result_file(f.string());
        std::string grid = "-";
        for (const DirectionResult& d : r.directions)
            if (d.evaluated) {
                grid = std::to_string(d.grid_width) + " x " + std::to_string(d.grid_height);
                break;
            }
        const DirectionResult* chosen = r.choice ? &r.directions[r.choice->direction] : nullptr;
        out.push_back({{"scene", r.scene},
                       {"grid", grid},
                       {"accessible", chosen != nullptr},
                       {"direction", chosen ? chosen->name : "-"},
                       {"sample", chosen ? std::to_string(chosen->gripper[r.choice->trial].index) : "-"},
                       {"queries", r.timing.queries},
                       {"analysis_ms", r.timing.analysis_ms}});
    }
    return out;
}

int run_egl_part(const Args& a) {
    Progress progress{0, oracle_row_steps(1), " egl"};
    const Worlds w = load_worlds(a);
    const RepeatPlan plan{1, a.repeat};
    Json j;
    j["rows"] = measure_oracle_rows({gl_contender(GlBackend::egl)}, w, plan, progress);
    j["renderer"] = make_gl_oracle(GlBackend::egl)->renderer();
    progress.done();
    write_file_atomically(a.part_json, j.dump());
    return 0;
}

// GL (its llvmpipe threads from LP_NUM_THREADS, set by the parent) and the ray caster with as many threads.
int run_threads_part(const Args& a) {
    const World paper = load_scene(a.scenes / "paper_cereal_box.yaml");
    auto gl = make_gl_oracle(GlBackend::osmesa);
    auto rc = make_raycast_oracle(a.threads);
    const auto m = measure_interleaved({1, a.quick ? 3 : 7}, {[&] { analyse(paper, *gl); }, [&] { analyse(paper, *rc); }});
    const Json j = {{"gl", m[0].summary().median}, {"raycast", m[1].summary().median}};
    write_file_atomically(a.part_json, j.dump());
    return 0;
}

Json row(const std::string& key, const std::string& label, std::optional<double> paper) {
    return {{"key", key}, {"label", label}, {"paper_ms", paper ? Json(*paper) : Json(nullptr)}, {"cells", Json::object()}};
}

std::string ratio_text(const std::string& what, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s %.2f", what.c_str(), v);
    return buf;
}

int run_report(const Args& a) {
    const bool quick = a.quick;
    const RepeatPlan plan{1, a.repeat};
    // The sweeps: each contender timed for about a second a point at most (quick: 0.3 s), at
    // least once; the points of the goal table (issue 26) among them.
    SweepSettings sweeps;
    sweeps.plan = {{1, quick ? 2 : 5}, quick ? 300.0 : 1000.0};
    sweeps.resolutions_cm = {0.2, 0.1, 0.05, 0.025};
    sweeps.box_counts = quick ? std::vector<std::size_t>{10, 1000} : std::vector<std::size_t>{10, 100, 1000, 10'000};
    sweeps.cloud_points = quick ? std::vector<std::size_t>{10'000, 100'000}
                                : std::vector<std::size_t>{10'000, 30'000, 100'000, 300'000, 1'000'000};
    sweeps.goal_box_counts = {1000, 10'000};
    sweeps.goal_cloud_points = {100'000, 1'000'000};
    // The real captures of the goal table: every bundled scenes/real_*.yaml; --quick leaves out
    // real_cracker_box, whose ccd columns take over a second an analysis.
    std::vector<fs::path> real_captures;
    for (const auto& e : fs::directory_iterator(a.scenes))
        if (e.path().extension() == ".yaml" && e.path().filename().string().rfind("real_", 0) == 0 &&
            !(quick && e.path().stem() == "real_cracker_box"))
            real_captures.push_back(e.path());
    std::sort(real_captures.begin(), real_captures.end());
    // LP_NUM_THREADS=0: llvmpipe rasterizes on the drawing thread (GL's default here: gl_context.hpp).
    const std::vector<unsigned> thread_counts = quick ? std::vector<unsigned>{0, 1, 2} : std::vector<unsigned>{0, 1, 2, 4};
    const std::vector<Contender> contenders = {gl_contender(GlBackend::osmesa), raycast_contender(),
                                               fcl_contender(SweepMethod::continuous), fcl_contender(SweepMethod::discrete),
                                               fcl_user_contender(FclUserMethod::ccd_libccd),
                                               fcl_user_contender(FclUserMethod::ccd_indep),
                                               fcl_user_contender(FclUserMethod::moveit_segment),
                                               fcl_user_contender(FclUserMethod::moveit_resolution),
                                               fcl_user_contender(FclUserMethod::moveit_octree)};
    // Loading, the capture rows, the oracle rows, the EGL child, the figures, the sweeps'
    // points, the real captures, the thread children, the overviews, the maps.
    Progress progress{0, 2 + oracle_row_steps(contenders.size()) + 2 + sweeps.steps() +
                             static_cast<int>(real_captures.size() + thread_counts.size()) + 2,
                      ""};
    progress("loading the scenes");
    const Worlds w = load_worlds(a);

    // CPU rows: no oracle. The capture pipeline as the loader runs it (its build timings are
    // parts of loading), on the real captures (the paper measured a real stereo capture of a
    // kitchen) and on the simulated shelf, interleaved run by run.
    progress("scene load, plane extraction, object removal, octree construction");
    std::vector<double> load_ms;
    std::vector<CaptureTimes> captures;
    for (const char* scene : {"real_milk_carton", "real_mug", "captured_shelf"}) captures.push_back({scene});
    for (int i = 0; i < plan.warmup + plan.repeat; ++i) {
        const Stopwatch t;
        load_scene(w.paper_path);
        const double ms = t.elapsed_ms();
        if (i >= plan.warmup) load_ms.push_back(ms);
        for (CaptureTimes& c : captures) {
            const World cloud = load_scene(a.scenes / (c.scene + ".yaml"));
            if (i < plan.warmup) continue;
            c.load_ms.push_back(cloud.build_timing.load_ms);
            c.planes_ms.push_back(cloud.build_timing.planes_ms);
            c.objects_ms.push_back(cloud.build_timing.objects_ms);
            c.octree_ms.push_back(cloud.build_timing.octree_ms);
            c.summary = *cloud.capture;
            c.cells = cloud.cells ? cloud.cells->cells.size() : 0;
        }
    }

    const Json rows = measure_oracle_rows(contenders, w, plan, progress);
    progress("the EGL column (a child process with its own context)");
    const Json egl = run_part(a, "egl", "");
    Json all = rows;
    for (const auto& [key, cells] : egl["rows"].items()) all[key]["gl_egl"] = cells["gl_egl"];

    // One oracle of each contender from here on (one GL context a process); oracles[0] is GL.
    std::vector<std::unique_ptr<Oracle>> oracles;
    for (const Contender& c : contenders) oracles.push_back(c.make());
    Oracle& gl = *oracles[0];
    const std::string osmesa_renderer = gl.renderer();
    bool quality_built = false;
    {
        // Quality measuring exists once an analysis with quality: true measures overlaps.
        for (const DirectionResult& d : analyse(w.paper_quality, gl).directions)
            for (const GripperTrial& t : d.gripper) quality_built = quality_built || t.overlap.has_value();
    }
    const MachineInfo machine = describe_machine(osmesa_renderer, VISACCESS_SOURCE_DIR);
    const std::string egl_renderer = egl["renderer"].get<std::string>();
    const bool egl_software = egl_renderer.find("llvmpipe") != std::string::npos;

    Json report;
    report["format"] = "visaccess/table1-1";
    report["machine"] = to_json(machine);
    report["renderers"] = {
        {"GL, OSMesa", osmesa_renderer},
        {"GL, EGL", egl_renderer + (egl_software ? " (EGL's software path: no GPU on this machine)" : "")},
        {"ray caster", "Embree 3, " + std::to_string(std::thread::hardware_concurrency()) + " threads"},
        {"FCL", "FCL 0.7 (libfcl-dev), GJK solver GST_INDEP; discrete poses every resolution step"}};
    for (const FclUserMethod m : fcl_user_methods) report["renderers"][method_title(m)] = method_meaning(m);
    const View paper_view = access_view(w.paper, w.paper.target_object().access.front());
    report["settings"] = {{"scene", w.paper.name},
                          {"resolution_cm", w.paper.settings.resolution * 100},
                          {"grid", {paper_view.width(), paper_view.height()}},
                          {"warmup", plan.warmup},
                          {"repeat", plan.repeat},
                          {"quick", quick}};
    report["columns"] = Json::array({{{"key", "cpu"}, {"title", "no oracle"}},
                                     {{"key", "gl_osmesa"}, {"title", "GL, OSMesa"}},
                                     {{"key", "gl_egl"}, {"title", egl_software ? "GL, EGL (software)" : "GL, EGL"}},
                                     {{"key", "raycast"}, {"title", "ray caster"}},
                                     {{"key", "fcl_continuous"}, {"title", "FCL, continuous"}},
                                     {{"key", "fcl_discrete"}, {"title", "FCL, discrete"}}});
    std::vector<std::string> oracle_columns = {"gl_osmesa", "gl_egl", "raycast", "fcl_continuous", "fcl_discrete"};
    for (const FclUserMethod m : fcl_user_methods) {
        report["columns"].push_back({{"key", method_key(m)}, {"title", method_title(m)}});
        oracle_columns.push_back(method_key(m));
    }
    const auto oracle_row = [&](const std::string& key, const std::string& label, const std::string& source,
                                std::optional<double> paper) {
        Json r = row(key, label, paper);
        r["cells"]["cpu"] = text_cell("-");
        for (const std::string& c : oracle_columns) r["cells"][c] = all[source][c];
        const double gl_ms = median_of(all, source, "gl_osmesa");
        std::string ratios;
        if (paper) ratios += ratio_text("GL/paper", gl_ms / *paper) + "; ";
        ratios += ratio_text("EGL/GL", median_of(all, source, "gl_egl") / gl_ms) + "; ";
        ratios += ratio_text("ray caster/GL", median_of(all, source, "raycast") / gl_ms) + "; ";
        ratios += ratio_text("FCL-c/GL", median_of(all, source, "fcl_continuous") / gl_ms) + "; ";
        ratios += ratio_text("FCL-d/GL", median_of(all, source, "fcl_discrete") / gl_ms);
        for (const FclUserMethod m : fcl_user_methods)
            ratios += "; " + ratio_text(method_key(m) + "/GL", median_of(all, source, method_key(m)) / gl_ms);
        r["ratios"] = ratios;
        return r;
    };
    const auto cpu_row = [&](const std::string& key, const std::string& label, std::optional<double> paper,
                             const std::vector<double>& ms) {
        Json r = row(key, label, paper);
        r["cells"]["cpu"] = timing_cell(summarize(ms), {});
        for (const std::string& c : oracle_columns) r["cells"][c] = text_cell("-");
        if (paper) r["ratios"] = ratio_text("ours/paper", summarize(ms).median / *paper);
        return r;
    };
    const auto not_applicable = [&](const std::string& key, const std::string& label, double paper, const std::string& why) {
        Json r = row(key, label, paper);
        r["cells"]["cpu"] = text_cell("n/a");
        for (const std::string& c : oracle_columns) r["cells"][c] = text_cell("n/a");
        r["note"] = why;
        return r;
    };
    const std::string outside = "not applicable: visaccess starts from recognised objects and their poses (the scene's "
                                "objects); stereo images, SIFT features and recognition are outside it (README, World model)";
    Json table = Json::array();
    table.push_back(not_applicable("sift", "SIFT feature calculation", 188, outside));
    // The paper's rows on the real Kinect capture (captures[0]); each capture's own rows below.
    const auto capture_note = [](const CaptureTimes& c, const std::string& what) {
        return std::to_string(c.summary.points) + " finite points; " + what;
    };
    const CaptureTimes& kinect = captures[0];
    table.push_back(cpu_row("planes", "Plane extraction", 19, kinect.planes_ms));
    table.back()["note"] = kinect.scene + ", " + capture_note(kinect, "RANSAC in the capture pipeline, " +
                                                    std::to_string(kinect.summary.planes.size()) + " plane(s) found, " +
                                                    std::to_string(kinect.summary.planes.at(0).inliers) + " inliers");
    table.push_back(not_applicable("recognition", "Object recognition (3 object models)", 350, outside));
    table.push_back(cpu_row("octree", "Multi-resolution octree construction", 60, kinect.octree_ms));
    table.back()["note"] = kinect.scene + ", " + capture_note(kinect, std::to_string(kinect.summary.octree_points) + " obstacle points into the octree, " +
                                                    std::to_string(kinect.cells) + " cells emitted over its levels");
    for (const CaptureTimes& c : captures) {
        std::size_t inliers = 0;
        for (const ExtractedPlane& p : c.summary.planes) inliers += p.inliers;
        const std::string planes = std::to_string(c.summary.planes.size()) + " plane(s), " + std::to_string(inliers) + " inliers";
        table.push_back(cpu_row("capture_load." + c.scene, c.scene + ": the captured scene loaded", std::nullopt, c.load_ms));
        table.back()["note"] = capture_note(c, "the whole load: the cloud file read, the rows below, the rest of the scene");
        table.push_back(cpu_row("capture_planes." + c.scene, c.scene + ": plane extraction", std::nullopt, c.planes_ms));
        table.back()["note"] = capture_note(c, planes);
        table.push_back(cpu_row("capture_objects." + c.scene, c.scene + ": object removal", std::nullopt, c.objects_ms));
        table.back()["note"] = capture_note(c, std::to_string(c.summary.object_points) + " points of recognised objects removed");
        table.push_back(cpu_row("capture_octree." + c.scene, c.scene + ": octree construction", std::nullopt, c.octree_ms));
        table.back()["note"] = capture_note(c, std::to_string(c.summary.octree_points) + " points, " + std::to_string(c.cells) +
                                                   " cells");
    }
    table.push_back(oracle_row("analysis", "Accessibility test without quality measuring", "analysis", 13));
    if (quality_built) {
        table.push_back(oracle_row("quality", "Accessibility test with quality measuring", "quality", 20));
        const auto queries = [&](const char* row_key) {
            return std::to_string(all[row_key]["gl_osmesa"]["counters"].value("analysis.queries", std::uint64_t{0}));
        };
        table.back()["note"] = "the paper fixture with settings.quality = true: " + queries("quality") + " queries against " +
                               queries("analysis") + " without (a sample free at its contact point needs no stand-off search)";
    } else {
        Json r = row("quality", "Accessibility test with quality measuring", 20);
        r["cells"]["cpu"] = text_cell("-");
        for (const std::string& c : oracle_columns) r["cells"][c] = text_cell("not built yet");
        r["note"] = "not built yet: with quality: true the analysis measures no gripper-object overlap (issue 8 adds it); "
                    "measured as the paper fixture with settings.quality = true, this row fills itself once it does";
        table.push_back(r);
    }
    {
        // Fast counts: the pixel oracles only (the FCL peer answers each sweep exactly, on no grid).
        Json r = row("fast", "Accessibility test with fast counts (analysis.counts: fast)", 13);
        r["cells"]["cpu"] = text_cell("-");
        std::string ratios;
        for (const std::string& c : oracle_columns) {
            if (!all["fast"].contains(c)) {
                r["cells"][c] = text_cell("-");
                continue;
            }
            r["cells"][c] = all["fast"][c];
            ratios += (ratios.empty() ? "" : "; ") + ratio_text(c + " fast/full", median_of(all, "fast", c) / median_of(all, "analysis", c));
        }
        r["ratios"] = ratios;
        const auto work = [&](const char* row_key) {
            const Json& counters = all[row_key]["gl_osmesa"]["counters"];
            return std::to_string(counters.value("analysis.environment_passes", std::uint64_t{0})) + " passes and " +
                   std::to_string(counters.value("analysis.queries", std::uint64_t{0})) + " queries";
        };
        r["note"] = "the same verdicts as full counts; each direction's object query asked first on a 3x coarser grid "
                    "(README, Speed: fast counts): " + work("fast") + " against " + work("analysis") +
                    " (a blocked direction is decided on a ninth of its pixels); the FCL peer has no pixel grid";
        table.push_back(r);
    }
    table.push_back(cpu_row("load", "Scene load (paper fixture)", std::nullopt, load_ms));
    table.push_back(oracle_row("context", "Context creation (oracle made, warm process)", "context", std::nullopt));
    {
        std::string firsts = "the first creation in a process (driver load, LLVM start-up) took";
        for (const std::string& c : oracle_columns) {
            char buf[96];
            std::snprintf(buf, sizeof buf, " %s %.1f ms;", c.c_str(), all["context"][c]["first_in_process_ms"].get<double>());
            firsts += buf;
        }
        table.back()["note"] = firsts + " the FCL peer builds its FCL world (BVH models, cell boxes) at its first prepare(), "
                                        "inside the cold analysis, and keeps it for the analyses after it";
    }
    table.push_back(oracle_row("cold", "First (cold) analysis on a fresh oracle", "cold", std::nullopt));
    table.push_back(oracle_row("floor", "The floor: one environment pass and one query per direction", "floor", std::nullopt));
    Json floor_ratios = Json::object();  // analysis / floor of each column, for the JSON
    {
        std::string text;
        for (const std::string& c : oracle_columns) {
            const double r = median_of(all, "analysis", c) / median_of(all, "floor", c);
            floor_ratios[c] = r;
            if (!is_fcl(c)) text += (text.empty() ? "" : "; ") + ratio_text(c + " analysis/floor", r);
        }
        table.back()["ratios"] = text;
        table.back()["note"] = "for the FCL peer the floor is the target's sweep per direction against an FCL world built "
                               "once: no environment pass to pay, so its analysis/floor (the gripper's sweeps) is no "
                               "measure of overhead";
    }
    report["rows"] = table;
    report["analysis_over_floor"] = floor_ratios;

    // Figures to reach: the same ratios on three scenes.
    progress("figures and FCL verdicts");
    Json figures = Json::array(), verdicts = Json::array(), table_goal_rows = Json::array();
    const struct { const World* world; std::string analysis, fast, floor; } scenes[] = {
        {&w.paper, "analysis", "fast", "floor"},
        {&w.clutter, "clutter", "clutter_fast", "clutter_floor"},
        {&w.cloud, "cloud", "cloud_fast", "cloud_floor"}};
    for (const auto& s : scenes) {
        const View v = access_view(*s.world, s.world->target_object().access.front());
        const double g = median_of(all, s.analysis, "gl_osmesa");
        Json f = {{"scene", s.world->name},
                  {"grid", std::to_string(v.width()) + " x " + std::to_string(v.height())},
                  {"gl_ms", g},
                  {"egl_over_gl", median_of(all, s.analysis, "gl_egl") / g},
                  {"raycast_over_gl", median_of(all, s.analysis, "raycast") / g},
                  {"fcl_continuous_over_gl", median_of(all, s.analysis, "fcl_continuous") / g},
                  {"fcl_discrete_over_gl", median_of(all, s.analysis, "fcl_discrete") / g},
                  // Fast counts give the same verdicts: the mode to set beside FCL, which answers verdicts only.
                  {"gl_fast_ms", median_of(all, s.fast, "gl_osmesa")},
                  {"fcl_continuous_over_gl_fast", median_of(all, s.analysis, "fcl_continuous") / median_of(all, s.fast, "gl_osmesa")},
                  {"gl_over_floor", g / median_of(all, s.floor, "gl_osmesa")},
                  {"raycast_over_floor", median_of(all, s.analysis, "raycast") / median_of(all, s.floor, "raycast")}};
        if (s.world == &w.paper) {
            f["gl_over_13"] = g / 13;
            f["gl_over_20"] = quality_built ? Json(median_of(all, "quality", "gl_osmesa") / 20) : Json("not built yet");
        }
        // Every FCL column on this scene: its time beside GL fast counts, its misses against the exact check.
        std::vector<FclColumnResult> columns;
        QueryJudge judge(*s.world, SweepMethod::continuous);  // one for all columns: it keeps its verdicts
        for (std::size_t k = 0; k < contenders.size(); ++k)
            if (is_fcl(contenders[k].key)) {
                const MethodMisses m = misses_against_exact(*s.world, *oracles[k], judge);
                columns.push_back({contenders[k].key, contenders[k].title, median_of(all, s.analysis, contenders[k].key),
                                   all[s.analysis][contenders[k].key]["runs"].get<std::size_t>(), m.queries, m.false_accepts,
                                   m.false_rejects, m.where});
            }
        table_goal_rows.push_back(fcl_goal_entry(s.world->name, "Table I rows", median_of(all, s.fast, "gl_osmesa"),
                                                 all[s.fast]["gl_osmesa"]["runs"].get<std::size_t>(), columns));
        figures.push_back(f);
        const VerdictComparison c = compare_with_exact(*s.world, record_queries(*s.world, gl));
        verdicts.push_back({{"scene", s.world->name}, {"queries", c.queries}, {"agree", c.agree},
                            {"subpixel_misses", c.subpixel_misses}, {"coarse_steps", c.coarse_steps}, {"other", c.other},
                            {"details", c.details}});
    }
    report["figures"] = figures;
    report["verdicts"] = verdicts;

    // Sweeps, each point interleaved between the contenders.
    const std::string runs_note = "medians of " + std::to_string(sweeps.plan.plan.repeat) +
                                  " interleaved runs after a warm-up (fewer where slow: caption); " + machine.cpu;
    const SweepsOut swept = run_sweeps(sweeps, contenders, oracles, w.paper, a.out, runs_note, progress);
    Json plots = swept.plots;

    // The goal table: Table I's scenes, the sweeps' points listed above, the real captures.
    Json goal_rows = Json::array({table_goal_rows[0], table_goal_rows[1]});
    for (const Json& e : swept.goal_rows) goal_rows.push_back(e);
    goal_rows.push_back(table_goal_rows[2]);
    std::vector<SweepPoint> reals;
    for (const fs::path& f : real_captures) {
        World x = load_scene(f);
        x.settings.resolution = w.paper.settings.resolution;  // the paper's 0.05 cm, as captured_shelf
        reals.push_back({0, x.name, std::move(x)});
    }
    for (const PointTimes& t : measure_points(contenders, oracles, reals, sweeps.plan, progress, "real capture"))
        goal_rows.push_back(fcl_goal_entry(contenders, t, "real capture"));
    std::string goal_scenes;
    for (const Json& e : goal_rows) goal_scenes += (goal_scenes.empty() ? "" : ", ") + e["scene"].get<std::string>();
    report["fcl_against_gl_fast"] = {
        {"scenes", goal_rows},
        {"note", std::string(quick ? "--quick: a subset of the scenes (the full report adds 10000 boxes in and out of the "
                                     "sweeps, 1M cloud points and real_cracker_box): "
                                   : "every scene of issue 26's goals: ") +
                     goal_scenes + ". Table I's scenes: its rows' runs; the others: the sweeps' interleaved runs (" +
                     std::to_string(sweeps.plan.plan.repeat) + ", fewer where one analysis takes long: the runs column)"}};

    {
        Series g{"GL, OSMesa (LP_NUM_THREADS)", {}}, r{"ray caster (as many threads)", {}};
        for (const unsigned t : thread_counts) {
            progress("LP_NUM_THREADS=" + std::to_string(t) + " (a child process)");
            const Json j = run_part(a, "threads", "LP_NUM_THREADS=" + std::to_string(t), t);
            g.points.push_back({double(t), j["gl"].get<double>()});
            if (t > 0) r.points.push_back({double(t), j["raycast"].get<double>()});  // a ray caster has a thread
        }
        Series fc{"FCL, continuous (one thread)", {}}, fd{"FCL, discrete (one thread)", {}};
        for (const auto& [x, y] : g.points) {
            fc.points.push_back({x, median_of(all, "analysis", "fcl_continuous")});
            fd.points.push_back({x, median_of(all, "analysis", "fcl_discrete")});
        }
        const Plot p{"Analysis time against threads (paper fixture)", "LP_NUM_THREADS (llvmpipe) / ray-caster threads",
                     "analysis time (ms)", false, true, {g, r, fc, fd},
                     "GL and ray caster: medians of a child process each; FCL runs on one thread (its Table I time)"};
        plots.push_back(plot_entry(a.out, "threads.svg", p,
                                   "LP_NUM_THREADS=0 (visaccess's default where it is unset): llvmpipe rasterizes on the "
                                   "drawing thread, no threads of its own. This machine has " +
                                       std::to_string(machine.cores) + " hardware threads: points past it share cores."));
    }
    report["plots"] = plots;

    progress("overview pictures");
    Json overviews = Json::array();
    overviews.push_back(write_overview(a.out, w.paper, gl, "paper_cereal_box.png"));
    overviews.push_back(write_overview(a.out, w.cloud, gl, "captured_shelf.png"));
    report["overviews"] = overviews;
    progress("accessibility maps");
    report["maps"] = Json::array({write_access_map(a.out, w.paper, gl, "paper_cereal_box", a.quick ? 200 : 1000),
                                  write_access_map(a.out, w.cloud, gl, "captured_shelf", a.quick ? 200 : 1000)});
    progress.done();

    if (a.fixtures) report["fixtures"] = fixture_summaries(*a.fixtures);

    fs::create_directories(a.out);
    write_file_atomically(a.out / "table1.json", report.dump(2) + "\n");
    write_file_atomically(a.out / "table1.md", report_markdown(report) + maps_markdown(report));
    write_file_atomically(a.out / "table1.csv", report_csv(report));
    write_file_atomically(a.out / "fcl_columns.csv", report_fcl_csv(report));
    std::printf("%s", report_headlines(report).c_str());
    std::printf("wrote %s/table1.md, table1.csv, table1.json, fcl_columns.csv, plots/ and overviews/\n", a.out.c_str());
    return 0;
}

// The options, or nothing when --help printed the generated help.
std::optional<Args> parse(int argc, char** argv) {
    Args a;
    CLI::App app(description, program_name(argc, argv));
    app.add_flag("--quick", a.quick, "fewer sweep points, and 5 runs unless --repeat");
    const CLI::Option* repeat = add_repeat(app, a.repeat, 1000);
    app.add_option("--out", a.out, "where the report goes (default out/report)")->type_name("DIR");
    app.add_option("--scenes", a.scenes, "the bundled scenes (default: the source tree's scenes/)")->type_name("DIR");
    app.add_option("--fixtures", a.fixtures, "add a table of the result JSONs there")->type_name("DIR");
    // The report runs itself again as a child for these (run_part); not for users.
    app.add_option("--part", a.part, "egl|threads: measure one part into --part-json")->group("");
    app.add_option("--part-json", a.part_json, "")->group("");
    add_whole_number(app, "--threads", a.threads, 1, 256, "the child's thread count")->group("");
    if (!parse_command_line(app, argc, argv)) return std::nullopt;
    if (a.quick && repeat->count() == 0) a.repeat = 5;
    if (!a.part.empty() && (a.part != "egl" && a.part != "threads")) throw UsageError("--part must be egl or threads");
    if (!a.part.empty() && a.part_json.empty()) throw UsageError("--part needs --part-json");
    return a;
}

}  // namespace

int main(int argc, char** argv) try {
    const std::optional<Args> parsed = parse(argc, argv);
    if (!parsed) return 0;
    const Args& a = *parsed;
    if (a.part == "egl") return run_egl_part(a);
    if (a.part == "threads") return run_threads_part(a);
    return run_report(a);
} catch (...) {
    return report_current_error("visaccess-report");
}
