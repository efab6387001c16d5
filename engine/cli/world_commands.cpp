#include "cli/world_commands.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>

#include "visaccess/core/error.hpp"
#include "visaccess/core/stopwatch.hpp"
#include "visaccess/io/point_cloud.hpp"
#include "visaccess/io/scene_loader.hpp"
#include "visaccess/oracle/raycast/range_sensor.hpp"

namespace visaccess {

const char* const octree_help = R"(usage: visaccess octree SCENE --out FILE.ply

Builds the scene's multi-resolution octree (formats.md: every point cloud in one OctoMap
tree, each occupied node emitted whole at the level its centre's distance to the target's
centre allows) and writes the emitted cells as a binary PLY of vertices: the cell's centre
(x y z, metres, world frame), `size` (its edge, metres), its level's colour (red green blue:
level 0 red, 1 orange, 2 yellow, 3 green, 4 cyan, 5 blue, then purple) and `level`. Prints
the cells per level. Exit 2 when the scene has no point cloud.
)";

const char* const capture_description = R"(Simulates a range sensor: a pinhole camera ray-casts the scene's exact geometry (planes,
obstacles, every object, octree cells as cubes; nothing clipped) and writes the first hit
of every pixel as a point in the SENSOR frame (REP-103 optical frame: z forward, x right,
y down), as a binary PLY. Occluded surfaces get no points, as in a real capture. Prints the
sensor pose to put under a scene's `capture: {pose: ...}`.
POSE is X,Y,Z (the eye, metres) with --look-at X,Y,Z (image up is world z), or
X,Y,Z,QX,QY,QZ,QW (the optical frame's pose, quaternion in ROS order).)";

void add_capture_options(CLI::App& c, CaptureArguments& a) {
    c.footer(capture_description);
    c.add_option("SCENE", a.scene, "the scene file")->required();
    c.add_option("--camera", a.camera, "the sensor: its eye X,Y,Z (with --look-at) or its pose X,Y,Z,QX,QY,QZ,QW")
        ->type_name("POSE")->required();
    c.add_option("--look-at", a.look_at, "the point the camera looks at (with a 3-number --camera)")->type_name("X,Y,Z");
    c.add_option("--out", a.out, "the binary PLY to write")->type_name("FILE.ply")->required();
    c.add_option("--width", a.width, "image width in pixels (default 320)")->type_name("W");
    c.add_option("--height", a.height, "image height in pixels (default 240)")->type_name("H");
    c.add_option("--fov", a.fov, "horizontal field of view in degrees (default 60)")->type_name("DEG");
    c.add_option("--noise", a.noise, "Gaussian depth noise along each ray, metres (default 0)")->type_name("SIGMA");
    c.add_option("--seed", a.seed, "seed of the noise (default 1): the same seed gives the same cloud")->type_name("N");
    c.add_option("--max-range", a.max_range, "hits farther than M metres are dropped (default 10)")->type_name("M");
}

namespace {

// `--flag value` pairs after one positional SCENE; every flag must be known.
struct Arguments {
    std::string scene;
    std::map<std::string, std::string> values;
    std::optional<std::string> get(const std::string& flag) const {
        const auto it = values.find(flag);
        return it == values.end() ? std::nullopt : std::optional(it->second);
    }
};

Arguments parse_arguments(const std::string& command, const std::vector<std::string>& args,
                          std::initializer_list<const char*> flags) {
    Arguments a;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (!arg.empty() && arg[0] == '-') {
            bool known = false;
            for (const char* f : flags) known = known || arg == f;
            if (!known) throw UsageError("unknown option '" + arg + "' for " + command + " (try --help)");
            if (i + 1 >= args.size()) throw UsageError(arg + " needs a value");
            if (!a.values.emplace(arg, args[++i]).second) throw UsageError(arg + " given twice");
        } else if (a.scene.empty()) {
            a.scene = arg;
        } else {
            throw UsageError("unexpected argument '" + arg + "'");
        }
    }
    if (a.scene.empty()) throw UsageError(command + " needs a SCENE file");
    return a;
}

double parse_number(const std::string& flag, const std::string& text) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end || !std::isfinite(v)) throw UsageError(flag + " expects a number, got '" + text + "'");
    return v;
}

std::vector<double> parse_numbers(const std::string& flag, const std::string& text) {
    std::vector<double> out;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = text.find(',', start);
        out.push_back(parse_number(flag, text.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
        if (comma == std::string::npos) return out;
        start = comma + 1;
    }
}

long long parse_whole(const std::string& flag, const std::string& text, long long min, long long max) {
    char* end = nullptr;
    const long long v = std::strtoll(text.c_str(), &end, 10);
    if (text.empty() || *end || v < min || v > max)
        throw UsageError(flag + " must be a whole number from " + std::to_string(min) + " to " + std::to_string(max));
    return v;
}

void require_ply(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext != ".ply") throw UsageError("--out writes binary PLY: name a .ply file, got '" + path + "'");
}

std::array<std::uint8_t, 3> level_colour(std::size_t level) {
    static constexpr std::array<std::array<std::uint8_t, 3>, 7> palette{
        {{230, 40, 40}, {245, 150, 30}, {240, 220, 40}, {60, 190, 70}, {40, 200, 220}, {50, 90, 230}, {150, 60, 200}}};
    return palette[std::min(level, palette.size() - 1)];
}

}  // namespace

