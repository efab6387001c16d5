#include "visaccess/world/contact_curve.hpp"

#include <algorithm>

namespace visaccess {

std::optional<std::vector<ContactSample>> sample_contact_curve(const std::vector<Vec3>& points,
                                                               const std::vector<Vec3>& closing, int samples) {
    std::vector<double> arc(points.size(), 0.0);  // arc length at each point
    for (std::size_t i = 1; i < points.size(); ++i) arc[i] = arc[i - 1] + (points[i] - points[i - 1]).norm();
    const double length = arc.back();
    std::vector<ContactSample> out;
    for (int k = 0; k < samples; ++k) {
        const double s = samples == 1 ? 0.5 * length : length * k / (samples - 1);
        // The segment holding arc length s (the last one for s == length).
        std::size_t seg = 0;
        while (seg + 2 < points.size() && arc[seg + 1] < s) ++seg;
        const std::size_t next = std::min(seg + 1, points.size() - 1);
        const double span = arc[next] - arc[seg];
        const double t = span > 0 ? std::clamp((s - arc[seg]) / span, 0.0, 1.0) : 0.0;
        ContactSample sample;
        sample.point = (1 - t) * points[seg] + t * points[next];
        const Vec3 c = closing.size() == 1 ? closing[0] : Vec3((1 - t) * closing[seg] + t * closing[next]);
        if (c.norm() < 1e-9) return std::nullopt;
        sample.closing = c.normalized();
        out.push_back(sample);
    }
    return out;
}

}  // namespace visaccess
