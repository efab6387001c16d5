#include "report/summary.hpp"

#include <cstdio>
#include <string>

namespace visaccess {

void print_summary(std::ostream& out, const AnalysisResult& r) {
    char line[256];
    out << "scene " << r.scene << ", target " << r.target << ", oracle " << r.oracle;
    if (!r.renderer.empty()) out << " (" << r.renderer << ")";
    out << "\n";
    std::snprintf(line, sizeof line, "  %-10s %8s  %-12s %9s %14s  %s\n", "direction", "priority", "retrievable",
                  "occluded", "samples tried", "accessible");
    out << line;
    for (const auto& d : r.directions) {
        if (!d.evaluated) {
            std::snprintf(line, sizeof line, "  %-10s %8g  %-12s\n", d.name.c_str(), d.priority, "(not evaluated)");
        } else {
            std::size_t free = 0;
            for (const auto& t : d.gripper) free += t.accessible;
            const std::string tried = std::to_string(d.gripper.size()) + " (" + std::to_string(free) + " free)";
            std::snprintf(line, sizeof line, "  %-10s %8g  %-12s %9llu %14s  %s\n", d.name.c_str(), d.priority,
                          d.retrievable ? "yes" : "no", static_cast<unsigned long long>(d.object_occluded_samples),
                          d.retrievable ? tried.c_str() : "-", d.accessible ? "yes" : "no");
        }
        out << line;
    }
    if (r.choice) {
        const DirectionResult& d = r.directions[r.choice->direction];
        const GripperTrial& t = d.gripper[r.choice->trial];
        std::snprintf(line, sizeof line, "accessible along %s at sample %zu, contact point (%.4f, %.4f, %.4f) m\n",
                      d.name.c_str(), t.index, t.point.x(), t.point.y(), t.point.z());
        out << line;
    } else {
        out << "not accessible along any direction\n";
    }
    std::snprintf(line, sizeof line, "analysis %.2f ms (%zu environment passes %.2f ms, %zu queries %.2f ms), load %.2f ms\n",
                  r.timing.analysis_ms, r.timing.environment_passes, r.timing.environment_ms, r.timing.queries,
                  r.timing.query_ms, r.timing.load_ms);
    out << line;
}

}  // namespace visaccess
