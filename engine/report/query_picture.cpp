#include "report/query_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace visaccess {
namespace {

// Tiny footprints are scaled up so that a person can see them.
int scale_for(const PixelRect& r) { return std::clamp(96 / std::max(1, std::min(r.width(), r.height())), 1, 8); }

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

template <typename Paint>
void paint_panel(RgbImage& img, int panel, const PixelRect& r, int scale, Paint paint) {
    const int panel_w = r.width() * scale + 4;
    for (int y = r.y0; y < r.y1; ++y)
        for (int x = r.x0; x < r.x1; ++x) {
            std::uint8_t c[3];
            paint(x, y, c);
            // Grid row 0 is the bottom; image row 0 the top.
            const int iy0 = (r.y1 - 1 - y) * scale, ix0 = panel * panel_w + (x - r.x0) * scale;
            for (int dy = 0; dy < scale; ++dy)
                for (int dx = 0; dx < scale; ++dx) img.set(ix0 + dx, iy0 + dy, c[0], c[1], c[2]);
        }
}

RgbImage blank(const PixelRect& r, int panels, int scale) {
    const int w = std::max(1, panels * (r.width() * scale + 4) - 4), h = std::max(1, r.height() * scale);
    RgbImage img(w, h);
    std::fill(img.rgb.begin(), img.rgb.end(), std::uint8_t(255));  // white gutters between panels
    return img;
}

}  // namespace

RgbImage render_query_picture(const QueryPicture& p) {
    const PixelRect& r = p.rect;
    if (r.empty()) return RgbImage(1, 1);
    const int scale = scale_for(r);
    RgbImage img = blank(r, 3, scale);
    const DepthShade shade(p.env_depth, p.body_depth);
    const auto env = [&](int x, int y, std::uint8_t* c) {
        const float d = p.env_depth[p.index(x, y)];
        if (std::isfinite(d)) c[0] = c[1] = c[2] = shade.grey(d);
        else c[0] = 20, c[1] = 24, c[2] = 60;
    };
    paint_panel(img, 0, r, scale, env);
    paint_panel(img, 1, r, scale, [&](int x, int y, std::uint8_t* c) {
        const float d = p.body_depth[p.index(x, y)];
        if (std::isfinite(d)) {
            const std::uint8_t g = shade.grey(d);
            c[0] = static_cast<std::uint8_t>(g / 3), c[1] = static_cast<std::uint8_t>(g / 2 + 40), c[2] = g;
        } else {
            c[0] = c[1] = c[2] = 0;
        }
    });
    paint_panel(img, 2, r, scale, [&](int x, int y, std::uint8_t* c) {
        const std::size_t i = p.index(x, y);
        env(x, y, c);
        if (p.occluded[i] > 0) c[0] = 230, c[1] = 20, c[2] = 20;
        else if (std::isfinite(p.body_depth[i])) c[0] = static_cast<std::uint8_t>(c[0] / 2), c[1] = static_cast<std::uint8_t>(c[1] / 2 + 100), c[2] = static_cast<std::uint8_t>(c[2] / 2);
    });
    return img;
}

RgbImage render_difference_picture(const QueryPicture& a, const QueryPicture& b) {
    const PixelRect& r = a.rect;
    if (r.empty()) return RgbImage(1, 1);
    const int scale = scale_for(r);
    RgbImage img = blank(r, 1, scale);
    const DepthShade shade(a.env_depth, a.body_depth);
    paint_panel(img, 0, r, scale, [&](int x, int y, std::uint8_t* c) {
        const std::size_t i = a.index(x, y);
        const float d = a.env_depth[i];
        const std::uint8_t g = std::isfinite(d) ? shade.grey(d) : 40;
        c[0] = c[1] = c[2] = g;
        const bool in_a = a.occluded[i] > 0, in_b = b.occluded[i] > 0;
        if (in_a && in_b && a.occluded[i] == b.occluded[i]) c[0] = 200, c[1] = 30, c[2] = 30;
        else if (in_a && !in_b) c[0] = 255, c[1] = 0, c[2] = 255;
        else if (in_b && !in_a) c[0] = 0, c[1] = 255, c[2] = 255;
        else if (in_a && in_b) c[0] = 255, c[1] = 200, c[2] = 0;  // both occluded, different layer counts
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
