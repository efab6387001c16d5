#include "visaccess/report/query_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "visaccess/report/drawing.hpp"

namespace visaccess {
namespace {

constexpr int text_scale = picture_text_scale;
constexpr int pad = picture_pad;
constexpr Rgb white{255, 255, 255}, ink{20, 20, 20}, grey_ink{90, 90, 90}, outline{255, 215, 0},
    occluded_red{230, 20, 20}, free_green{30, 160, 60}, no_env{20, 24, 60};

// A panel's pixels: display pixel (dx, dy) shows grid pixel at(dx, dy), nearest neighbour,
// at `scale` display pixels per grid pixel (up or down).
struct PanelMap {
    PixelRect rect;
    double scale = 1;
    int width = 0, height = 0;
    PanelMap(const PixelRect& r, double s)
        : rect(r), scale(s), width(std::max(1, int(std::lround(r.width() * s)))),
          height(std::max(1, int(std::lround(r.height() * s)))) {}
    // Grid row 0 is the bottom; display row 0 the top.
    int gx(int dx) const { return rect.x0 + std::min(rect.width() - 1, int(dx / scale)); }
    int gy(int dy) const { return rect.y1 - 1 - std::min(rect.height() - 1, int(dy / scale)); }
};

// Small footprints scaled up (whole pixels) until the panel's shorter edge has `min_edge`
// pixels, as long as its longer edge stays within 1600 (a sliver stays a sliver).
double upscale_for(const PixelRect& r, int min_edge) {
    const double wanted = std::ceil(double(min_edge) / std::max(1, std::min(r.width(), r.height())));
    const double allowed = std::floor(1600.0 / std::max(1, std::max(r.width(), r.height())));
    return std::max(1.0, std::min(wanted, allowed));
}

struct DepthShade {
    float lo = 0, hi = 1;
    explicit DepthShade(const std::vector<float>& a, const std::vector<float>& b) {
        lo = std::numeric_limits<float>::infinity();
        hi = -lo;
        for (const auto* v : {&a, &b})
            for (float d : *v)
                if (std::isfinite(d)) lo = std::min(lo, d), hi = std::max(hi, d);
        if (!(hi > lo)) hi = lo + 1e-3f;
    }
    std::uint8_t grey(float d) const {  // near bright, far dark
        return static_cast<std::uint8_t>(235 - 175 * std::clamp((d - lo) / (hi - lo), 0.0f, 1.0f));
    }
};

Rgb environment_colour(const QueryPicture& p, const DepthShade& shade, int x, int y) {
    const float d = p.env_depth[p.index(x, y)];
    if (!std::isfinite(d)) return no_env;
    const std::uint8_t g = shade.grey(d);
    return {g, g, g};
}

bool has_body(const QueryPicture& p, int x, int y) { return std::isfinite(p.body_depth[p.index(x, y)]); }

// Paints one panel at (ox, oy); `outline_body` draws the body's outline over it.
template <typename Colour>
void paint_panel(RgbImage& img, int ox, int oy, const PanelMap& m, const QueryPicture& p, bool outline_body, Colour colour) {
    const int t = std::clamp(int(m.scale / 3), 2, 3);  // outline thickness in display pixels
    for (int dy = 0; dy < m.height; ++dy)
        for (int dx = 0; dx < m.width; ++dx) {
            const int x = m.gx(dx), y = m.gy(dy);
            Rgb c = colour(x, y);
            if (outline_body && has_body(p, x, y)) {
                // An edge: a display neighbour within t shows a pixel without the body (or lies outside).
                bool edge = false;
                for (const auto& [ex, ey] : {std::pair{-t, 0}, std::pair{t, 0}, std::pair{0, -t}, std::pair{0, t}}) {
                    const int nx = dx + ex, ny = dy + ey;
                    edge = edge || nx < 0 || ny < 0 || nx >= m.width || ny >= m.height || !has_body(p, m.gx(nx), m.gy(ny));
                }
                if (edge) c = outline;
            }
            img.set(ox + dx, oy + dy, c.r, c.g, c.b);
        }
}

std::uint64_t occluded_total(const QueryPicture& p) {
    std::uint64_t n = 0;
    for (std::uint32_t v : p.occluded) n += v;
    return n;
}

// A bar of a round length in cm, at most `max_px` display pixels long, and its label.
void draw_scale_bar(RgbImage& img, int x, int y, double metres_per_display_pixel, int max_px) {
    if (!(metres_per_display_pixel > 0)) return;
    double cm = 0;
    for (const double c : {50.0, 20.0, 10.0, 5.0, 2.0, 1.0, 0.5, 0.2, 0.1, 0.05, 0.02, 0.01})
        if (c / 100 / metres_per_display_pixel <= max_px) {
            cm = c;
            break;
        }
    if (cm == 0) return;
    const int len = std::max(1, int(std::lround(cm / 100 / metres_per_display_pixel)));
    fill_rect(img, x, y + 6, len, 3, ink);
    fill_rect(img, x, y, 3, 15, ink);
    fill_rect(img, x + len - 3, y, 3, 15, ink);
    char label[32];
    std::snprintf(label, sizeof label, "%g cm", cm);
    draw_text(img, x + len + 8, y, label, text_scale, ink);
}

std::string sample_text(const PictureLabels& l) {
    std::string t = l.sample ? "  sample " + std::to_string(*l.sample) : "";
    char buf[48];
    if (l.stand_off > 0) std::snprintf(buf, sizeof buf, "  back %.2f mm", l.stand_off * 1e3), t += buf;
    if (l.grown > 0) std::snprintf(buf, sizeof buf, "  grown %.2f mm", l.grown * 1e3), t += buf;
    return t;
}

}  // namespace

QueryCaption query_caption(const QueryPicture& p, const PictureLabels& labels) {
    const std::uint64_t occluded = occluded_total(p);
    QueryCaption c;
    c.blocked = occluded > 0;
    c.line1 = labels.scene + "  direction " + labels.direction + "  " + labels.body + sample_text(labels);
    c.line2 = "occluded back-face samples: " + std::to_string(occluded) + "  ->  " +
              (occluded ? (labels.body == "object" ? "BLOCKED (not retrievable)" : "BLOCKED (gripper cannot pass)")
                        : (labels.body == "object" ? "FREE (retrievable)" : "FREE (gripper fits)"));
    return c;
}

RgbImage render_query_picture(const QueryPicture& p, const PictureLabels& labels) {
    const PixelRect& r = p.rect;
    const PanelMap m(r.empty() ? PixelRect{0, 0, 1, 1} : r, r.empty() ? 1.0 : upscale_for(r, 160));
    const DepthShade shade(p.env_depth, p.body_depth);
    const QueryCaption caption = query_caption(p, labels);
    const bool occluded = caption.blocked;
    const std::string& line1 = caption.line1;
    const std::string& line2 = caption.line2;
    const char* titles[3] = {"environment depth", "body back faces", "occluded red, free green"};
    const int th = text_height(text_scale), caption_h = pad + 2 * th + 6 + pad, title_h = th + 6, footer_h = pad + 16 + 6 + th + pad;
    int panels_w = 3 * m.width + 2 * pad;
    for (const char* t : titles) panels_w = std::max(panels_w, 3 * (text_width(t, text_scale) + pad));
    const int panel_step = (panels_w + pad) / 3;
    const int w = 2 * pad + std::max({panels_w, text_width(line1, text_scale), text_width(line2, text_scale)});
    const int h = caption_h + title_h + m.height + footer_h;
    RgbImage img(w, h);
    fill_rect(img, 0, 0, w, h, white);
    fill_rect(img, 0, 0, w, caption_h - pad / 2, picture_caption_background);
    draw_text(img, pad, pad, line1, text_scale, ink);
    draw_text(img, pad, pad + th + 6, line2, text_scale, occluded ? occluded_red : free_green);
    const int panels_y = caption_h + title_h;
    for (int k = 0; k < 3; ++k) draw_text(img, pad + k * panel_step, caption_h, titles[k], text_scale, grey_ink);
    if (!r.empty()) {
        paint_panel(img, pad, panels_y, m, p, true, [&](int x, int y) { return environment_colour(p, shade, x, y); });
        paint_panel(img, pad + panel_step, panels_y, m, p, false, [&](int x, int y) {
            const float d = p.body_depth[p.index(x, y)];
            if (!std::isfinite(d)) return Rgb{0, 0, 0};
            const std::uint8_t g = shade.grey(d);
            return Rgb{std::uint8_t(g / 3), std::uint8_t(g / 2 + 40), g};
        });
        paint_panel(img, pad + 2 * panel_step, panels_y, m, p, false, [&](int x, int y) {
            const std::size_t i = p.index(x, y);
            const Rgb e = environment_colour(p, shade, x, y);
            if (p.occluded[i] > 0) return occluded_red;
            if (std::isfinite(p.body_depth[i])) return Rgb{std::uint8_t(e.r / 2), std::uint8_t(e.g / 2 + 100), std::uint8_t(e.b / 2)};
            return e;
        });
    }
    const int footer_y = panels_y + m.height + pad;
    draw_scale_bar(img, pad, footer_y, labels.resolution / m.scale, std::max(40, m.width * 2 / 3));
    draw_text(img, pad, footer_y + 16 + 6, "near bright, far dark; dark blue: no environment; yellow: body outline",
              text_scale, grey_ink);
    return img;
}

RgbImage render_overview(const std::string& scene, const std::vector<OverviewPanel>& panels) {
    constexpr int panel_h = 300;  // every direction at one display height
    const int th = text_height(text_scale);
    std::vector<PanelMap> maps;
    int w = pad;
    for (const OverviewPanel& p : panels) {
        const PixelRect r = p.picture.rect.empty() ? PixelRect{0, 0, 1, 1} : p.picture.rect;
        maps.emplace_back(r, double(panel_h) / r.height());
        w += std::max({maps.back().width, text_width(p.verdict, text_scale), text_width("direction " + p.direction, text_scale)}) + 4 * pad;
    }
    const std::string title = scene + ": the environment along each access direction, the target outlined";
    w = std::max(w, 2 * pad + text_width(title, text_scale));
    const int h = pad + th + pad + th + 6 + panel_h + 6 + th + pad + 16 + 6 + th + pad;
    RgbImage img(w, h);
    fill_rect(img, 0, 0, w, h, white);
    draw_text(img, pad, pad, title, text_scale, ink);
    int x = pad;
    const int title_y = pad + th + pad, panel_y = title_y + th + 6;
    for (std::size_t k = 0; k < panels.size(); ++k) {
        const OverviewPanel& p = panels[k];
        const PanelMap& m = maps[k];
        draw_text(img, x, title_y, "direction " + p.direction, text_scale, ink);
        if (!p.picture.rect.empty()) {
            const DepthShade shade(p.picture.env_depth, p.picture.body_depth);
            paint_panel(img, x, panel_y, m, p.picture, true, [&](int gx, int gy) {
                if (p.picture.occluded[p.picture.index(gx, gy)] > 0) return occluded_red;
                return environment_colour(p.picture, shade, gx, gy);
            });
        }
        frame_rect(img, x - 1, panel_y - 1, m.width + 2, m.height + 2, 1, grey_ink);
        draw_text(img, x, panel_y + panel_h + 6, p.verdict, text_scale, p.occluded ? occluded_red : free_green);
        draw_scale_bar(img, x, panel_y + panel_h + 6 + th + pad, p.resolution / m.scale, std::max(40, m.width / 2));
        x += std::max({m.width, text_width(p.verdict, text_scale), text_width("direction " + p.direction, text_scale)}) + 4 * pad;
    }
    draw_text(img, pad, h - pad - th, "red: the target's back faces behind the environment (occluded)", text_scale, grey_ink);
    return img;
}

RgbImage render_difference_picture(const QueryPicture& a, const QueryPicture& b) {
    const PixelRect& r = a.rect;
    if (r.empty()) return RgbImage(1, 1);
    const PanelMap m(r, upscale_for(r, 96));
    RgbImage img(m.width, m.height);
    const DepthShade shade(a.env_depth, a.body_depth);
    paint_panel(img, 0, 0, m, a, false, [&](int x, int y) {
        const std::size_t i = a.index(x, y);
        const float d = a.env_depth[i];
        const std::uint8_t g = std::isfinite(d) ? shade.grey(d) : 40;
        const bool in_a = a.occluded[i] > 0, in_b = b.occluded[i] > 0;
        if (in_a && in_b && a.occluded[i] == b.occluded[i]) return Rgb{200, 30, 30};
        if (in_a && !in_b) return Rgb{255, 0, 255};
        if (in_b && !in_a) return Rgb{0, 255, 255};
        if (in_a && in_b) return Rgb{255, 200, 0};  // both occluded, different layer counts
        return Rgb{g, g, g};
    });
    return img;
}

std::string query_picture_name(std::size_t sequence, const std::string& direction, const std::string& body,
                               const std::string& sample_suffix) {
    char prefix[16];
    std::snprintf(prefix, sizeof prefix, "q%02zu_", sequence);
    std::string dir;
    for (char ch : direction) dir += (std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '+') ? ch : '_';
    return prefix + dir + "_" + body + sample_suffix + ".png";
}

}  // namespace visaccess