std::vector<double> parse_number_list(const std::string& flag, const std::string& text) { return parse_numbers(flag, text); }

int cmd_octree(const std::vector<std::string>& args) {
    const Arguments a = parse_arguments("octree", args, {"--out"});
    const auto out = a.get("--out");
    if (!out) throw UsageError("octree needs --out FILE.ply");
    require_ply(*out);
    const World world = load_scene(a.scene);
    if (!world.cells) throw UsageError("'" + a.scene + "' has no point cloud (no `points` obstacle, no `capture`): no octree");
    const CellSet& cells = *world.cells;
    std::vector<Vec3> centres;
    PlyVertexProperties extras;
    std::vector<std::size_t> per_level(world.octree->levels.size(), 0);
    for (const Cell& c : cells.cells) {
        centres.push_back(c.centre);
        extras.size.push_back(static_cast<float>(c.edge));
        extras.colour.push_back(level_colour(c.level));
        extras.level.push_back(c.level);
        ++per_level[c.level];
    }
    write_ply_points(*out, centres, extras);
    std::printf("%s: %zu points, %zu occupied leaves at %g m, %zu cells emitted (built in %.1f ms)\n", world.name.c_str(),
                cells.points, cells.leaves, world.octree->resolution, cells.cells.size(), world.build_timing.octree_ms);
    for (std::size_t i = 0; i < per_level.size(); ++i) {
        const OctreeLevel& l = world.octree->levels[i];
        char within[48];
        if (l.within) std::snprintf(within, sizeof within, "within %g m", *l.within);
        else std::snprintf(within, sizeof within, "beyond");
        std::printf("  level %zu (%s, cell %g m): %zu cells\n", i, within, l.cell, per_level[i]);
    }
    std::printf("wrote %s\n", out->c_str());
    return 0;
}

int cmd_capture(const CaptureArguments& a) {
    const std::string& out = a.out;
    require_ply(out);
    RangeCamera camera;
    const std::vector<double> c = parse_numbers("--camera", a.camera);
    const auto& look = a.look_at;
    if (c.size() == 3) {
        if (!look) throw UsageError("--camera X,Y,Z needs --look-at X,Y,Z");
        const std::vector<double> t = parse_numbers("--look-at", *look);
        if (t.size() != 3) throw UsageError("--look-at expects X,Y,Z");
        const Vec3 eye(c[0], c[1], c[2]), target(t[0], t[1], t[2]);
        if ((eye - target).norm() < 1e-9) throw UsageError("--camera and --look-at are the same point");
        camera.pose = look_at(eye, target);
    } else if (c.size() == 7) {
        if (look) throw UsageError("--look-at goes with a 3-number --camera, not a full pose");
        const Eigen::Quaterniond q(c[6], c[3], c[4], c[5]);
        if (q.norm() < 1e-12) throw UsageError("--camera has a zero quaternion");
        camera.pose = Pose::Identity();
        camera.pose.linear() = q.normalized().toRotationMatrix();
        camera.pose.translation() = Vec3(c[0], c[1], c[2]);
    } else {
        throw UsageError("--camera expects X,Y,Z or X,Y,Z,QX,QY,QZ,QW");
    }
    if (const auto& v = a.width) camera.width = static_cast<int>(parse_whole("--width", *v, 1, 8192));
    if (const auto& v = a.height) camera.height = static_cast<int>(parse_whole("--height", *v, 1, 8192));
    if (const auto& v = a.fov) {
        camera.fov_deg = parse_number("--fov", *v);
        if (!(camera.fov_deg > 0 && camera.fov_deg < 180)) throw UsageError("--fov must be in (0, 180) degrees");
    }
    if (const auto& v = a.noise) {
        camera.noise = parse_number("--noise", *v);
        if (camera.noise < 0) throw UsageError("--noise must not be negative");
    }
    if (const auto& v = a.seed) camera.seed = static_cast<std::uint64_t>(parse_whole("--seed", *v, 0, (1LL << 62)));
    if (const auto& v = a.max_range) {
        camera.max_range = parse_number("--max-range", *v);
        if (!(camera.max_range > 0)) throw UsageError("--max-range must be above zero");
    }

    const World world = load_scene(a.scene);
    std::vector<TriangleMesh> cubes;  // the octree's cells, as the oracles see them
    if (world.cells)
        for (const Cell& cell : world.cells->cells) cubes.push_back(cell_mesh(cell));
    std::vector<const TriangleMesh*> meshes;
    for (const auto& p : world.planes) meshes.push_back(&p);
    for (const auto& o : world.obstacles) meshes.push_back(&o);
    for (const auto& o : world.objects) meshes.push_back(&o.world);
    for (const auto& cube : cubes) meshes.push_back(&cube);
    const Stopwatch t;
    const std::vector<Vec3> points = simulate_range_capture(meshes, camera);
    const double ms = t.elapsed_ms();
    write_ply_points(out, points);
    const Eigen::Quaterniond q(camera.pose.linear());
    const Vec3 p = camera.pose.translation();
    std::printf("%s: %zu of %d x %d pixels hit (%.1f ms); wrote %s\n", world.name.c_str(), points.size(), camera.width,
                camera.height, ms, out.c_str());
    std::printf("sensor pose (for the scene's capture block):\n  pose: {position: [%.9g, %.9g, %.9g], "
                "orientation: {xyzw: [%.9g, %.9g, %.9g, %.9g]}}\n",
                p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w());
    return 0;
}

}  // namespace visaccess
