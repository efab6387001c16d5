#include "visaccess/report/map_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "visaccess/report/drawing.hpp"

namespace visaccess {
namespace {

constexpr int radius = MapPictureLayout{}.radius;  // of a disc, pixels
constexpr int pad = 16, scale = 2;
constexpr Rgb background{250, 250, 252}, ink{20, 20, 30}, free_colour{120, 200, 120}, blocked_colour{220, 110, 100},
    outside{235, 235, 240}, ring{0, 0, 0}, mismatch{200, 0, 200};

std::string fixed(double v, int digits) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", digits, v);
    return text;
}

using Layout = MapPictureLayout;
Layout layout(std::size_t caption_lines) { return map_picture_layout(caption_lines); }

// Picture pixel of a disc point.
std::pair<int, int> to_pixel(const Layout& l, const DiscPoint& p) {
    return {int(std::lround(l.cx(p.disc) + p.x * radius)), int(std::lround(l.cy() - p.y * radius))};
}

void dot(RgbImage& img, int x, int y, int r, Rgb c) {
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx)
            if (dx * dx + dy * dy <= r * r && x + dx >= 0 && y + dy >= 0 && x + dx < img.width && y + dy < img.height)
                img.set(x + dx, y + dy, c.r, c.g, c.b);
}

void circle(RgbImage& img, int x, int y, double r, Rgb c) {
    const int steps = std::max(16, int(8 * r));
    for (int k = 0; k < steps; ++k) {
        const double a = 2 * std::numbers::pi * k / steps;
        fill_rect(img, int(std::lround(x + r * std::cos(a))), int(std::lround(y + r * std::sin(a))), 1, 1, c);
    }
}

// The world axes a disc shows: +x, -x, +y, -y on its rim (the horizon), its pole at the centre.
struct AxisMark {
    const char* label;
    double x, y;  // in the unit disc
};
constexpr AxisMark rim_marks[] = {{"+x", 1, 0}, {"-x", -1, 0}, {"+y", 0, 1}, {"-y", 0, -1}};

// Scene and access names are the user's text.
std::string xml(const std::string& t) {
    std::string o;
    for (const char c : t) {
        if (c == '&') o += "&amp;";
        else if (c == '<') o += "&lt;";
        else if (c == '>') o += "&gt;";
        else if (c == '"') o += "&quot;";
        else o += c;
    }
    return o;
}

std::string verdict_word(bool free) { return free ? "free" : "blocked"; }

std::string access_label(const StoredAccessVerdict& a, const AccessMap& map) {
    std::string text = a.name + ": " + verdict_word(a.retrievable);
    if (!a.agrees) text += " (map " + verdict_word(map.directions[a.nearest].retrievable) + ")";
    return text;
}

}  // namespace

MapPictureLayout map_picture_layout(std::size_t caption_lines) {
    MapPictureLayout l;
    l.top = pad + int(caption_lines) * 10 * scale + 24;  // room for the rims' "+y"
    l.width = 4 * l.radius + 4 * l.margin;
    l.height = l.cy() + l.radius + 36 + 10 * scale + 8 + 2 * 12 + pad;
    return l;
}

DiscPoint project_way_out(const Vec3& w_in) {
    const Vec3 w = w_in.normalized();
    DiscPoint p;
    p.disc = w.z() >= 0 ? 0 : 1;
    const double r = std::sqrt(std::max(0.0, 1.0 - std::abs(w.z())));
    const double h = std::hypot(w.x(), w.y());
    if (h > 0) p.x = r * w.x() / h, p.y = r * w.y() / h;
    return p;
}

std::optional<Vec3> unproject_way_out(int disc, double x, double y) {
    const double rho2 = x * x + y * y;
    if (rho2 > 1.0) return std::nullopt;
    const double z = 1.0 - rho2;
    const double h = std::sqrt(std::max(0.0, 1.0 - z * z)), rho = std::sqrt(rho2);
    const Vec3 w = rho > 0 ? Vec3(h * x / rho, h * y / rho, disc == 0 ? z : -z) : Vec3(0, 0, disc == 0 ? 1 : -1);
    return w;
}

