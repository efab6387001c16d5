// The ray caster's queries: per pixel, the body's back-face layers against the environment's depth, cast once.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <thread>
#include <vector>

#include "visaccess/core/timers.hpp"
#include "visaccess/oracle/raycast/raycast_oracle_impl.hpp"

namespace visaccess::raycast {
namespace {

// Rays cast by queries: one per body pixel, and one per environment pixel the first time it is needed.
Counter rays_cast("raycast.rays_cast");

constexpr float kNotCast = std::numeric_limits<float>::quiet_NaN();

// Each task gets at least this many pixels: a small footprint is cast on the calling
// thread alone in about the time it takes to hand work to another.
constexpr long long kPixelsPerTask = 4096;
// A memoised depth being cast by another task (depths are never negative).
constexpr float kPending = -1.0f;

// Environment depths are memoised per tile, allocated when a footprint first needs them,
// so a large grid (up to View::max_edge) costs memory only where bodies are tested.
constexpr int kTile = 64;

// Back-face hits of one ray -> its layers, nearest first: a triangle reported twice counts
// once, and hits within `merge` of a layer's first hit are that layer (a shared edge or
// vertex, which the rasterizer's fill rule gives to one triangle).
void to_layers(std::vector<Hit>& hits, double merge) {
    std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) { return a.prim < b.prim; });
    hits.erase(std::unique(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) { return a.prim == b.prim; }),
               hits.end());
    std::sort(hits.begin(), hits.end(),
              [](const Hit& a, const Hit& b) { return a.t < b.t || (a.t == b.t && a.prim < b.prim); });
    std::size_t layers = 0;
    for (const Hit& h : hits)
        if (layers == 0 || double(h.t) - double(hits[layers - 1].t) > merge) hits[layers++] = h;
    hits.resize(layers);
}

}  // namespace

// Runs row(y, scratch) for every row of rect as TBB tasks in this oracle's arena of
// threads_ threads; per-pixel results do not depend on the thread, and the sum is of
// integers, so the total is the same whatever the thread count.
template <class Row>
std::uint64_t RaycastOracle::for_rows(const PixelRect& rect, Row&& row) {
    const int grain = static_cast<int>(std::max<long long>(1, kPixelsPerTask / std::max(1, rect.width())));
    return arena_.execute([&] {
        return tbb::parallel_reduce(
            tbb::blocked_range<int>(rect.y0, rect.y1, grain), std::uint64_t{0},
            [&](const tbb::blocked_range<int>& rows, std::uint64_t total) {
                std::vector<Hit> scratch;
                for (int y = rows.begin(); y < rows.end(); ++y) total += row(y, scratch);
                return total;
            },
            std::plus<>());
    });
}

std::uint64_t RaycastOracle::occluded_samples(const TriangleMesh& body, const Pose& pose, QueryPicture* picture) {
    if (!picture) {
        const BodyQuery query{&body, pose};
        return batch_occluded_samples({&query, 1})[0];
    }
    require_prepared();
    const View& view = *view_;
    *picture = QueryPicture{};
    picture->depth_range = static_cast<float>(view.depth_range());
    if (body.triangles.empty()) return 0;
    if (conservative_env_) return conservative_samples(body, pose, picture);
    const Body& b = body_scene(body);
    const PixelRect footprint = checked_footprint(b, pose);
    // Its surroundings are cast too (no body hits there: counts unchanged).
    const PixelRect rect = view.picture_rect(footprint);
    const auto n = static_cast<std::size_t>(rect.area());
    picture->rect = rect;
    picture->env_depth.assign(n, kNoHit);
    picture->body_depth.assign(n, kNoHit);
    picture->occluded.assign(n, 0);
    if (rect.empty()) return 0;
    allocate_tiles(rect);
    const BodyFrame frame(view, pose);
    const std::uint64_t total = for_rows(rect, [&](int y, std::vector<Hit>& hits) {
        std::uint64_t row_total = 0, rays = static_cast<std::uint64_t>(rect.width());
        for (int x = rect.x0; x < rect.x1; ++x) {
            const Vec3 origin = view.pixel_ray_origin(x, y);
            body_layers(b, frame, origin, hits);
            const float env = environment_depth(x, y, origin, rays);
            const std::uint32_t occluded = occluded_layers(hits, env);
            row_total += occluded;
            const std::size_t i = picture->index(x, y);
            picture->env_depth[i] = env;
            if (!hits.empty()) picture->body_depth[i] = hits.back().t;
            picture->occluded[i] = occluded;
        }
        rays_cast.add(rays);
        return row_total;
    });
    errors_.check(device_.get(), "a query");
    return total;
}

