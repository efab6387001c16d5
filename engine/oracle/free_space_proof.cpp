#include "visaccess/oracle/query_proof.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include "visaccess/core/timers.hpp"
#include "visaccess/oracle/centre_geometry.hpp"

namespace visaccess {
namespace {

Counter proven_counter("free_space.proven");          // queries shown to count 0
Counter unproven_counter("free_space.not_proven");    // tried, left to the oracle
Counter dense_counter("free_space.too_dense");        // not tried: too many triangles near
Counter squares_counter("free_space.squares");        // squares bounded, over every proof
Counter costly_counter("free_space.too_costly");      // given up after max_squares

constexpr double inf = std::numeric_limits<double>::infinity();

// The square (i, j) of `size` pixels as the unit pixel (i, j) of the conservative rule.
conservative::GridTriangle scaled(const conservative::GridTriangle& t, double inverse_size) {
    conservative::GridTriangle s = t;
    for (int k = 0; k < 3; ++k) s.x[k] *= inverse_size, s.y[k] *= inverse_size;  // a power of 2: exact
    return s;
}

PixelRect grown(const PixelRect& r, int by) { return {r.x0 - by, r.y0 - by, r.x1 + by, r.y1 + by}; }

// Whether the triangle is counter-clockwise on the grid (it faces the view) with room for
// each vertex to move by `snap` pixels on either axis, as a rasterizer snaps it: moving
// the vertices by at most d (Euclidean) changes twice the area by at most d times the
// perimeter plus 3 d^2.
bool surely_front_facing(const conservative::GridTriangle& t, double snap) {
    const double d = std::sqrt(2.0) * snap;
    const double area2 = (t.x[1] - t.x[0]) * (t.y[2] - t.y[0]) - (t.y[1] - t.y[0]) * (t.x[2] - t.x[0]);
    if (!(area2 > 0)) return false;
    double perimeter = 0;
    for (int k = 0; k < 3; ++k) {
        const double ex = t.x[(k + 1) % 3] - t.x[k], ey = t.y[(k + 1) % 3] - t.y[k];
        perimeter += std::sqrt(ex * ex + ey * ey);  // not std::hypot: a library call, for every triangle of a scan
    }
    return area2 > d * perimeter + 3 * d * d;
}

}  // namespace

bool QueryProof::proves_free(const TriangleMesh& body, const Pose& pose) {
    const PixelRect footprint = footprint_ = view_->query_footprint(body.bounds(), pose);
    if (footprint.empty()) return true;  // no pixel to count

    // The body's triangles but those that surely face the view: both oracles count back
    // faces only (a scanned target's front half is 8k of its 16k triangles).
    body_.clear();
    double deepest = -inf;
    project_body(body, pose);
    for (const auto& tri : body.triangles) {
        const GridTriangle t = body_triangle(tri);
        if (surely_front_facing(t.g, snap_room)) continue;
        body_.push_back(t);
        deepest = std::max({deepest, t.g.z[0], t.g.z[1], t.g.z[2]});
    }

    // The environment near the footprint: chunks wholly beyond the cut-off of a view as
    // deep as the body (and the room lost) lie deeper than any back face less the tolerance.
    View near = *view_;
    const PixelRect around = grown(footprint, 1);
    near.narrow_region(around);
    near.narrow_depth(deepest + room_lost_);
    // The environment's triangles counted by their chunks (clutter: no projection when too
    // many), the joined target's on the grid (its chunks' bounds reach more than lies there).
    Part* parts[2] = {&part_of(env_, *env_, nullptr), joined_ ? &part_of(joined_, *env_, joined_) : nullptr};
    const std::size_t used = joined_ ? 2 : 1;
    for (std::size_t p = 0; p < used; ++p) {
        refresh(*parts[p]);
        const std::uint64_t triangles = near_footprint(*parts[p], near, near_chunks_[p]);
        if (triangles > (p == 0 ? max_environment_triangles : max_projected_triangles)) {
            dense_counter.add();
            return false;
        }
    }
    for (std::size_t p = 0; p < used; ++p)  // every projection made before any triangle is pointed to
        for (const std::uint32_t k : near_chunks_[p]) project(*parts[p], k);
    near_.clear();
    for (std::size_t p = 0; p < used; ++p)
        for (const std::uint32_t k : near_chunks_[p]) {
            const GridTriangle* t = project(*parts[p], k);
            for (std::uint32_t n = 0; n < parts[p]->chunks->chunks[k].count / 3; ++n, ++t)
                if (t->x1 >= around.x0 && t->x0 <= around.x1 && t->y1 >= around.y0 && t->y0 <= around.y1)
                    near_.push_back(t);
        }
    if (near_.size() > max_environment_triangles + max_target_triangles) {
        dense_counter.add();
        return false;
    }

    // Squares from one as large as the footprint, aligned to their size (at most 2 x 2 of
    // them cover it), halved where they do not show the room.
    const int top = static_cast<int>(std::bit_ceil(static_cast<unsigned>(std::max(footprint.width(), footprint.height()))));
    const std::size_t levels = 2 + static_cast<std::size_t>(std::countr_zero(static_cast<unsigned>(top)));
    body_at_.resize(std::max(body_at_.size(), levels));
    env_at_.resize(std::max(env_at_.size(), levels));
    body_at_[0].clear();
    for (const GridTriangle& t : body_) body_at_[0].push_back(&t);
    env_at_[0] = near_;
    squares_left_ = max_squares;
    const auto square = [top](int v) { return v >= 0 ? v / top : -((-v + top - 1) / top); };
    for (int j = square(footprint.y0); j * top < footprint.y1; ++j)
        for (int i = square(footprint.x0); i * top < footprint.x1; ++i)
            if (!free_over(i, j, top, 0)) {
                unproven_counter.add();
                return false;
            }
    proven_counter.add();
    return true;
}

// The least depth at which rays through square (i, j) of `size` pixels enter the clip region
// (grown); +inf where none does.
double QueryProof::clip_entry(int i, int j, int size) const {
    const double inverse = 1.0 / size;
    double box = inf;  // the box's faces over the square: the nearest is a front face's
    for (const conservative::GridTriangle& t : clip_box_) {
        const conservative::GridTriangle g = scaled(t, inverse);
        if (conservative::overlaps_pixel(g, i, j)) box = std::min(box, conservative::depth_bound(g, i, j, true));
    }
    if (!clip_.sphere_centre) return box;
    // The ray through the square's point nearest the centre enters the sphere first.
    const double dx = std::clamp(sphere_centre_.x(), double(i) * size, double(i + 1) * size) - sphere_centre_.x();
    const double dy = std::clamp(sphere_centre_.y(), double(j) * size, double(j + 1) * size) - sphere_centre_.y();
    const double off_axis = std::hypot(dx, dy) * view_->resolution(), r = clip_.sphere_radius;
    if (off_axis >= r) return inf;
    return std::max(box, sphere_centre_.z() - std::sqrt(r * r - off_axis * off_axis));
}

// Whether pixel (i, j), whose square the bounds did not show free, holds no occluded sample
// at its centre, given the triangles of level `depth` that reach its square: the plain rule
// samples only there. A triangle counts where the centre lies within centre_margin of it (a
// rasterizer snaps vertices by 1/256 pixel, float grid coordinates err by 1e-3 pixel at the
// largest grid), with its depth bound over that reach and the snapping; a sliver of a
// surface seen edge-on beside the centre then takes no room from it (a box sliding along
// its table, seen along the table).
bool QueryProof::free_at_centre(int i, int j, std::size_t depth) const {
    const double x = i + 0.5, y = j + 0.5, reach = centre_margin + snap_room;
    double far = -inf;
    for (const GridTriangle* t : body_at_[depth])
        if (centre::outside(t->g, x, y) <= centre_margin) far = std::max(far, centre::depth_bound(t->g, x, y, reach, false));
    if (far == -inf) return true;
    const double harmless = far - tolerance_ + room_lost_;
    double nearest = inf;
    for (const GridTriangle* t : env_at_[depth])
        if (t->zmin < harmless && centre::outside(t->g, x, y) <= centre_margin)
            nearest = std::min(nearest, centre::depth_bound(t->g, x, y, reach, true));
    if (nearest < harmless) nearest = std::max(nearest, clip_entry(i, j, 1));
    return nearest >= harmless;
}

// Whether every pair of a body triangle and an environment triangle of level `depth` leaves
// the room at each pixel centre of square (i, j) of `size` pixels in the footprint, on their
// planes (centre::most_depth_excess, each triangle grown and its plane moved by
// plane_margin): where the bounds over the square are too loose, as along a contact line
// seen obliquely, or a box's side seen at a grazing angle beside it.
bool QueryProof::planes_leave_room(int i, int j, int size, std::size_t depth) const {
    const std::vector<const GridTriangle*>& body = body_at_[depth];
    const std::vector<const GridTriangle*>& env = env_at_[depth];
    if (body.size() * env.size() > max_plane_pairs) return false;
    // The pixel centres of the square that lie in the footprint.
    const double x0 = std::max(i * size, footprint_.x0) + 0.5, x1 = std::min((i + 1) * size, footprint_.x1) - 0.5;
    const double y0 = std::max(j * size, footprint_.y0) + 0.5, y1 = std::min((j + 1) * size, footprint_.y1) - 0.5;
    const double room = tolerance_ - room_lost_, reach = 2 * plane_margin;
    for (const GridTriangle* b : body) {
        const double b_far = std::max({b->g.z[0], b->g.z[1], b->g.z[2]});
        for (const GridTriangle* e : env) {
            if (e->zmin >= b_far - room || e->x1 < b->x0 - reach || e->x0 > b->x1 + reach || e->y1 < b->y0 - reach ||
                e->y0 > b->y1 + reach)
                continue;  // never deeper than the body by the room, or not where it is
            if (centre::most_depth_excess(b->g, e->g, x0, y0, x1, y1, plane_margin, plane_margin) > room) return false;
        }
    }
    return true;
}

// Whether square (i, j) of `size` pixels holds no occluded sample, given the triangles of
// level `depth` that may reach it (its parent's).
bool QueryProof::free_over(int i, int j, int size, std::size_t depth) {
    // Only pixels of the footprint are counted (the oracles look nowhere else).
    if (intersection({i * size, j * size, (i + 1) * size, (j + 1) * size}, footprint_).empty()) return true;
    squares_counter.add();
    if (squares_left_-- == 0) {  // costlier than the query it would save: the oracle decides
        costly_counter.add();
        return false;
    }
    const double inverse = 1.0 / size;
    std::vector<const GridTriangle*>& body = body_at_[depth + 1];
    body.clear();
    double far = -inf;
    for (const GridTriangle* t : body_at_[depth]) {
        const conservative::GridTriangle g = scaled(t->g, inverse);
        if (!conservative::overlaps_pixel(g, i, j)) continue;
        body.push_back(t);
        far = std::max(far, conservative::depth_bound(g, i, j, false));
    }
    if (body.empty()) return true;
    // An environment triangle no nearer than this cannot take the room here, nor in any
    // part of the square, whose bodies' far bounds are no farther.
    const double harmless = far - tolerance_ + room_lost_;
    const double x0 = double(i) * size - 1, x1 = double(i + 1) * size + 1, y0 = double(j) * size - 1,
                 y1 = double(j + 1) * size + 1;
    std::vector<const GridTriangle*>& env = env_at_[depth + 1];
    env.clear();
    double nearest = inf;
    for (const GridTriangle* t : env_at_[depth]) {
        if (t->zmin >= harmless || t->x1 < x0 || t->x0 > x1 || t->y1 < y0 || t->y0 > y1) continue;
        const conservative::GridTriangle g = scaled(t->g, inverse);
        if (!conservative::overlaps_pixel(g, i, j)) continue;
        env.push_back(t);
        nearest = std::min(nearest, conservative::depth_bound(g, i, j, true));
    }
    // The oracles keep only environment inside the clip region: none lies nearer than where
    // the square's rays enter it.
    if (nearest < harmless) nearest = std::max(nearest, clip_entry(i, j, size));
    if (nearest >= harmless || planes_leave_room(i, j, size, depth + 1)) return true;
    if (size == 1) return free_at_centre(i, j, depth + 1);
    const int half = size / 2;
    for (int dj = 0; dj < 2; ++dj)
        for (int di = 0; di < 2; ++di)
            if (!free_over(2 * i + di, 2 * j + dj, half, depth + 1)) return false;
    return true;
}

}  // namespace visaccess