std::vector<std::string> map_caption(const AccessMap& map, const std::vector<StoredAccessVerdict>& access) {
    std::vector<std::string> lines;
    lines.push_back(map.scene + ", target " + map.target + ": " + std::to_string(map.directions.size()) + " directions");
    lines.push_back("free " + fixed(100 * map.free_fraction(), 1) + " %, oracle " + map.oracle + ", " +
                    fixed(map.timing.total_ms, 0) + " ms, grid " +
                    fixed(1e3 * map.settings.resolution, 2) + " mm" + (map.settings.conservative ? ", conservative" : "") +
                    (map.settings.counts == Counts::fast ? ", fast counts" : ""));
    std::size_t agree = 0;
    for (const auto& a : access) agree += a.agrees;
    if (!access.empty())
        lines.push_back("stored access: " + std::to_string(agree) + " of " + std::to_string(access.size()) +
                        " as the nearest map direction");
    return lines;
}

RgbImage render_map_picture(const AccessMap& map, const std::vector<StoredAccessVerdict>& access) {
    const std::vector<std::string> caption = map_caption(map, access);
    const Layout l = layout(caption.size());
    RgbImage img(l.width, l.height);
    fill_rect(img, 0, 0, l.width, l.height, background);
    for (std::size_t i = 0; i < caption.size(); ++i) draw_text(img, pad, pad / 2 + int(i) * 10 * scale, caption[i], scale, ink);

    // Each pixel of a disc: the verdict of the map direction nearest its way out.
    std::vector<Vec3> ways_out;
    for (const MapDirection& d : map.directions) ways_out.push_back(-d.direction);
    for (int disc = 0; disc < 2; ++disc)
        for (int py = -radius; py <= radius; ++py)
            for (int px = -radius; px <= radius; ++px) {
                const auto w = unproject_way_out(disc, (px + 0.0) / radius, -(py + 0.0) / radius);
                if (!w) continue;
                Rgb c = outside;
                double best = -2;
                for (std::size_t i = 0; i < ways_out.size(); ++i) {
                    const double dot = ways_out[i].dot(*w);
                    if (dot > best) best = dot, c = map.directions[i].retrievable ? free_colour : blocked_colour;
                }
                img.set(l.cx(disc) + px, l.cy() + py, c.r, c.g, c.b);
            }
    // Horizons, rim axes, poles, and the discs' titles.
    for (int disc = 0; disc < 2; ++disc) {
        circle(img, l.cx(disc), l.cy(), radius + 0.5, ink);
        for (const AxisMark& m : rim_marks) {
            const int x = int(std::lround(l.cx(disc) + m.x * radius)), y = int(std::lround(l.cy() - m.y * radius));
            fill_rect(img, x - 1 - int(4 * m.x), y - 1 + int(4 * m.y), 3, 3, ink);
            const int tx = x + int(m.x * (pad - 2)) - (m.x < 0 ? text_width(m.label, scale) : m.x > 0 ? 0 : text_width(m.label, scale) / 2);
            const int ty = y - int(m.y * (pad - 2)) - (m.y > 0 ? text_height(scale) : m.y < 0 ? 0 : text_height(scale) / 2);
            draw_text(img, tx, ty, m.label, scale, ink);
        }
        const std::string pole = disc == 0 ? "+z" : "-z";
        fill_rect(img, l.cx(disc) - 3, l.cy(), 7, 1, ink);
        fill_rect(img, l.cx(disc), l.cy() - 3, 1, 7, ink);
        draw_text(img, l.cx(disc) - 4 - text_width(pole, scale), l.cy() + 4, pole, scale, ink);
        const std::string title = disc == 0 ? "leaving upward (way out z >= 0)" : "leaving downward (z < 0)";
        draw_text(img, l.cx(disc) - text_width(title, scale) / 2, l.cy() + radius + 36, title, scale, ink);
    }
    // The stored access directions at their ways out, labelled with the analysis's verdict.
    for (const StoredAccessVerdict& a : access) {
        const auto [x, y] = to_pixel(l, project_way_out(-a.direction));
        const Rgb c = a.agrees ? ring : mismatch;
        dot(img, x, y, 3, a.retrievable ? Rgb{0, 110, 0} : Rgb{150, 0, 0});
        circle(img, x, y, 6, c);
        circle(img, x, y, 7, c);
        const std::string label = access_label(a, map);
        const int tx = std::clamp(x + 9, 0, std::max(0, l.width - text_width(label, scale)));
        fill_rect(img, tx - 1, y - 9, text_width(label, scale) + 2, text_height(scale) + 2, background);
        draw_text(img, tx, y - 8, label, scale, c);
    }
    const std::string legend = "Lambert azimuthal equal-area, seen from above (x right, y up); green free, red blocked";
    draw_text(img, pad, l.height - pad - 24, legend, 1, ink);
    draw_text(img, pad, l.height - pad - 12, "each point: the way out -d (access direction d), coloured as the nearest map direction",
              1, ink);
    return img;
}

