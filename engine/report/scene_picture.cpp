#include "visaccess/report/scene_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "visaccess/report/drawing.hpp"

namespace visaccess {
namespace {

constexpr int text_scale = 2, pad = 8;
constexpr Rgb strip{235, 235, 240}, grey_ink{90, 90, 90};

// The light comes from above, in front and to the left, fixed in the world: a face's
// brightness says its orientation the same way in every picture.
const Vec3 light = Vec3(-0.35, -0.55, 1.0).normalized();

Rgb8 lit(Rgb c, const Vec3& a, const Vec3& b, const Vec3& c3) {
    const Vec3 n = (b - a).cross(c3 - a);
    const double k = n.norm() > 0 ? 0.55 + 0.45 * std::abs(n.normalized().dot(light)) : 0.55;
    const auto f = [k](std::uint8_t v) { return static_cast<std::uint8_t>(std::lround(v * k)); };
    return {f(c.r), f(c.g), f(c.b)};
}

ShadedScene shade(const SceneDrawing& d) {
    ShadedScene s;
    s.background = {scene_colours::background.r, scene_colours::background.g, scene_colours::background.b};
    for (const DrawnSolid& solid : d.solids) {
        for (const auto& t : solid.mesh.triangles) {
            const Vec3 &a = solid.mesh.vertices[t[0]], &b = solid.mesh.vertices[t[1]], &c = solid.mesh.vertices[t[2]];
            s.triangles.push_back({a, b, c});
            s.colours.push_back(lit(solid.colour, a, b, c));
        }
    }
    return s;
}

std::string format_point(const Vec3& p) {
    char text[96];
    std::snprintf(text, sizeof text, "(%.3g, %.3g, %.3g)", p.x(), p.y(), p.z());
    return text;
}

// Near and far planes around everything drawn.
void fit_depth(PerspectiveCamera& camera, const SceneDrawing& d, const AlignedBox& workspace) {
    AlignedBox all = workspace;
    for (const DrawnSolid& s : d.solids) {
        const AlignedBox b = s.mesh.bounds();
        if (!b.empty()) all.extend(b.min), all.extend(b.max);
    }
    for (const DrawnPoint& p : d.points) all.extend(p.p);
    double lo = INFINITY, hi = 0;
    for (const Vec3& c : all.corners()) {
        const double z = (c - camera.eye).dot(camera.forward());
        lo = std::min(lo, z), hi = std::max(hi, z);
    }
    hi = std::max(hi, 1e-3) * 1.05;
    camera.far = hi;
    camera.near = std::max(lo * 0.9, hi * 1e-4);
}

// Lines and points over the oracle's frame, at its size, each pixel kept where it is no
// farther than the surface there (a line on a face shows; one behind it does not).
class Overlay {
public:
    Overlay(RenderedFrame& f, const PerspectiveCamera& c, int brush) : frame_(f), camera_(c), brush_(brush) {}

