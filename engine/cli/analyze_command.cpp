#include "cli/analysis_commands.hpp"

// visaccess analyze SCENE...: each scene's table, result JSON, grasp, query pictures and
// scene picture, and the contact sheet of a batch.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "cli/scene_analysis.hpp"
#include "visaccess/analysis/grasp_output.hpp"
#include "visaccess/analysis/result_json.hpp"
#include "visaccess/core/error.hpp"
#include "visaccess/core/safe_write.hpp"
#include "visaccess/report/contact_sheet.hpp"
#include "visaccess/report/png.hpp"
#include "visaccess/report/query_picture.hpp"
#include "visaccess/report/scene_picture.hpp"
#include "visaccess/report/summary.hpp"

namespace fs = std::filesystem;

namespace visaccess {
namespace {

// A unique temporary beside the target, synced, then renamed (core/safe_write.hpp): a
// reader never sees half a file, and no temporary is left behind.
void write_atomically(const fs::path& path, const std::string& text) { write_file_atomically(path, text); }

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
ContactSheetEntry write_scene_picture(const CommandLine& o, const World& world, const AnalysisResult& r, Oracle& oracle) {
    const fs::path dir(*o.scene_pictures);
    const std::string stem = fs::path(o.scene).stem().string();
    write_png(dir / (stem + ".png"), render_scene_picture(world, &r, oracle).image);
    ContactSheetEntry e{world.name, o.scene, stem + ".png", scene_answer(&r), "", false};
    if (o.json_out && *o.json_out != "-") e.result = fs::relative(fs::absolute(*o.json_out), fs::absolute(dir)).string();
    return e;
}

int analyze_one(const CommandLine& o, std::unique_ptr<Oracle>& oracle, std::vector<ContactSheetEntry>* sheet = nullptr) {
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

}  // namespace

// analyze SCENE...: every scene in this process on one oracle, in the order given. With
// --json-dir each result goes to DIR/STEM.json; a scene's bad input is reported and the
// batch goes on (exit 2 at the end); no GL context (exit 3) ends it.
int cmd_analyze(const CommandLine& o) {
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
        CommandLine run = o;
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

}  // namespace visaccess