std::string render_map_svg(const AccessMap& map, const std::vector<StoredAccessVerdict>& access) {
    const std::vector<std::string> caption = map_caption(map, access);
    const Layout l = layout(caption.size());
    std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(l.width) + "\" height=\"" +
                    std::to_string(l.height) + "\" font-family=\"sans-serif\">\n";
    s += "<rect width=\"100%\" height=\"100%\" fill=\"#fafafc\"/>\n";
    for (std::size_t i = 0; i < caption.size(); ++i)
        s += "<text x=\"" + std::to_string(pad) + "\" y=\"" + std::to_string(pad / 2 + 14 + int(i) * 20) +
             "\" font-size=\"15\">" + xml(caption[i]) + "</text>\n";
    // One dot per direction, as large as its share of the disc (equal area: 2/N of it).
    const double r = radius * std::sqrt(2.0 / double(std::max<std::size_t>(1, map.directions.size()))) * 1.05;
    for (int disc = 0; disc < 2; ++disc) {
        s += "<circle cx=\"" + std::to_string(l.cx(disc)) + "\" cy=\"" + std::to_string(l.cy()) + "\" r=\"" +
             std::to_string(radius) + "\" fill=\"#ebebf0\" stroke=\"#14141e\"/>\n";
        const std::string title = disc == 0 ? "leaving upward (way out z &gt;= 0)" : "leaving downward (z &lt; 0)";
        s += "<text x=\"" + std::to_string(l.cx(disc)) + "\" y=\"" + std::to_string(l.cy() + radius + 50) +
             "\" font-size=\"15\" text-anchor=\"middle\">" + title + "</text>\n";
    }
    for (const MapDirection& d : map.directions) {
        const auto [x, y] = to_pixel(l, project_way_out(-d.direction));
        s += "<circle cx=\"" + std::to_string(x) + "\" cy=\"" + std::to_string(y) + "\" r=\"" + fixed(r, 2) + "\" fill=\"" +
             (d.retrievable ? "#78c878" : "#dc6e64") + "\"/>\n";
    }
    for (int disc = 0; disc < 2; ++disc) {
        for (const AxisMark& m : rim_marks)
            s += "<text x=\"" + fixed(l.cx(disc) + m.x * (radius + 14), 1) + "\" y=\"" +
                 fixed(l.cy() - m.y * (radius + 14) + 5, 1) + "\" font-size=\"14\" text-anchor=\"middle\">" + m.label +
                 "</text>\n";
        s += "<text x=\"" + std::to_string(l.cx(disc) - 22) + "\" y=\"" + std::to_string(l.cy() + 16) + "\" font-size=\"14\">" +
             (disc == 0 ? "+z" : "-z") + "</text>\n";
    }
    for (const StoredAccessVerdict& a : access) {
        const auto [x, y] = to_pixel(l, project_way_out(-a.direction));
        const char* c = a.agrees ? "#000000" : "#c800c8";
        s += "<circle cx=\"" + std::to_string(x) + "\" cy=\"" + std::to_string(y) + "\" r=\"7\" fill=\"none\" stroke=\"" + c +
             "\" stroke-width=\"2\"/>\n";
        s += "<text x=\"" + std::to_string(x + 10) + "\" y=\"" + std::to_string(y - 4) + "\" font-size=\"14\" fill=\"" + c +
             "\">" + xml(access_label(a, map)) + "</text>\n";
    }
    s += "<text x=\"" + std::to_string(pad) + "\" y=\"" + std::to_string(l.height - pad) +
         "\" font-size=\"12\">Lambert azimuthal equal-area, seen from above (x right, y up); green free, red blocked; "
         "each dot: the way out -d of access direction d</text>\n";
    s += "</svg>\n";
    return s;
}

}  // namespace visaccess
