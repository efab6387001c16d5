// QueryProof::proved_blocked: samples proved occluded on the CPU (query_proof.hpp, "Blocked").
#include <algorithm>
#include <cmath>
#include <limits>

#include "visaccess/core/timers.hpp"
#include "visaccess/oracle/query_proof.hpp"

namespace visaccess {
namespace {

Counter blocked_counter("blocked_proof.proven");        // queries shown to count more than 0
Counter not_blocked_counter("blocked_proof.not_proven");  // tried, left to the oracle

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr int lattice_edge = 16;            // lattice points per footprint edge, at most
constexpr double cover_margin = 1.0 / 16;   // pixels inside every edge
constexpr double snap_room = 1.0 / 64;      // pixels a vertex may move
constexpr double depth_room = 1e-4;         // of the view's depth range
constexpr std::size_t centroid_body_faces = 64;  // bodies with more back faces try the lattice only

// Whether the triangle covers (x, y) with `margin` pixels to spare from each edge.
bool covers(const conservative::GridTriangle& t, double x, double y, double margin) {
    const double area2 = (t.x[1] - t.x[0]) * (t.y[2] - t.y[0]) - (t.y[1] - t.y[0]) * (t.x[2] - t.x[0]);
    if (!(std::abs(area2) > 0)) return false;
    const double side = area2 > 0 ? 1.0 : -1.0;  // the interior lies left of each edge when counter-clockwise
    for (int k = 0; k < 3; ++k) {
        const int l = (k + 1) % 3;
        const double ex = t.x[l] - t.x[k], ey = t.y[l] - t.y[k];
        const double inside = side * (ex * (y - t.y[k]) - ey * (x - t.x[k]));
        if (!(inside >= margin * std::sqrt(ex * ex + ey * ey))) return false;
    }
    return true;
}

// The triangle's plane depth at (x, y), and how far it may move when the rasterizer snaps
// the vertices (its change over snap_room pixels). For a triangle that covers (x, y).
struct PlaneDepth {
    double depth, room;
};
PlaneDepth plane_depth(const conservative::GridTriangle& t, double x, double y) {
    const double e1x = t.x[1] - t.x[0], e1y = t.y[1] - t.y[0], e2x = t.x[2] - t.x[0], e2y = t.y[2] - t.y[0];
    const double det = e1x * e2y - e1y * e2x;
    const double dz1 = t.z[1] - t.z[0], dz2 = t.z[2] - t.z[0];
    const double gx = (dz1 * e2y - dz2 * e1y) / det, gy = (e1x * dz2 - e2x * dz1) / det;
    return {t.z[0] + gx * (x - t.x[0]) + gy * (y - t.y[0]), (std::abs(gx) + std::abs(gy)) * snap_room};
}

// Up to lattice_edge pixels spread over [lo, hi), each pixel where there are fewer.
void spread(int lo, int hi, std::vector<int>& out) {
    out.clear();
    const int n = hi - lo;
    if (n <= lattice_edge) {
        for (int v = lo; v < hi; ++v) out.push_back(v);
        return;
    }
    for (int k = 0; k < lattice_edge; ++k) out.push_back(lo + static_cast<int>((2LL * k + 1) * n / (2 * lattice_edge)));
}

// The lattice points whose centres lie in [lo, hi].
std::pair<std::size_t, std::size_t> lattice_range(const std::vector<int>& points, double lo, double hi) {
    const auto first = std::lower_bound(points.begin(), points.end(), lo, [](int p, double v) { return p + 0.5 < v; });
    const auto last = std::upper_bound(first, points.end(), hi, [](double v, int p) { return v < p + 0.5; });
    return {static_cast<std::size_t>(first - points.begin()), static_cast<std::size_t>(last - points.begin())};
}

}  // namespace

std::uint64_t QueryProof::proved_blocked(const TriangleMesh& body, const Pose& pose) {
    const PixelRect footprint = footprint_ = view_->query_footprint(body.bounds(), pose);
    if (footprint.empty()) return 0;
    spread(footprint.x0, footprint.x1, lattice_x_);
    spread(footprint.y0, footprint.y1, lattice_y_);
    const std::size_t columns = lattice_x_.size();
    lattice_depth_.assign(columns * lattice_y_.size(), -inf);

    // The body's back faces over the lattice: at each point, the deepest that covers it.
    body_.clear();
    double deepest = -inf;
    for (const auto& tri : body.triangles) {
        GridTriangle t;
        t.g = conservative::to_grid(*view_, pose * body.vertices[tri[0]], pose * body.vertices[tri[1]],
                                    pose * body.vertices[tri[2]]);
        if (!t.g.back_facing()) continue;
        t.x0 = std::min({t.g.x[0], t.g.x[1], t.g.x[2]}), t.x1 = std::max({t.g.x[0], t.g.x[1], t.g.x[2]});
        t.y0 = std::min({t.g.y[0], t.g.y[1], t.g.y[2]}), t.y1 = std::max({t.g.y[0], t.g.y[1], t.g.y[2]});
        t.zmin = 0;  // unused for the body
        body_.push_back(t);
        const auto [i0, i1] = lattice_range(lattice_x_, t.x0, t.x1);
        const auto [j0, j1] = lattice_range(lattice_y_, t.y0, t.y1);
        for (std::size_t j = j0; j < j1; ++j)
            for (std::size_t i = i0; i < i1; ++i) {
                const double x = lattice_x_[i] + 0.5, y = lattice_y_[j] + 0.5;
                if (!covers(t.g, x, y, cover_margin)) continue;
                const PlaneDepth p = plane_depth(t.g, x, y);
                double& d = lattice_depth_[j * columns + i];
                d = std::max(d, p.depth - p.room);
                deepest = std::max(deepest, d);
            }
    }
    if (deepest == -inf) {
        not_blocked_counter.add();
        return 0;
    }

    // The environment that may lie in front of the deepest sample: its chunks near the
    // footprint (nearest first), each triangle tried until one proves a sample.
    View near = *view_;
    near.narrow_region(footprint);
    near.narrow_depth(deepest);
    Part* parts[2] = {&part_of(env_, *env_, nullptr), joined_ ? &part_of(joined_, *env_, joined_) : nullptr};
    struct Candidate {
        double depth;  // the chunk's nearest corner
        std::size_t part;
        std::uint32_t chunk;
    };
    std::vector<Candidate> candidates;
    for (std::size_t p = 0; p < (joined_ ? 2u : 1u); ++p) {
        refresh(*parts[p]);
        near_footprint(*parts[p], near, near_chunks_[p], false);
        for (const std::uint32_t k : near_chunks_[p]) {
            const AlignedBox& b = parts[p]->chunks->chunks[k].bounds;
            const Vec3 half = 0.5 * (b.max - b.min);
            const double nearest = view_->to_grid(b.centre()).z() - view_->forward().cwiseAbs().dot(half);
            candidates.push_back({nearest, p, k});
        }
    }
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
        return a.depth < b.depth || (a.depth == b.depth && (a.part < b.part || (a.part == b.part && a.chunk < b.chunk)));
    });
    const double harmless = deepest - tolerance_;  // no nearer bound here: no sample
    std::uint64_t tried = 0;
    for (const Candidate& c : candidates) {
        const EnvironmentChunk& chunk = parts[c.part]->chunks->chunks[c.chunk];
        if (tried >= max_blocking_triangles) break;
        const GridTriangle* t = project(*parts[c.part], c.chunk);
        for (std::uint32_t n = 0; n < chunk.count / 3; ++n, ++t) {
            ++tried;
            if (t->zmin >= harmless || t->x1 < footprint.x0 || t->x0 > footprint.x1 || t->y1 < footprint.y0 ||
                t->y0 > footprint.y1)
                continue;
            if (const std::uint64_t proved = blocked_by(*t, chunk.closed)) {
                blocked_counter.add();
                return proved;
            }
        }
    }
    not_blocked_counter.add();
    return 0;
}

