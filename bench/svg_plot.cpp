#include "svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace visaccess::bench {
namespace {

constexpr double plot_width = 530, height = 440;  // the frame and its axes' margins; the legend is added on the right
constexpr double left = 78, top = 40, bottom = 70;
// Ten of each: the report's sweeps have ten series (GL full and fast, the ray caster, seven FCL columns).
const char* const colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                               "#8c564b", "#17becf", "#e377c2", "#7f7f7f", "#bcbd22"};
const char* const dashes[] = {"", "6,3", "2,3", "8,3,2,3", "", "6,3", "2,3", "8,3,2,3", "", "6,3"};
const char* const markers[] = {"circle", "square", "diamond", "triangle", "circle", "square", "diamond", "triangle", "square", "circle"};

std::string escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '&') out += "&amp;";
        else out += c;
    }
    return out;
}

// Tick labels: "0.025", "20", "10k", "1M".
std::string number(double v) {
    char buf[32];
    if (std::abs(v) >= 1e6) std::snprintf(buf, sizeof buf, "%gM", v / 1e6);
    else if (std::abs(v) >= 1e4) std::snprintf(buf, sizeof buf, "%gk", v / 1e3);
    else std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

// One axis: the data range widened to ticks, and the map from data to pixels.
struct Axis {
    bool log = false;
    double lo = 0, hi = 1;
    std::vector<double> ticks;

    // `whole`: the values are counts (threads, say): ticks on whole numbers only.
    Axis(bool log_scale, double min, double max, bool whole = false) : log(log_scale) {
        if (!(max > min)) {  // one value: a range around it
            min = log ? min / 2 : min - 1;
            max = log ? max * 2 : max + 1;
        }
        if (log) {
            lo = std::pow(10, std::floor(std::log10(min)));
            hi = std::pow(10, std::ceil(std::log10(max)));
            const bool few_decades = std::log10(hi / lo) <= 2;
            for (double d = lo; d <= hi * 1.0001; d *= 10)
                for (double m : {1.0, 2.0, 5.0})
                    if ((m == 1.0 || few_decades) && d * m <= hi * 1.0001) ticks.push_back(d * m);
        } else {
            const double raw = (max - min) / 5;
            const double mag = std::pow(10, std::floor(std::log10(raw)));
            double step = raw / mag <= 1 ? mag : raw / mag <= 2 ? 2 * mag : raw / mag <= 5 ? 5 * mag : 10 * mag;
            if (whole) step = std::max(1.0, std::round(step));
            lo = std::floor(min / step) * step;
            hi = std::ceil(max / step) * step;
            if (min >= 0 && lo < 0) lo = 0;
            for (double t = lo; t <= hi + step * 1e-6; t += step) ticks.push_back(std::abs(t) < step * 1e-9 ? 0 : t);
        }
    }
    double fraction(double v) const { return log ? std::log10(v / lo) / std::log10(hi / lo) : (v - lo) / (hi - lo); }
};

void marker(std::ostringstream& s, const char* kind, double x, double y, const char* colour) {
    if (std::string(kind) == "circle")
        s << "<circle cx='" << x << "' cy='" << y << "' r='3.5' fill='" << colour << "'/>\n";
    else if (std::string(kind) == "square")
        s << "<rect x='" << x - 3.5 << "' y='" << y - 3.5 << "' width='7' height='7' fill='" << colour << "'/>\n";
    else if (std::string(kind) == "diamond")
        s << "<polygon points='" << x << "," << y - 4.5 << " " << x + 4.5 << "," << y << " " << x << "," << y + 4.5 << " "
          << x - 4.5 << "," << y << "' fill='" << colour << "'/>\n";
    else
        s << "<polygon points='" << x << "," << y - 4.5 << " " << x + 4.5 << "," << y + 3.5 << " " << x - 4.5 << ","
          << y + 3.5 << "' fill='" << colour << "'/>\n";
}

}  // namespace

