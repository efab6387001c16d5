#include "report_maps.hpp"

#include <cstdio>
#include <sstream>

#include "visaccess/analysis/access_map.hpp"
#include "visaccess/core/safe_write.hpp"
#include "visaccess/report/map_picture.hpp"

namespace visaccess::bench {

Json write_access_map(const std::filesystem::path& out, const World& world, Oracle& oracle, const std::string& stem,
                      std::size_t directions) {
    const AnalysisResult analysis = analyse(world, oracle);
    const AccessMap map = compute_access_map(world, oracle, fibonacci_directions(directions, false));
    const std::vector<StoredAccessVerdict> access = stored_access_verdicts(map, analysis);
    std::filesystem::create_directories(out / "maps");
    write_png(out / "maps" / (stem + ".png"), render_map_picture(map, access));
    write_file_atomically(out / "maps" / (stem + ".svg"), render_map_svg(map, access));
    std::size_t agree = 0;
    for (const StoredAccessVerdict& a : access) agree += a.agrees;
    return {{"scene", world.name},
            {"file", "maps/" + stem + ".png"},
            {"svg", "maps/" + stem + ".svg"},
            {"directions", map.directions.size()},
            {"free_fraction", map.free_fraction()},
            {"map_ms", map.timing.total_ms},
            {"analysis_ms", analysis.timing.analysis_ms},
            {"stored_access", access.size()},
            {"stored_access_agreeing", agree}};
}

std::string maps_markdown(const Json& report) {
    if (!report.contains("maps") || report["maps"].empty()) return "";
    std::ostringstream o;
    o << "## Accessibility maps\n\nThe target's retrievability over the sphere of ways out (`visaccess map`; Lambert "
         "azimuthal equal-area, green free, red blocked), the stored access directions ringed with the analysis's "
         "verdicts.\n\n| scene | directions | free | map ms | analysis ms | stored access as the map |\n|---|---:|---:|---:|---:|---|\n";
    for (const Json& m : report["maps"]) {
        char row[256];
        std::snprintf(row, sizeof row, "| %s | %zu | %.1f %% | %.1f | %.1f | %zu of %zu |\n",
                      m["scene"].get<std::string>().c_str(), m["directions"].get<std::size_t>(),
                      100 * m["free_fraction"].get<double>(), m["map_ms"].get<double>(), m["analysis_ms"].get<double>(),
                      m["stored_access_agreeing"].get<std::size_t>(), m["stored_access"].get<std::size_t>());
        o << row;
    }
    o << "\n";
    for (const Json& m : report["maps"])
        o << "![" << m["scene"].get<std::string>() << " map](" << m["file"].get<std::string>() << ")\n\n";
    return o.str();
}

}  // namespace visaccess::bench
