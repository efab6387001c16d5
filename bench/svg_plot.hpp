#pragma once
// Line plots drawn as SVG by the project (no plotting service): axes with units, ticks,
// a legend, and log scales where the data spans decades.
#include <string>
#include <utility>
#include <vector>

namespace visaccess::bench {

struct Series {
    std::string name;
    std::vector<std::pair<double, double>> points;  // (x, y), in x order
};

struct Plot {
    std::string title;
    std::string x_label, y_label;  // with their units: "resolution (cm)", "analysis time (ms)"
    bool log_x = false, log_y = false;
    std::vector<Series> series;
    std::string note;  // a line under the plot (what was measured, how often)
};

// A self-contained SVG document. Points that a log axis cannot show (<= 0) are left out.
std::string render_svg(const Plot& plot);

}  // namespace visaccess::bench
