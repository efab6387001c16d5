#pragma once
// Line plots drawn as SVG by the project (no plotting service): axes with units, ticks,
// a legend, log scales where the data spans decades, and marked points (a ring and a label:
// the FCL columns' misses where they happen).
#include <string>
#include <utility>
#include <vector>

namespace visaccess::bench {

// A point of a series drawn ringed, with a short label beside it ("2 missed").
struct PointMark {
    double x = 0, y = 0;
    std::string label;
};

struct Series {
    std::string name;
    std::vector<std::pair<double, double>> points;  // (x, y), in x order
    std::vector<PointMark> marks = {};              // drawn in the series' colour
};

struct Plot {
    std::string title;
    std::string x_label, y_label;  // with their units: "resolution (cm)", "analysis time (ms)"
    bool log_x = false, log_y = false;
    std::vector<Series> series;
    std::string note;  // a line under the plot (what was measured, how often)
};

// A self-contained SVG document. Points and marks that a log axis cannot show (<= 0) are left
// out; a mark's label is moved down until it clears the labels drawn before it.
std::string render_svg(const Plot& plot);

}  // namespace visaccess::bench