// The samples one environment triangle proves occluded: at the lattice points, and at the
// pixel centre nearest its centroid (where the footprint has it and the lattice does not).
std::uint64_t QueryProof::blocked_by(const GridTriangle& t, bool closed) const {
    if (closed && t.g.back_facing()) return 0;  // culled by the GL oracle: the front face proves it
    const double room = tolerance_ + depth_room * view_->depth_range();
    const auto proves = [&](int x, int y, double body_depth) {
        const double cx = x + 0.5, cy = y + 0.5;
        if (!covers(t.g, cx, cy, cover_margin)) return false;
        const PlaneDepth p = plane_depth(t.g, cx, cy);
        if (!(body_depth - (p.depth + p.room) > room)) return false;
        return inner_clip_.contains(view_->pixel_ray_origin(x, y) + p.depth * view_->forward());
    };
    std::uint64_t proved = 0;
    const std::size_t columns = lattice_x_.size();
    const auto [i0, i1] = lattice_range(lattice_x_, t.x0, t.x1);
    const auto [j0, j1] = lattice_range(lattice_y_, t.y0, t.y1);
    for (std::size_t j = j0; j < j1; ++j)
        for (std::size_t i = i0; i < i1; ++i) {
            const double body_depth = lattice_depth_[j * columns + i];
            if (body_depth > -inf && proves(lattice_x_[i], lattice_y_[j], body_depth)) ++proved;
        }
    if (body_.size() > centroid_body_faces) return proved;
    const int x = static_cast<int>(std::floor((t.g.x[0] + t.g.x[1] + t.g.x[2]) / 3));
    const int y = static_cast<int>(std::floor((t.g.y[0] + t.g.y[1] + t.g.y[2]) / 3));
    if (x < footprint_.x0 || x >= footprint_.x1 || y < footprint_.y0 || y >= footprint_.y1) return proved;
    if (std::binary_search(lattice_x_.begin(), lattice_x_.end(), x) && std::binary_search(lattice_y_.begin(), lattice_y_.end(), y))
        return proved;  // counted above
    double body_depth = -inf;
    for (const GridTriangle& b : body_)
        if (covers(b.g, x + 0.5, y + 0.5, cover_margin)) {
            const PlaneDepth p = plane_depth(b.g, x + 0.5, y + 0.5);
            body_depth = std::max(body_depth, p.depth - p.room);
        }
    return proved + (body_depth > -inf && proves(x, y, body_depth) ? 1 : 0);
}

}  // namespace visaccess