// The queries side by side: every row span of every query is a task, and a pixel's
// environment depth is cast once by whichever task needs it first (the others wait
// for it). The rays cast are those of the queries one by one, and every count is an
// integer sum of per-pixel results: the same whatever the thread count.
std::vector<std::uint64_t> RaycastOracle::batch_occluded_samples(std::span<const BodyQuery> queries) {
    require_prepared();
    std::vector<std::uint64_t> counts(queries.size(), 0);
    if (conservative_env_) {
        // Its depth is complete after prepare(): the queries only read it.
        arena_.execute([&] {
            tbb::parallel_for(std::size_t{0}, queries.size(), [&](std::size_t i) {
                if (!queries[i].body->triangles.empty())
                    counts[i] = conservative_samples(*queries[i].body, queries[i].pose, nullptr);
            });
        });
        return counts;
    }
    const View& view = *view_;
    // Bodies and footprints first (BVH builds and the region check are not thread-safe work).
    std::vector<RowSpan> spans;
    std::vector<const Body*> bodies(queries.size(), nullptr);
    for (std::size_t i = 0; i < queries.size(); ++i) {
        if (queries[i].body->triangles.empty()) continue;
        bodies[i] = &body_scene(*queries[i].body);
        const PixelRect rect = checked_footprint(*bodies[i], queries[i].pose);
        if (rect.empty()) continue;
        allocate_tiles(rect);
        const int rows = static_cast<int>(std::max<long long>(1, kPixelsPerTask / rect.width()));
        for (int y = rect.y0; y < rect.y1; y += rows) spans.push_back({i, rect.x0, rect.x1, y, std::min(y + rows, rect.y1)});
    }
    std::vector<std::uint64_t> span_counts(spans.size(), 0);
    arena_.execute([&] {
        tbb::parallel_for(std::size_t{0}, spans.size(), [&](std::size_t k) {
            const RowSpan& r = spans[k];
            const BodyFrame frame(view, queries[r.query].pose);
            std::vector<Hit> hits;
            std::uint64_t occluded = 0, rays = static_cast<std::uint64_t>(r.x1 - r.x0) * (r.y1 - r.y0);
            for (int y = r.y0; y < r.y1; ++y)
                for (int x = r.x0; x < r.x1; ++x) {
                    const Vec3 origin = view.pixel_ray_origin(x, y);
                    body_layers(*bodies[r.query], frame, origin, hits);
                    if (!hits.empty()) occluded += occluded_layers(hits, environment_depth(x, y, origin, rays));
                }
            span_counts[k] = occluded;
            rays_cast.add(rays);
        });
    });
    errors_.check(device_.get(), "a query");
    for (std::size_t k = 0; k < spans.size(); ++k) counts[spans[k].query] += span_counts[k];
    return counts;
}

// The back-face layers of the body along one pixel's ray, nearest first, into `hits`.
void RaycastOracle::body_layers(const Body& b, const BodyFrame& frame, const Vec3& origin, std::vector<Hit>& hits) const {
    hits.clear();
    BodyRay ray{{}, b.normals.data(), frame.direction, &hits};
    rtcInitIntersectContext(&ray.embree);
    RTCRayHit rh = make_ray(frame.to_body * origin, frame.direction, static_cast<float>(view_->depth_range()));
    embree().rtcIntersect1(b.scene.get(), &ray.embree, &rh);
    to_layers(hits, layer_merge_);
}

std::uint32_t RaycastOracle::occluded_layers(const std::vector<Hit>& hits, float env) const {
    std::uint32_t occluded = 0;
    for (const Hit& h : hits)
        if (double(h.t) > double(env) + tolerance_) ++occluded;
    return occluded;
}

PixelRect RaycastOracle::checked_footprint(const Body& b, const Pose& pose) const {
    return view_->query_footprint(b.bounds, pose);
}

// The environment changed (a prepare(), a mesh switched on): every memoised depth goes.
void RaycastOracle::forget_depths() {
    const View& view = *view_;
    tiles_x_ = (view.width() + kTile - 1) / kTile;
    tiles_.clear();
    tiles_.resize(static_cast<std::size_t>(tiles_x_) * ((view.height() + kTile - 1) / kTile));
}

void RaycastOracle::allocate_tiles(const PixelRect& rect) {
    for (int ty = rect.y0 / kTile; ty <= (rect.y1 - 1) / kTile; ++ty)
        for (int tx = rect.x0 / kTile; tx <= (rect.x1 - 1) / kTile; ++tx) {
            auto& tile = tiles_[static_cast<std::size_t>(ty) * tiles_x_ + tx];
            if (!tile) {
                tile = std::make_unique<float[]>(kTile * kTile);
                std::fill_n(tile.get(), kTile * kTile, kNotCast);
            }
        }
}

float& RaycastOracle::depth_slot(int x, int y) {
    return tiles_[static_cast<std::size_t>(y / kTile) * tiles_x_ + x / kTile][(y % kTile) * kTile + x % kTile];
}

// The nearest environment hit inside the clip along one pixel's ray (+inf where none).
// Rays stop at the view's environment cut-off: farther, no hit can make a sample pass.
float RaycastOracle::cast_environment(const Vec3& origin) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    const double cutoff = view_->environment_cutoff(tolerance_);
    RTCRayHit rh = make_ray(origin, view_->forward(), static_cast<float>(std::min(view_->depth_range(), cutoff)));
    embree().rtcIntersect1(env_->scene.get(), &context, &rh);
    return rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? kNoHit : rh.ray.tfar;
}

// The environment depth, cast once per pixel and prepare(). Tasks of a batch may share a
// pixel: the first to claim its slot casts, any other waits the one ray for it.
float RaycastOracle::environment_depth(int x, int y, const Vec3& origin, std::uint64_t& rays) {
    std::atomic_ref<float> slot(depth_slot(x, y));
    float depth = slot.load(std::memory_order_acquire);
    if (depth != kPending && !std::isnan(depth)) return depth;
    float expected = kNotCast;  // compared bit for bit, so the NaN matches
    if (slot.compare_exchange_strong(expected, kPending, std::memory_order_acq_rel)) {
        depth = cast_environment(origin);
        slot.store(depth, std::memory_order_release);
        ++rays;
        return depth;
    }
    while ((depth = slot.load(std::memory_order_acquire)) == kPending) std::this_thread::yield();
    return depth;
}

}  // namespace visaccess::raycast
