#include "bench_scenes.hpp"

#include <stdexcept>

#include "visaccess/analysis/analysis.hpp"

namespace visaccess::bench {

std::vector<Vec3> clutter_points(std::size_t n, const Vec3& lo, const Vec3& hi, std::uint64_t seed) {
    SplitMix64 rng{seed};
    std::vector<Vec3> pts;
    pts.reserve(n);
    while (pts.size() < n) {
        const Vec3 size(rng.uniform(0.01, 0.06), rng.uniform(0.01, 0.06), rng.uniform(0.01, 0.08));
        const Vec3 c(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()), rng.uniform(lo.z(), hi.z()));
        for (int k = 0; k < 400 && pts.size() < n; ++k) {
            Vec3 p(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5));
            p[static_cast<int>(rng.next() % 3)] = rng.next() % 2 ? 0.5 : -0.5;  // onto a face
            pts.push_back((c + p.cwiseProduct(size)).cwiseMax(lo).cwiseMin(hi));
        }
    }
    return pts;
}

OctreeSettings octree_levels(double resolution) {
    OctreeSettings s;
    s.resolution = resolution;
    s.levels = {{0.10, resolution}, {0.25, 2 * resolution}, {std::nullopt, 4 * resolution}};
    return s;
}

World with_points(const World& base, const std::vector<Vec3>& points, const OctreeSettings& settings) {
    World w = base;
    w.octree = settings;
    w.cells = build_octree_cells(points, settings, w.target_object().centre, w.workspace);
    seal_meshes(w);  // a copied world's meshes start unsealed
    return w;
}

namespace {

bool overlaps(const PixelRect& a, const PixelRect& b) {
    return !a.empty() && !b.empty() && a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

bool boxes_overlap(const AlignedBox& a, const AlignedBox& b) {
    return (a.min.array() <= b.max.array()).all() && (b.min.array() <= a.max.array()).all();
}

}  // namespace

World with_boxes(const World& base, std::size_t count, Placement placement, std::uint64_t seed) {
    World w = base;
    std::vector<View> views;
    for (const AccessInstance& a : w.target_object().access) views.push_back(access_view(w, a));
    AlignedBox keep_clear = w.target_object().world.bounds();  // a box inside the target would be nonsense
    keep_clear.min.array() -= 0.01;
    keep_clear.max.array() += 0.01;
    const AlignedBox& ws = w.workspace;
    SplitMix64 rng{seed};
    std::size_t placed = 0;
    for (std::size_t tries = 0; placed < count; ++tries) {
        if (tries > 1000 * (count + 10)) throw std::runtime_error("the workspace has no room for the boxes asked for");
        const Vec3 size(rng.uniform(0.01, 0.04), rng.uniform(0.01, 0.04), rng.uniform(0.01, 0.04));
        const Vec3 c(rng.uniform(ws.min.x(), ws.max.x()), rng.uniform(ws.min.y(), ws.max.y()),
                     rng.uniform(ws.min.z(), ws.max.z()));
        const AlignedBox box{c - 0.5 * size, c + 0.5 * size};
        if (boxes_overlap(box, keep_clear)) continue;
        bool seen = false;
        for (const View& v : views) seen = seen || overlaps(v.footprint(box), v.region());
        if (seen != (placement == Placement::in_sweeps)) continue;
        w.obstacles.push_back(make_box(size, c));
        ++placed;
    }
    seal_meshes(w);  // a copied world's meshes start unsealed
    return w;
}

}  // namespace visaccess::bench