    void point(const Vec3& p, Rgb colour) {
        if (auto q = camera_.project(p)) splat(q->x(), q->y(), q->z(), colour, false);
    }
    void line(Vec3 a, Vec3 b, Rgb colour, bool always) {
        // Cut at the near plane, then step in screen space with depth interpolated as 1/z.
        const Vec3 f = camera_.forward();
        const double near = camera_.near * 1.001;
        double za = (a - camera_.eye).dot(f), zb = (b - camera_.eye).dot(f);
        if (za < near && zb < near) return;
        if (za < near) a = a + (b - a) * ((near - za) / (zb - za)), za = near;
        if (zb < near) b = b + (a - b) * ((near - zb) / (za - zb)), zb = near;
        const auto pa = camera_.project(a), pb = camera_.project(b);
        if (!pa || !pb) return;
        const double steps = std::ceil(std::max(std::abs(pb->x() - pa->x()), std::abs(pb->y() - pa->y())));
        if (steps > 1e5) return;  // a line past the frame's edge by far: nothing of it to see
        for (int i = 0; i <= steps; ++i) {
            const double t = steps > 0 ? i / steps : 0.0;
            const double inv = (1 - t) / pa->z() + t / pb->z();
            splat(pa->x() + t * (pb->x() - pa->x()), pa->y() + t * (pb->y() - pa->y()), 1.0 / inv, colour, always);
        }
    }

private:
    void splat(double x, double y, double z, Rgb c, bool always) {
        // Snapped to the supersampling grid: a point or a line step is one whole picture pixel.
        const int x0 = int(std::floor(x / brush_)) * brush_, y0 = int(std::floor(y / brush_)) * brush_;
        for (int yy = y0; yy < y0 + brush_; ++yy)
            for (int xx = x0; xx < x0 + brush_; ++xx) {
                if (xx < 0 || yy < 0 || xx >= frame_.width || yy >= frame_.height) continue;
                const std::size_t i = static_cast<std::size_t>(yy) * frame_.width + xx;
                // A surface a line lies on is within rounding of it: 0.3 % of the depth.
                if (!always && !(z <= frame_.depth[i] * 1.003)) continue;
                frame_.rgb[i * 3] = c.r, frame_.rgb[i * 3 + 1] = c.g, frame_.rgb[i * 3 + 2] = c.b;
            }
    }
    RenderedFrame& frame_;
    const PerspectiveCamera& camera_;
    int brush_;
};

// The supersampled frame filtered down by `factor` (box filter, rounded).
RgbImage downsample(const RenderedFrame& f, int factor) {
    RgbImage out(f.width / factor, f.height / factor);
    const int n = factor * factor;
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) {
            int sum[3] = {0, 0, 0};
            for (int dy = 0; dy < factor; ++dy)
                for (int dx = 0; dx < factor; ++dx) {
                    const std::size_t i = (static_cast<std::size_t>(y * factor + dy) * f.width + x * factor + dx) * 3;
                    for (int k = 0; k < 3; ++k) sum[k] += f.rgb[i + k];
                }
            out.set(x, y, std::uint8_t((sum[0] + n / 2) / n), std::uint8_t((sum[1] + n / 2) / n),
                    std::uint8_t((sum[2] + n / 2) / n));
        }
    return out;
}

// `text` cut to `width` pixels, ending in "..." where it was cut.
std::string fitted(const std::string& text, int width) {
    if (text_width(text, text_scale) <= width) return text;
    std::string t = text;
    while (!t.empty() && text_width(t + "...", text_scale) > width) t.pop_back();
    return t + "...";
}

struct LegendEntry {
    std::string word;
    Rgb colour;
};

std::vector<LegendEntry> legend(const World& world, const SceneDrawing& d, const AnalysisResult* result) {
    std::vector<LegendEntry> e = {{"target", scene_colours::target}};
    const auto has = [&](const std::string& what) {
        return std::any_of(d.solids.begin(), d.solids.end(), [&](const DrawnSolid& s) { return s.what.rfind(what, 0) == 0; });
    };
    if (has("object")) e.push_back({"object", scene_colours::object});
    if (has("obstacle")) e.push_back({"obstacle", scene_colours::obstacle});
    if (has("plane")) e.push_back({"plane", scene_colours::plane});
    if (world.cells && world.octree)
        for (std::size_t level = 0; level < world.octree->levels.size(); ++level)
            e.push_back({"cells " + std::to_string(world.octree->levels[level].cell * 100.0).substr(0, 4) + " cm",
                         scene_colours::cell(level)});
    if (world.captured_cloud) {
        e.push_back({"points: plane", scene_colours::plane_point});
        e.push_back({"object", scene_colours::object_point});
        e.push_back({"obstacle", scene_colours::obstacle_point});
        e.push_back({"sensor", scene_colours::frustum});
    }
    if (result) {
        e.push_back({"accessible", scene_colours::accessible});
        e.push_back({"gripper blocked", scene_colours::gripper_blocked});
        e.push_back({"not retrievable", scene_colours::blocked});
        if (std::any_of(result->directions.begin(), result->directions.end(), [](const DirectionResult& r) { return !r.evaluated; }))
            e.push_back({"not evaluated", scene_colours::not_evaluated});
        if (has("gripper")) e.push_back({"gripper", scene_colours::gripper});
    }
    e.push_back({"workspace", scene_colours::workspace});
    return e;
}

// Legend entries in rows that fit `width`: a swatch, then the word.
std::vector<std::vector<LegendEntry>> legend_rows(const std::vector<LegendEntry>& entries, int width) {
    std::vector<std::vector<LegendEntry>> rows(1);
    int x = pad;
    for (const LegendEntry& e : entries) {
        const int w = text_height(text_scale) + 6 + text_width(e.word, text_scale) + 18;
        if (x + w > width - pad && !rows.back().empty()) rows.emplace_back(), x = pad;
        rows.back().push_back(e);
        x += w;
    }
    return rows;
}

}  // namespace

