#include "visaccess/oracle/cell_selection.hpp"

#include <algorithm>
#include <cmath>

namespace visaccess {
namespace {

// Does a box (centre, half extents) cover any pixel centre of the view's region? Pixel i's
// centre is at grid coordinate i + 0.5; one pixel of slack, as View::footprint keeps.
bool covers_region(const View& view, const Eigen::Vector3d& g, const Vec3& half) {
    const Vec3 u = view.right().cwiseAbs(), v = view.up().cwiseAbs();
    const double hu = u.dot(half) / view.resolution(), hv = v.dot(half) / view.resolution();
    const PixelRect& r = view.region();
    constexpr double slack = 1.0;
    return g.x() + hu >= r.x0 + 0.5 - slack && g.x() - hu <= r.x1 - 0.5 + slack &&  //
           g.y() + hv >= r.y0 + 0.5 - slack && g.y() - hv <= r.y1 - 0.5 + slack;
}
bool may_cover_region(const View& view, const Vec3& centre, const Vec3& half) {
    return covers_region(view, view.to_grid(centre), half);
}

// A box from its two corners.
AlignedBox box_of(const Vec3& lo, const Vec3& hi) {
    AlignedBox b;
    b.min = lo;
    b.max = hi;
    return b;
}

}  // namespace

bool reaches_clip(const Clip& clip, const AlignedBox& box) {
    const double s = Clip::slack;
    if ((box.max.array() < clip.workspace.min.array() - s).any() || (box.min.array() > clip.workspace.max.array() + s).any())
        return false;
    if (!clip.sphere_centre) return true;
    const Vec3 nearest = clip.sphere_centre->cwiseMax(box.min).cwiseMin(box.max);
    return (nearest - *clip.sphere_centre).norm() <= clip.sphere_radius + s;
}

bool inside_clip(const Clip& clip, const AlignedBox& box) {
    for (const Vec3& c : box.corners())
        if (!clip.contains(c)) return false;
    return true;
}

bool may_reach_view(const View& view, const Clip& clip, const AlignedBox& box) {
    if (box.empty()) return false;
    return may_cover_region(view, box.centre(), 0.5 * (box.max - box.min)) && reaches_clip(clip, box);
}

bool may_reach_region_before(const View& view, const AlignedBox& box, double cutoff) {
    return nearest_depth_reaching_region(view, box, cutoff).has_value();
}

std::optional<double> nearest_depth_reaching_region(const View& view, const AlignedBox& box, double cutoff) {
    if (box.empty()) return std::nullopt;
    const Vec3 half = 0.5 * (box.max - box.min);
    const Eigen::Vector3d g = view.to_grid(box.centre());
    // The box's nearest depth from its centre's, as its nearest corner's up to rounding,
    // which the cut-off's quarter pixel of slack dwarfs.
    const double nearest = g.z() - view.forward().cwiseAbs().dot(half);
    if (!covers_region(view, g, half) || nearest > cutoff) return std::nullopt;
    return nearest;
}

std::vector<std::uint32_t> cells_reaching(const CellSet& cells, const Clip& clip) {
    std::vector<std::uint32_t> out;
    for (std::size_t i = 0; i < cells.cells.size(); ++i) {
        const Cell& c = cells.cells[i];
        const Vec3 half = Vec3::Constant(0.5 * c.edge);
        if (reaches_clip(clip, box_of(c.centre - half, c.centre + half))) out.push_back(static_cast<std::uint32_t>(i));
    }
    return out;
}

CellSelector::CellSelector(const CellSet& cells) : cells_(&cells), fingerprint_(cells.fingerprint) {
    chunks_.reserve((cells.cells.size() + chunk_size - 1) / chunk_size);
    for (std::size_t begin = 0; begin < cells.cells.size(); begin += chunk_size) {
        AlignedBox b;
        for (std::size_t i = begin; i < std::min(begin + chunk_size, cells.cells.size()); ++i) {
            const Cell& c = cells.cells[i];
            b.extend(c.centre - Vec3::Constant(0.5 * c.edge));
            b.extend(c.centre + Vec3::Constant(0.5 * c.edge));
        }
        chunks_.push_back(b);
    }
}

CellSelection CellSelector::select(const View& view, const Clip& clip) const {
    CellSelection s;
    const auto& cells = cells_->cells;
    for (std::size_t k = 0; k < chunks_.size(); ++k) {
        const AlignedBox& chunk = chunks_[k];
        if (!may_cover_region(view, chunk.centre(), 0.5 * (chunk.max - chunk.min)) ||
            !reaches_clip(clip, chunk))
            continue;
        const bool chunk_inside = inside_clip(clip, chunk);
        const std::size_t end = std::min((k + 1) * chunk_size, cells.size());
        for (std::size_t i = k * chunk_size; i < end; ++i) {
            const Cell& c = cells[i];
            const Vec3 half = Vec3::Constant(0.5 * c.edge);
            if (!may_cover_region(view, c.centre, half)) continue;
            const AlignedBox cube = box_of(c.centre - half, c.centre + half);
            const auto index = static_cast<std::uint32_t>(i);
            if (chunk_inside || inside_clip(clip, cube)) s.inside_clip.push_back(index);
            else if (reaches_clip(clip, cube)) s.straddling.push_back(index);
        }
    }
    return s;
}

}  // namespace visaccess