std::string render_svg(const Plot& plot) {
    double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min, y_min = x_min, y_max = -x_min;
    const auto shown = [&](double x, double y) {
        return std::isfinite(x) && std::isfinite(y) && (!plot.log_x || x > 0) && (!plot.log_y || y > 0);
    };
    for (const Series& s : plot.series)
        for (const auto& [x, y] : s.points)
            if (shown(x, y)) x_min = std::min(x_min, x), x_max = std::max(x_max, x), y_min = std::min(y_min, y), y_max = std::max(y_max, y);
    if (!std::isfinite(x_min)) x_min = y_min = 1, x_max = y_max = 10;  // nothing to show: an empty frame
    bool whole_x = true;
    std::size_t longest_name = 0;
    for (const Series& s : plot.series) {
        longest_name = std::max(longest_name, s.name.size());
        for (const auto& p : s.points) whole_x = whole_x && p.first == std::round(p.first);
    }
    const Axis ax(plot.log_x, x_min, x_max, whole_x), ay(plot.log_y, y_min, y_max);
    const double pw = plot_width - left, ph = height - top - bottom;
    // Room for the legend's names, and for the note under the plot (10 px type).
    const double width = std::max(plot_width + 60 + 7.2 * static_cast<double>(longest_name),
                                  left + 20 + 5.6 * static_cast<double>(plot.note.size()));
    const auto px = [&](double x) { return left + pw * ax.fraction(x); };
    const auto py = [&](double y) { return top + ph * (1 - ay.fraction(y)); };

    std::ostringstream s;
    s.precision(5);
    s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height << "' viewBox='0 0 " << width
      << " " << height << "' font-family='DejaVu Sans, Arial, sans-serif' font-size='12'>\n";
    s << "<rect width='100%' height='100%' fill='white'/>\n";
    s << "<text x='" << left + pw / 2 << "' y='22' text-anchor='middle' font-size='15' font-weight='bold'>"
      << escape(plot.title) << "</text>\n";
    for (double t : ax.ticks) {
        const double x = px(t);
        s << "<line x1='" << x << "' y1='" << top << "' x2='" << x << "' y2='" << top + ph << "' stroke='#e4e4e4'/>\n";
        s << "<text x='" << x << "' y='" << top + ph + 16 << "' text-anchor='middle'>" << number(t) << "</text>\n";
    }
    for (double t : ay.ticks) {
        const double y = py(t);
        s << "<line x1='" << left << "' y1='" << y << "' x2='" << left + pw << "' y2='" << y << "' stroke='#e4e4e4'/>\n";
        s << "<text x='" << left - 6 << "' y='" << y + 4 << "' text-anchor='end'>" << number(t) << "</text>\n";
    }
    s << "<rect x='" << left << "' y='" << top << "' width='" << pw << "' height='" << ph
      << "' fill='none' stroke='black'/>\n";
    s << "<text x='" << left + pw / 2 << "' y='" << top + ph + 36 << "' text-anchor='middle'>" << escape(plot.x_label)
      << (plot.log_x ? " (log scale)" : "") << "</text>\n";
    s << "<text transform='translate(18," << top + ph / 2 << ") rotate(-90)' text-anchor='middle'>" << escape(plot.y_label)
      << (plot.log_y ? " (log scale)" : "") << "</text>\n";
    if (!plot.note.empty())
        s << "<text x='" << left << "' y='" << height - 10 << "' font-size='10' fill='#555'>" << escape(plot.note) << "</text>\n";

    for (std::size_t k = 0; k < plot.series.size(); ++k) {
        const Series& series = plot.series[k];
        const char* colour = colours[k % std::size(colours)];
        std::string path;
        for (const auto& [x, y] : series.points)
            if (shown(x, y)) path += (path.empty() ? "M" : " L") + std::to_string(px(x)) + "," + std::to_string(py(y));
        if (!path.empty())
            s << "<path d='" << path << "' fill='none' stroke='" << colour << "' stroke-width='2' stroke-dasharray='"
              << dashes[k % std::size(dashes)] << "'/>\n";
        for (const auto& [x, y] : series.points)
            if (shown(x, y)) marker(s, markers[k % std::size(markers)], px(x), py(y), colour);
        const double ly = top + 14 + 20.0 * static_cast<double>(k), lx = left + pw + 14;
        s << "<line x1='" << lx << "' y1='" << ly << "' x2='" << lx + 26 << "' y2='" << ly << "' stroke='" << colour
          << "' stroke-width='2' stroke-dasharray='" << dashes[k % std::size(dashes)] << "'/>\n";
        marker(s, markers[k % std::size(markers)], lx + 13, ly, colour);
        s << "<text x='" << lx + 32 << "' y='" << ly + 4 << "'>" << escape(series.name) << "</text>\n";
    }
    // Marks over every line: a ring at the point, its label beside it (left of the point in the
    // plot's right part, so that it stays in the frame), moved down past labels already drawn.
    struct Placed {
        double x0, x1, y0, y1;
    };
    std::vector<Placed> placed;
    for (std::size_t k = 0; k < plot.series.size(); ++k) {
        const char* colour = colours[k % std::size(colours)];
        for (const PointMark& m : plot.series[k].marks) {
            if (!shown(m.x, m.y)) continue;
            const double x = px(m.x), y = py(m.y);
            const bool on_left = x > left + 0.6 * pw;
            const double w = 6.0 * static_cast<double>(m.label.size());
            const double x0 = on_left ? x - 11 - w : x + 11, x1 = x0 + w;
            double ly = y - 9;
            for (bool moved = true; moved;) {
                moved = false;
                for (const Placed& p : placed)
                    if (x0 < p.x1 && p.x0 < x1 && ly - 10 < p.y1 && p.y0 < ly + 2) ly = p.y1 + 10, moved = true;
            }
            placed.push_back({x0, x1, ly - 10, ly + 2});
            s << "<g class='mark'><circle cx='" << x << "' cy='" << y << "' r='8' fill='none' stroke='" << colour
              << "' stroke-width='1.5'/><text x='" << (on_left ? x - 11 : x + 11) << "' y='" << ly << "' font-size='10' fill='"
              << colour << "' text-anchor='" << (on_left ? "end" : "start") << "'>" << escape(m.label) << "</text></g>\n";
        }
    }
    s << "</svg>\n";
    return s.str();
}

}  // namespace visaccess::bench