PerspectiveCamera default_scene_camera(const World& world, int width, int height) {
    PerspectiveCamera c;
    c.width = width, c.height = height;
    c.look_at = world.workspace.centre();
    const double radius = 0.5 * (world.workspace.max - world.workspace.min).norm();
    const double distance = radius / std::sin(0.5 * c.fov_y) * 1.02;
    c.eye = c.look_at + Vec3(0.45, -1.0, 0.8).normalized() * distance;
    return c;
}

std::optional<std::pair<int, int>> ScenePicture::pixel_of(const Vec3& p) const {
    const auto q = camera.project(p);
    if (!q) return std::nullopt;
    return std::pair<int, int>{int(std::floor(q->x())), view_top + int(std::floor(q->y()))};
}

std::string scene_answer(const AnalysisResult* result) {
    if (!result) return "no analysis";
    if (!result->choice) return "not accessible";
    const DirectionResult& d = result->directions[result->choice->direction];
    return "accessible along " + d.name + " (sample " + std::to_string(d.gripper[result->choice->trial].index) + ")";
}

ScenePicture render_scene_picture(const World& world, const AnalysisResult* result, Oracle& oracle,
                                  const ScenePictureOptions& options) {
    if (options.width < 16 || options.height < 16 || options.width > 4096 || options.height > 4096)
        throw std::invalid_argument("a scene picture is 16 to 4096 pixels wide and high");
    if (options.supersample < 1 || options.supersample > 4) throw std::invalid_argument("supersampling is 1 to 4");
    PerspectiveCamera camera = default_scene_camera(world, options.width, options.height);
    if (options.eye) camera.eye = *options.eye;
    if (options.look_at) camera.look_at = *options.look_at;
    if (!((camera.look_at - camera.eye).norm() > 1e-9)) throw std::invalid_argument("the camera is on its look-at point");

    const SceneDrawing drawing = draw_scene(world, result);
    fit_depth(camera, drawing, world.workspace);
    const int ss = options.supersample;
    const PerspectiveCamera fine = camera.scaled(ss);
    RenderedFrame frame = oracle.render(shade(drawing), fine);
    Overlay overlay(frame, fine, ss);
    for (const DrawnPoint& p : drawing.points) overlay.point(p.p, p.colour);
    for (const DrawnLine& l : drawing.lines) overlay.line(l.a, l.b, l.colour, l.always_visible);
    const RgbImage view = downsample(frame, ss);

    ScenePicture picture;
    picture.camera = camera;
    picture.caption[0] = world.name + " | target " + world.target_object().id + " | " + scene_answer(result);
    // The renderer without its version details: "osmesa: llvmpipe", "Embree ray caster".
    const std::string renderer = oracle.renderer().substr(0, oracle.renderer().find(" ("));
    picture.caption[1] = "eye " + format_point(camera.eye) + " m, looking at " + format_point(camera.look_at) +
                         " | drawn by " + renderer;
    const int line = text_height(text_scale);
    const int caption_h = pad + line + 6 + line + pad;
    const auto rows = legend_rows(legend(world, drawing, result), options.width);
    const int legend_h = pad + static_cast<int>(rows.size()) * (line + 6) + pad - 6;
    picture.view_top = caption_h;
    picture.image = RgbImage(options.width, caption_h + options.height + legend_h);
    RgbImage& img = picture.image;
    fill_rect(img, 0, 0, img.width, img.height, strip);
    blit(img, view, 0, caption_h);
    draw_text(img, pad, pad, fitted(picture.caption[0], options.width - 2 * pad), text_scale, scene_colours::ink);
    draw_text(img, pad, pad + line + 6, fitted(picture.caption[1], options.width - 2 * pad), text_scale, grey_ink);
    for (const DrawnLabel& l : drawing.labels) {
        const auto p = camera.project(l.anchor);
        if (!p) continue;
        const int x = int(std::lround(p->x())), y = caption_h + int(std::lround(p->y())) - line / 2;
        if (x < 0 || x >= options.width || y < caption_h || y + line > caption_h + options.height) continue;
        draw_text(img, x, y, l.text, text_scale, l.colour);
    }
    // Whatever a label drew past the view's bottom edge is covered by the legend strip.
    fill_rect(img, 0, caption_h + options.height, img.width, legend_h, strip);
    int y = caption_h + options.height + pad;
    for (const auto& row : rows) {
        int x = pad;
        for (const LegendEntry& e : row) {
            fill_rect(img, x, y, line, line, e.colour);
            x += line + 6;
            draw_text(img, x, y, e.word, text_scale, scene_colours::ink);
            x += text_width(e.word, text_scale) + 18;
        }
        y += line + 6;
    }
    return picture;
}

}  // namespace visaccess
