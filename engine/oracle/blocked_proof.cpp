// QueryProof::proved_blocked: samples proved occluded on the CPU (query_proof.hpp, "Blocked").
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>

#include "visaccess/core/timers.hpp"
#include "visaccess/oracle/centre_geometry.hpp"
#include "visaccess/oracle/morton_code.hpp"
#include "visaccess/oracle/query_proof.hpp"

namespace visaccess {
namespace {

Counter blocked_counter("blocked_proof.proven");        // queries shown to count more than 0
Counter not_blocked_counter("blocked_proof.not_proven");  // tried, left to the oracle

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr int lattice_edge = 16;            // lattice points per footprint edge, at most
constexpr double cover_margin = 1.0 / 16;   // pixels inside every edge
constexpr double depth_room = 1e-4;         // of the view's depth range
constexpr std::size_t centroid_body_faces = 64;  // bodies with more back faces try the lattice only
constexpr std::size_t blocks_from = 1024;        // bodies with more triangles: by blocks, no centroids
constexpr std::size_t block_triangles = 8;       // a block: triangles near one another

}  // namespace

// Up to lattice_edge pixels spread over [lo, hi): point k of m = min(n, lattice_edge) is
// lo + floor((2k + 1) n / 2m), every pixel where there are no more than m.
void QueryProof::LatticeAxis::spread(int lo, int hi) {
    pixels.clear();
    first = lo;
    const long long n = hi - lo, m = std::min<long long>(n, lattice_edge);
    for (long long k = 0; k < m; ++k) pixels.push_back(lo + static_cast<int>((2 * k + 1) * n / (2 * m)));
    first_at.assign(static_cast<std::size_t>(std::max<long long>(n, 0)) + 1, 0);
    for (std::size_t p = 0, k = 0; p < first_at.size(); ++p) {
        while (k < pixels.size() && pixels[k] < lo + static_cast<int>(p)) ++k;
        first_at[p] = static_cast<std::uint8_t>(k);
    }
}

std::pair<std::size_t, std::size_t> QueryProof::LatticeAxis::range(double lo, double hi) const {
    if (pixels.empty() || !(hi >= lo)) return {0, 0};
    // The pixels whose centres lie in [lo, hi] are ceil(lo - 1/2) .. floor(hi - 1/2): the
    // table at the first and one past the last, relative to `first` and clamped to it. Both
    // by truncation of values clamped to the table's reach, since std::ceil and std::floor
    // are calls of libm on x86-64 without SSE 4.1, and every back face of a scanned body asks.
    const long long last = static_cast<long long>(first_at.size()) - 1;
    const double from = first - 1.0, to = static_cast<double>(first + last);
    const auto table = [&](long long pixel) { return first_at[static_cast<std::size_t>(std::clamp(pixel - first, 0LL, last))]; };
    const double a = std::clamp(lo - 0.5, from, to), b = std::clamp(hi - 0.5, from, to);
    const auto ta = static_cast<long long>(a), tb = static_cast<long long>(b);  // towards 0
    const long long ceil_a = ta + (static_cast<double>(ta) < a ? 1 : 0), floor_b = tb - (static_cast<double>(tb) > b ? 1 : 0);
    const std::size_t k0 = table(ceil_a), k1 = table(floor_b + 1);
    return {k0, std::max(k0, k1)};
}

bool QueryProof::LatticeAxis::holds(int pixel) const {
    if (pixel < first || pixel - first >= static_cast<int>(first_at.size()) - 1) return false;
    const std::size_t k = first_at[static_cast<std::size_t>(pixel - first)];
    return k < pixels.size() && pixels[k] == pixel;
}

// A body's triangles in blocks of block_triangles near one another (by the Morton order
// of their centroids in its bounds), with each block's bounds in its frame: made once a body
// and kept by its fingerprint (a sealed mesh's is kept), the latest few.
std::shared_ptr<const QueryProof::BodyBlocks> QueryProof::blocks_of(const TriangleMesh& body) {
    static std::mutex mutex;
    static std::vector<std::shared_ptr<const BodyBlocks>> latest;  // the latest first
    constexpr std::size_t kept = 4;
    const std::uint64_t key = fingerprint(body);
    const std::lock_guard lock(mutex);
    const auto hit = std::find_if(latest.begin(), latest.end(), [&](const auto& b) { return b->fingerprint == key; });
    if (hit != latest.end()) {
        std::rotate(latest.begin(), hit, hit + 1);
        return latest.front();
    }
    auto blocks = std::make_shared<BodyBlocks>();
    blocks->fingerprint = key;
    const AlignedBox all = body.bounds();
    const Vec3 scale = morton_scale(all);
    std::vector<std::pair<std::uint64_t, std::uint32_t>> order;
    order.reserve(body.triangles.size());
    for (std::uint32_t k = 0; k < body.triangles.size(); ++k) {
        const auto& t = body.triangles[k];
        const Vec3 c = (body.vertices[t[0]] + body.vertices[t[1]] + body.vertices[t[2]]) / 3.0;
        order.emplace_back(morton_code(((c - all.min).array() * scale.array()).round().matrix()), k);
    }
    std::sort(order.begin(), order.end());
    for (std::size_t first = 0; first < order.size(); first += block_triangles) {
        AlignedBox b;
        for (std::size_t k = first; k < std::min(order.size(), first + block_triangles); ++k) {
            blocks->triangles.push_back(order[k].second);
            for (const std::uint32_t v : body.triangles[order[k].second]) b.extend(body.vertices[v]);
        }
        blocks->bounds.push_back(b);
    }
    latest.insert(latest.begin(), blocks);
    if (latest.size() > kept) latest.pop_back();
    return blocks;
}

std::uint64_t QueryProof::proved_blocked(const TriangleMesh& body, const Pose& pose) {
    const PixelRect footprint = footprint_ = view_->query_footprint(body.bounds(), pose);
    if (footprint.empty()) return 0;
    lattice_x_.spread(footprint.x0, footprint.x1);
    lattice_y_.spread(footprint.y0, footprint.y1);
    const std::size_t columns = lattice_x_.pixels.size();
    lattice_depth_.assign(columns * lattice_y_.pixels.size(), -inf);

    // The body's back faces over the lattice: at each point, the deepest that covers it.
    body_.clear();  // the back faces, while a few (blocked_by's centroids)
    std::size_t back_faces = 0;
    double deepest = -inf;
    const bool by_blocks = body.triangles.size() > blocks_from;
    project_body(body, pose);
    const auto try_triangle = [&](const std::array<std::uint32_t, 3>& tri) {
        const bool few = back_faces <= centroid_body_faces;  // so far: counted, and kept while a few
        // Counter-clockwise or edge-on (back_facing()'s own test, on the same numbers): no
        // back face, and no bounds to find.
        const Eigen::Vector3d &a = body_grid_[tri[0]], &b = body_grid_[tri[1]], &c = body_grid_[tri[2]];
        if (!((b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x()) < 0)) return;
        if (!few) {  // a scanned body's: not counted, nor kept
            const auto [x0, x1] = std::minmax({a.x(), b.x(), c.x()});
            const auto [i0, i1] = lattice_x_.range(x0, x1);
            if (i0 == i1) return;  // most back faces of a fine mesh fall between the lattice's columns
        }
        const GridTriangle t = body_triangle(tri);
        if (!t.g.back_facing()) return;
        if (few && ++back_faces <= centroid_body_faces) body_.push_back(t);
        const auto [i0, i1] = lattice_x_.range(t.x0, t.x1);
        if (i0 == i1) return;
        const auto [j0, j1] = lattice_y_.range(t.y0, t.y1);
        const centre::Edges edges(t.g);
        const centre::DepthPlane plane(t.g);
        for (std::size_t j = j0; j < j1; ++j)
            for (std::size_t i = i0; i < i1; ++i) {
                const double x = lattice_x_.pixels[i] + 0.5, y = lattice_y_.pixels[j] + 0.5;
                if (!edges.covers(x, y, cover_margin)) continue;
                double& d = lattice_depth_[j * columns + i];
                d = std::max(d, plane.bound(x, y, snap_room, true));
                deepest = std::max(deepest, d);
            }
    };
    if (!by_blocks) {
        for (const auto& tri : body.triangles) try_triangle(tri);
    } else {
        // A scanned body, a block at a time: a block whose bounds on the grid hold no point
        // of the lattice (most: the lattice has 16 columns and rows) holds no triangle that
        // does. The bounds of the block's box posed on the grid: its centre's image, plus
        // the images of its half edges along the body's axes (the grid is affine).
        const Eigen::Vector3d origin = view_->to_grid(pose * Vec3::Zero());
        Eigen::Matrix3d axes;
        for (int k = 0; k < 3; ++k) axes.col(k) = view_->to_grid(pose * Vec3::Unit(k)) - origin;
        back_faces = centroid_body_faces + 1;  // no centroids for a scanned body: its faces are not counted
        const std::shared_ptr<const BodyBlocks> blocks = blocks_of(body);
        constexpr double rounding = 1e-6;  // pixels, far more than the images' rounding
        for (std::size_t n = 0; n < blocks->bounds.size(); ++n) {
            const AlignedBox& box = blocks->bounds[n];
            const Eigen::Vector3d g = view_->to_grid(pose * box.centre()), half = 0.5 * (box.max - box.min);
            const double hx = axes.row(0).cwiseAbs().dot(half) + rounding, hy = axes.row(1).cwiseAbs().dot(half) + rounding;
            if (const auto [i0, i1] = lattice_x_.range(g.x() - hx, g.x() + hx); i0 == i1) continue;
            if (const auto [j0, j1] = lattice_y_.range(g.y() - hy, g.y() + hy); j0 == j1) continue;
            const std::size_t end = std::min(blocks->triangles.size(), (n + 1) * block_triangles);
            for (std::size_t k = n * block_triangles; k < end; ++k) try_triangle(body.triangles[blocks->triangles[k]]);
        }
    }
    if (deepest == -inf) {
        not_blocked_counter.add();
        return 0;
    }
    body_edges_.clear();  // blocked_by tries centroids against a few back faces only
    if (back_faces <= centroid_body_faces)
        for (const GridTriangle& b : body_) body_edges_.emplace_back(b.g);

    // The environment that may lie in front of the deepest sample: its chunks near the
    // footprint, nearest first (a cluttered view's nearest cells block), each triangle tried
    // until one proves a sample or the budget is spent.
    View near = *view_;
    near.narrow_region(footprint);
    near.narrow_depth(deepest);
    const double harmless = deepest - tolerance_;  // no nearer bound here: no sample
    std::uint64_t tried = 0, proved = 0;
    Part* parts[2] = {&part_of(env_, *env_, nullptr), joined_ ? &part_of(joined_, *env_, joined_) : nullptr};
    for (std::size_t p = 0; p < (joined_ ? 2u : 1u) && !proved && tried < max_blocking_triangles; ++p) {
        Part& part = *parts[p];
        refresh(part);
        const ChunkedEnvironment& ce = *part.chunks;
        ce.visit_nearest_first(near, tolerance_, [&](std::uint32_t k) {
            const EnvironmentChunk& chunk = ce.chunks[k];
            // A chunk an earlier proof on this view projected is read; any other is projected
            // a triangle at a time, not kept, up to the one that proves (mostly among the
            // first of the nearest chunk: a view of clutter has one query). Not at all: a
            // triangle seen edge-on (it covers no pixel centre; four of a cube's six faces
            // seen along an axis), and a cube's faces turned away from the view (which the
            // GL oracle culls).
            const GridTriangle* projected = part.projected[k] == generation_ ? part.triangles.data() + part.first[k] : nullptr;
            for (std::uint32_t n = 0; n < chunk.count / 3; ++n) {
                ++tried;
                GridTriangle one;
                if (!projected) {
                    // A cell's face is judged by its axis before its vertices are read (its
                    // edges lie along the other two axes: the sign of their cross product is
                    // its axis's), a mesh's triangle by its vertices.
                    const std::int8_t axis = ce.cube_axis[chunk.first / 3 + n];
                    const auto passed_over = [&](double facing) { return facing == 0 || (chunk.closed && facing > 0); };
                    if (axis && passed_over((axis > 0 ? 1.0 : -1.0) * view_->forward()[std::abs(axis) - 1])) continue;
                    const auto [a, b, c] = chunk_triangle(ce, chunk.first + 3 * n);
                    if (!axis && passed_over((b - a).cross(c - a).dot(view_->forward()))) continue;
                    one = on_grid(*view_, a, b, c);
                }
                const GridTriangle& t = projected ? projected[n] : one;
                if (t.zmin >= harmless || t.x1 < footprint.x0 || t.x0 > footprint.x1 || t.y1 < footprint.y0 ||
                    t.y0 > footprint.y1)
                    continue;
                if ((proved = blocked_by(t, chunk.closed))) return true;
            }
            return tried >= max_blocking_triangles;
        });
    }
    if (proved) {
        blocked_counter.add();
        return proved;
    }
    not_blocked_counter.add();
    return 0;
}

// The samples one environment triangle proves occluded: at the lattice points, and at the
// pixel centre nearest its centroid (where the footprint has it and the lattice does not).
std::uint64_t QueryProof::blocked_by(const GridTriangle& t, bool closed) const {
    if (closed && t.g.back_facing()) return 0;  // culled by the GL oracle: the front face proves it
    const centre::Edges edges(t.g);
    if (!edges.inside_exists) return 0;  // edge-on (a cube's side seen along it): it covers no centre
    const double room = tolerance_ + depth_room * view_->depth_range();
    const centre::DepthPlane plane(t.g);
    const auto proves = [&](int x, int y, double body_depth) {
        const double cx = x + 0.5, cy = y + 0.5;
        if (!edges.covers(cx, cy, cover_margin)) return false;
        // Where the triangle's fragment there may lie: every point between inside the clip
        // region (convex: both ends are enough), and deeper than none of the back face's room.
        const double nearest = plane.bound(cx, cy, snap_room, true);
        const double farthest = plane.bound(cx, cy, snap_room, false);
        if (!(body_depth - farthest > room)) return false;
        const Vec3 ray = view_->pixel_ray_origin(x, y);
        return inner_clip_.contains(ray + nearest * view_->forward()) && inner_clip_.contains(ray + farthest * view_->forward());
    };
    std::uint64_t proved = 0;
    const std::size_t columns = lattice_x_.pixels.size();
    const auto [i0, i1] = lattice_x_.range(t.x0, t.x1);
    const auto [j0, j1] = lattice_y_.range(t.y0, t.y1);
    for (std::size_t j = j0; j < j1; ++j)
        for (std::size_t i = i0; i < i1; ++i) {
            const double body_depth = lattice_depth_[j * columns + i];
            if (body_depth > -inf && proves(lattice_x_.pixels[i], lattice_y_.pixels[j], body_depth)) ++proved;
        }
    if (body_edges_.empty()) return proved;  // too many back faces to try centroids
    const int x = static_cast<int>(std::floor((t.g.x[0] + t.g.x[1] + t.g.x[2]) / 3));
    const int y = static_cast<int>(std::floor((t.g.y[0] + t.g.y[1] + t.g.y[2]) / 3));
    if (x < footprint_.x0 || x >= footprint_.x1 || y < footprint_.y0 || y >= footprint_.y1) return proved;
    if (!edges.covers(x + 0.5, y + 0.5, cover_margin)) return proved;  // before the body's faces are looked at
    if (lattice_x_.holds(x) && lattice_y_.holds(y))
        return proved;  // counted above
    double body_depth = -inf;
    for (std::size_t k = 0; k < body_.size(); ++k)
        if (body_edges_[k].covers(x + 0.5, y + 0.5, cover_margin))
            body_depth = std::max(body_depth, centre::depth_bound(body_[k].g, x + 0.5, y + 0.5, snap_room, true));
    return proved + (body_depth > -inf && proves(x, y, body_depth) ? 1 : 0);
}

}  // namespace visaccess
