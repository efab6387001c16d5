#include "visaccess/report/summary.hpp"

#include <cstdio>
#include <optional>
#include <string>

namespace visaccess {
namespace {

// The largest of a measure over a direction's trials, as the table shows it ("-" when none).
template <class Member>
std::string best_of(const DirectionResult& d, Member member, double scale, const char* format) {
    std::optional<double> best;
    for (const auto& t : d.gripper)
        if (const auto& v = t.*member; v && (!best || *v > *best)) best = *v;
    if (!best) return "-";
    char text[32];
    std::snprintf(text, sizeof text, format, scale * *best);
    return text;
}

}  // namespace

void print_summary(std::ostream& out, const AnalysisResult& r) {
    char line[320];
    const bool quality = r.settings.quality, clearance = r.settings.clearance;
    out << "scene " << r.scene << ", target " << r.target << ", oracle " << r.oracle;
    if (!r.renderer.empty()) out << " (" << r.renderer << ")";
    out << "\n";
    // The last column padded only where more follow.
    const int last = quality || clearance ? 10 : 0;
    std::snprintf(line, sizeof line, "  %-10s %8s  %-12s %9s %14s  %-*s", "direction", "priority", "retrievable",
                  "occluded", "samples tried", last, "accessible");
    out << line;
    if (quality) out << "  best overlap";
    if (clearance) out << "  max clearance";
    out << "\n";
    for (const auto& d : r.directions) {
        if (!d.evaluated) {
            std::snprintf(line, sizeof line, "  %-10s %8g  %-12s\n", d.name.c_str(), d.priority, "(not evaluated)");
            out << line;
            continue;
        }
        std::size_t free = 0;
        for (const auto& t : d.gripper) free += t.accessible;
        const std::string tried = std::to_string(d.gripper.size()) + " (" + std::to_string(free) + " free)";
        std::snprintf(line, sizeof line, "  %-10s %8g  %-12s %9llu %14s  %-*s", d.name.c_str(), d.priority,
                      d.retrievable ? "yes" : "no", static_cast<unsigned long long>(d.object_occluded_samples),
                      d.retrievable ? tried.c_str() : "-", last, d.accessible ? "yes" : "no");
        out << line;
        if (quality) std::snprintf(line, sizeof line, "  %12s", best_of(d, &GripperTrial::overlap, 100, "%.1f %%").c_str()), out << line;
        if (clearance) std::snprintf(line, sizeof line, "  %13s", best_of(d, &GripperTrial::clearance, 1000, "%.1f mm").c_str()), out << line;
        out << "\n";
    }
    if (r.choice) {
        const DirectionResult& d = r.directions[r.choice->direction];
        const GripperTrial& t = d.gripper[r.choice->trial];
        std::snprintf(line, sizeof line, "accessible along %s at sample %zu, contact point (%.4f, %.4f, %.4f) m",
                      d.name.c_str(), t.index, t.point.x(), t.point.y(), t.point.z());
        out << line;
        if (t.overlap)
            std::snprintf(line, sizeof line, ", overlap %.1f %% (stand-off %.1f mm)", 100 * *t.overlap, 1000 * t.stand_off.value_or(0)), out << line;
        if (t.clearance) std::snprintf(line, sizeof line, ", clearance %.1f mm", 1000 * *t.clearance), out << line;
        out << "\n";
    } else {
        out << "not accessible along any direction\n";
    }
    std::snprintf(line, sizeof line, "analysis %.2f ms (%zu environment passes %.2f ms, %zu queries %.2f ms), load %.2f ms\n",
                  r.timing.analysis_ms, r.timing.environment_passes, r.timing.environment_ms, r.timing.queries,
                  r.timing.query_ms, r.timing.load_ms);
    out << line;
}

}  // namespace visaccess
