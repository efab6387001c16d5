#include "visaccess/analysis/work_bound.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "visaccess/analysis/analysis.hpp"

namespace visaccess {
namespace {

// Pixel counts saturate: a file may ask for more than 2^64 of them, and is refused all the same.
std::uint64_t add(std::uint64_t a, std::uint64_t b) {
    return a > std::numeric_limits<std::uint64_t>::max() - b ? std::numeric_limits<std::uint64_t>::max() : a + b;
}
std::uint64_t times(std::uint64_t a, std::uint64_t b) {
    return b != 0 && a > std::numeric_limits<std::uint64_t>::max() / b ? std::numeric_limits<std::uint64_t>::max() : a * b;
}
std::uint64_t area(const PixelRect& r) { return static_cast<std::uint64_t>(r.area()); }

}  // namespace

// Queries of analysis/quality.hpp's bisect_to_step over `range`: halvings until the
// interval is one pixel.
std::uint64_t bisection_steps(double range, double resolution) {
    return static_cast<std::uint64_t>(std::max(0.0, std::ceil(std::log2(range / resolution))));
}

std::uint64_t queries_per_sample(const World& world) {
    const AnalysisSettings& s = world.settings;
    std::uint64_t n = 1;  // the final pose
    // A finger length back, then the stand-off's bisection.
    if (s.quality) n += 1 + bisection_steps(world.gripper.finger_length, s.resolution);
    // The growth's bisection, then max_clearance itself when every step was free.
    if (s.clearance) n += bisection_steps(max_clearance, s.resolution) + 1;
    return n;
}

WorkBound query_bound(const World& world) {
    const Object& target = world.target_object();
    WorkBound w;
    w.access = target.access.size();
    for (const AccessInstance& a : target.access) w.samples += a.samples.size();
    w.queries = w.access + w.samples * queries_per_sample(world);
    return w;
}

WorkBound analysis_work_bound(const World& world) {
    const Object& target = world.target_object();
    const std::uint64_t per_sample = queries_per_sample(world);
    WorkBound w = query_bound(world);

    // The gripper's box as access_view takes it: grown by max_clearance when clearance is measured.
    const AlignedBox target_box = target.local.bounds();
    const AlignedBox gripper_box =
        world.settings.clearance ? world.gripper.grown(max_clearance).bounds() : world.gripper.mesh.bounds();
    for (const AccessInstance& a : target.access) {
        const View view = access_view(world, a);
        std::uint64_t pixels = 2 * area(view.region()) + area(view.footprint(target_box, target.pose));
        // A stand-off moves the gripper along the view's axis: its footprint stays the same.
        for (const ContactSample& s : a.samples)
            pixels = add(pixels, times(per_sample, area(view.footprint(gripper_box, gripper_pose(s.point, a.direction, s.closing)))));
        w.pixels = add(w.pixels, pixels);
    }
    return w;
}

}  // namespace visaccess
