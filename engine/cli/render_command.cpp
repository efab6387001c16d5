#include "cli/analysis_commands.hpp"

// visaccess render SCENE --out FILE.png: the scene as a person sees it, with the verdicts
// of a result or of a fresh analysis.

#include <cctype>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/scene_analysis.hpp"
#include "cli/world_commands.hpp"
#include "visaccess/analysis/result_json.hpp"
#include "visaccess/core/error.hpp"
#include "visaccess/report/png.hpp"
#include "visaccess/report/scene_picture.hpp"

namespace fs = std::filesystem;

namespace visaccess {
namespace {

// A point given as X,Y,Z on the command line.
Vec3 parse_point(const std::string& flag, const std::string& text) {
    const std::vector<double> v = parse_number_list(flag, text);
    if (v.size() != 3) throw UsageError(flag + " expects X,Y,Z");
    return Vec3(v[0], v[1], v[2]);
}

ScenePictureOptions scene_picture_options(const CommandLine& o) {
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

}  // namespace

int cmd_render(const CommandLine& o) {
    std::string ext = fs::path(*o.picture_out).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext != ".png") throw UsageError("--out writes a PNG: name a .png file, got '" + *o.picture_out + "'");
    if (o.result_in && o.analyze_first) throw UsageError("--result and --analyze do not go together");
    const ScenePictureOptions options = scene_picture_options(o);
    World world;
    load_with_overrides(o, world);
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

}  // namespace visaccess
