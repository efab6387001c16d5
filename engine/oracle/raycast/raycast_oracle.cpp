#include "visaccess/oracle/raycast/raycast_oracle.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <deque>
#include <cfloat>
#include <cmath>
#include <functional>
#include <limits>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>
#include <unordered_map>
#include <vector>

#include "visaccess/core/error.hpp"
#include "visaccess/core/timers.hpp"
#include "visaccess/oracle/cell_selection.hpp"
#include "visaccess/oracle/conservative_environment.hpp"
#include "visaccess/oracle/conservative_rule.hpp"
#include "visaccess/oracle/raycast/embree_api.hpp"

namespace visaccess {
namespace {

// Rays cast by queries: one per body pixel, and one per environment pixel the first time it is needed.
Counter rays_cast("raycast.rays_cast");
// Environment BVHs built (or rebuilt with a mesh added): one per world, plus one for its target.
Counter environment_builds("raycast.environment_builds");


constexpr float kNoHit = std::numeric_limits<float>::infinity();
constexpr float kNotCast = std::numeric_limits<float>::quiet_NaN();

// Back-face hits of two triangles through their shared edge or vertex come from the same
// float ray and float vertices but different planes, so their t differ by rounding: a few
// ulps of the magnitudes involved (all within the depth range), more for faces seen at a
// grazing angle. 256 ulps of the depth range (30 um for 1 m) covers faces to within a
// degree of edge-on, yet is far thinner than any wall or gap of a tested body: two real
// back-face layers are always separated by the body's material and a front face.
constexpr double kLayerMergeUlps = 256.0;

// Each task gets at least this many pixels: a small footprint is cast on the calling
// thread alone in about the time it takes to hand work to another.
constexpr long long kPixelsPerTask = 4096;
// A memoised depth being cast by another task (depths are never negative).
constexpr float kPending = -1.0f;

// Environment BVHs kept (the earliest built goes first): an analysis uses one, and with
// fast counts over many cells one more per direction (analysis/coarse_cells.hpp, each a
// few hundred cells and the meshes); a bench interleaving two worlds twice that.
constexpr std::size_t kCachedEnvironments = 8;
// Meshes added to one cached environment (switched on after a prepare() of it) kept at most.
constexpr std::size_t kSwitchableMeshes = 4;

// Environment depths are memoised per tile, allocated when a footprint first needs them,
// so a large grid (up to View::max_edge) costs memory only where bodies are tested.
constexpr int kTile = 64;

const char* embree_error_name(RTCError code) {
    switch (code) {
    case RTC_ERROR_NONE: return "RTC_ERROR_NONE";
    case RTC_ERROR_UNKNOWN: return "RTC_ERROR_UNKNOWN";
    case RTC_ERROR_INVALID_ARGUMENT: return "RTC_ERROR_INVALID_ARGUMENT";
    case RTC_ERROR_INVALID_OPERATION: return "RTC_ERROR_INVALID_OPERATION";
    case RTC_ERROR_OUT_OF_MEMORY: return "RTC_ERROR_OUT_OF_MEMORY";
    case RTC_ERROR_UNSUPPORTED_CPU: return "RTC_ERROR_UNSUPPORTED_CPU";
    case RTC_ERROR_CANCELLED: return "RTC_ERROR_CANCELLED";
    }
    return "unknown Embree error";
}

// Errors reported by the device callback, from any thread; the oracle turns them into
// OracleFailure after each step, so no failed step reads as a count.
class ErrorLog {
public:
    static void callback(void* log, RTCError code, const char* message) {
        static_cast<ErrorLog*>(log)->record(code, message);
    }
    void record(RTCError code, const char* message) {
        const std::lock_guard lock(mutex_);
        if (first_.empty()) first_ = std::string(embree_error_name(code)) + (message ? std::string(": ") + message : "");
    }
    void check(RTCDevice device, const char* step) {
        const RTCError code = embree().rtcGetDeviceError(device);
        std::string message;
        {
            const std::lock_guard lock(mutex_);
            message.swap(first_);
        }
        if (message.empty() && code != RTC_ERROR_NONE) message = embree_error_name(code);
        if (!message.empty()) throw OracleFailure(std::string("Embree error in ") + step + ": " + message);
    }

private:
    std::mutex mutex_;
    std::string first_;
};

struct DeviceRelease {
    void operator()(RTCDevice d) const { embree().rtcReleaseDevice(d); }
};
struct SceneRelease {
    void operator()(RTCScene s) const { embree().rtcReleaseScene(s); }
};
using DeviceHandle = std::unique_ptr<RTCDeviceTy, DeviceRelease>;
using SceneHandle = std::unique_ptr<RTCSceneTy, SceneRelease>;

struct Hit {
    float t;
    unsigned prim;
};

// One body ray: Embree hands the context back to the filter, which records the back-face
// hits there. The Embree context must stay the first member.
struct BodyRay {
    RTCIntersectContext embree;
    const Vec3* normals;  // per triangle, body frame, from the counter-clockwise winding
    Vec3 direction;       // body frame
    std::vector<Hit>* hits;
};
static_assert(std::is_standard_layout_v<BodyRay>);

// Every hit is rejected, so traversal visits them all; only back faces are kept.
void collect_back_faces(const RTCFilterFunctionNArguments* args) {
    // rtcIntersect1 filters one ray at a time (N == 1).
    const auto* ray = reinterpret_cast<const BodyRay*>(args->context);
    const unsigned prim = RTCHitN_primID(args->hit, args->N, 0);
    if (ray->normals[prim].dot(ray->direction) > 0.0)
        ray->hits->push_back({RTCRayN_tfar(args->ray, args->N, 0), prim});
    args->valid[0] = 0;
}

// Environment hits outside the clip are rejected, so traversal goes on to the next one.
void keep_inside_clip(const RTCFilterFunctionNArguments* args) {
    const auto& clip = *static_cast<const Clip*>(args->geometryUserPtr);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] == 0) continue;
        const double t = RTCRayN_tfar(args->ray, args->N, i);
        const Vec3 p(RTCRayN_org_x(args->ray, args->N, i) + t * RTCRayN_dir_x(args->ray, args->N, i),
                     RTCRayN_org_y(args->ray, args->N, i) + t * RTCRayN_dir_y(args->ray, args->N, i),
                     RTCRayN_org_z(args->ray, args->N, i) + t * RTCRayN_dir_z(args->ray, args->N, i));
        if (!clip.contains(p)) args->valid[i] = 0;
    }
}

// A mesh added to a cached environment (the target, for the gripper queries): kept in its
// BVH and switched on and off per prepare() instead of rebuilding the BVH.
struct SwitchableMesh {
    const Clip* clip;
    std::uint64_t fingerprint;
    unsigned geometry = RTC_INVALID_GEOMETRY_ID;
    bool on = false;  // written between queries only, read by every worker
};

void keep_if_switched_on(const RTCFilterFunctionNArguments* args) {
    const auto& mesh = *static_cast<const SwitchableMesh*>(args->geometryUserPtr);
    if (!mesh.on) {
        for (unsigned i = 0; i < args->N; ++i) args->valid[i] = 0;
        return;
    }
    RTCFilterFunctionNArguments clipped = *args;
    clipped.geometryUserPtr = const_cast<Clip*>(mesh.clip);
    keep_inside_clip(&clipped);
}

// Octree cells as one Embree user geometry: float boxes built exactly as the GL vertex
// shader places a cell's cube (centre + edge * corner, corner in {-0.5, 0.5}^3).
struct CellBoxes {
    std::vector<float> lo, hi;  // 3 floats per box
    const Clip* clip = nullptr;
    void add(const Cell& c) {
        const float e = static_cast<float>(c.edge);
        for (int k = 0; k < 3; ++k) {
            const float centre = static_cast<float>(c.centre[k]);
            lo.push_back(centre + e * -0.5f);
            hi.push_back(centre + e * 0.5f);
        }
    }
    std::size_t size() const { return lo.size() / 3; }
};

void cell_bounds(const RTCBoundsFunctionArguments* args) {
    const auto& boxes = *static_cast<const CellBoxes*>(args->geometryUserPtr);
    const std::size_t i = 3 * std::size_t{args->primID};
    RTCBounds& b = *args->bounds_o;
    b.lower_x = boxes.lo[i], b.lower_y = boxes.lo[i + 1], b.lower_z = boxes.lo[i + 2];
    b.upper_x = boxes.hi[i], b.upper_y = boxes.hi[i + 1], b.upper_z = boxes.hi[i + 2];
}

// The nearest of a box's entry and exit points that lies inside the clip: GL draws both
// faces of a cell and discards fragments outside the clip, so the one behind may show.
void cell_intersect(const RTCIntersectFunctionNArguments* args) {
    const auto& boxes = *static_cast<const CellBoxes*>(args->geometryUserPtr);
    const std::size_t b = 3 * std::size_t{args->primID};
    RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
    RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, args->N);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] == 0) continue;
        const Vec3 o(RTCRayN_org_x(ray, args->N, i), RTCRayN_org_y(ray, args->N, i), RTCRayN_org_z(ray, args->N, i));
        const Vec3 d(RTCRayN_dir_x(ray, args->N, i), RTCRayN_dir_y(ray, args->N, i), RTCRayN_dir_z(ray, args->N, i));
        double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
        int entry_axis = 0, exit_axis = 0;
        bool miss = false;
        for (int k = 0; k < 3 && !miss; ++k) {
            const double lo = boxes.lo[b + k], hi = boxes.hi[b + k];
            if (d[k] == 0.0) {
                miss = o[k] < lo || o[k] > hi;
                continue;
            }
            double near = (lo - o[k]) / d[k], far = (hi - o[k]) / d[k];
            if (near > far) std::swap(near, far);
            if (near > t0) t0 = near, entry_axis = k;
            if (far < t1) t1 = far, exit_axis = k;
        }
        if (miss || t0 > t1) continue;
        const double tnear = RTCRayN_tnear(ray, args->N, i);
        float& tfar = RTCRayN_tfar(ray, args->N, i);
        for (const auto& [t, axis] : {std::pair{t0, entry_axis}, std::pair{t1, exit_axis}}) {
            if (t < tnear || t > double(tfar) || !boxes.clip->contains(o + t * d)) continue;
            tfar = static_cast<float>(t);
            RTCHitN_Ng_x(hit, args->N, i) = axis == 0 ? 1.0f : 0.0f;
            RTCHitN_Ng_y(hit, args->N, i) = axis == 1 ? 1.0f : 0.0f;
            RTCHitN_Ng_z(hit, args->N, i) = axis == 2 ? 1.0f : 0.0f;
            RTCHitN_u(hit, args->N, i) = 0.0f;
            RTCHitN_v(hit, args->N, i) = 0.0f;
            RTCHitN_primID(hit, args->N, i) = args->primID;
            RTCHitN_geomID(hit, args->N, i) = args->geomID;
            RTCHitN_instID(hit, args->N, i, 0) = args->context->instID[0];
            break;
        }
    }
}

RTCRayHit make_ray(const Vec3& origin, const Vec3& direction, float tfar) {
    RTCRayHit r{};
    r.ray.org_x = static_cast<float>(origin.x());
    r.ray.org_y = static_cast<float>(origin.y());
    r.ray.org_z = static_cast<float>(origin.z());
    r.ray.dir_x = static_cast<float>(direction.x());
    r.ray.dir_y = static_cast<float>(direction.y());
    r.ray.dir_z = static_cast<float>(direction.z());
    r.ray.tnear = 0.0f;
    r.ray.tfar = tfar;
    r.ray.mask = ~0u;
    r.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    r.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    return r;
}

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

class RaycastOracle final : public Oracle {
public:
    explicit RaycastOracle(unsigned threads)
        : threads_(threads ? threads : std::max(1u, std::thread::hardware_concurrency())),
          arena_(static_cast<int>(threads_)) {
        // Embree's builders use the same number of threads as the queries.
        device_.reset(embree().rtcNewDevice(("threads=" + std::to_string(threads_)).c_str()));
        if (!device_)
            throw OracleFailure(std::string("Embree device creation failed: ") +
                                embree_error_name(embree().rtcGetDeviceError(nullptr)));
        embree().rtcSetDeviceErrorFunction(device_.get(), &ErrorLog::callback, &errors_);
        const auto property = [&](RTCDeviceProperty p) { return embree().rtcGetDeviceProperty(device_.get(), p); };
        if (!property(RTC_DEVICE_PROPERTY_TRIANGLE_GEOMETRY_SUPPORTED) ||
            !property(RTC_DEVICE_PROPERTY_FILTER_FUNCTION_SUPPORTED) ||
            property(RTC_DEVICE_PROPERTY_BACKFACE_CULLING_ENABLED))
            throw OracleFailure("this Embree build lacks triangles or filter functions, or culls back faces");
        errors_.check(device_.get(), "device set-up");
    }

    std::string name() const override { return "raycast"; }
    std::string renderer() const override { return "Embree ray caster"; }

    // A scene picture by one ray per pixel centre: the nearest triangle's colour, both sides.
    RenderedFrame render(const ShadedScene& shaded, const PerspectiveCamera& camera) override {
        TriangleMesh mesh;
        mesh.vertices.reserve(shaded.triangles.size() * 3);
        for (const auto& t : shaded.triangles) {
            const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
            for (const Vec3& p : t) mesh.vertices.push_back(p - camera.eye);  // float near the eye, as GL
            mesh.triangles.push_back({base, base + 1, base + 2});
        }
        SceneHandle scene = new_scene();
        attach(scene.get(), mesh, nullptr, nullptr);
        embree().rtcCommitScene(scene.get());
        errors_.check(device_.get(), "scene picture build");
        RenderedFrame frame;
        frame.width = camera.width;
        frame.height = camera.height;
        frame.rgb.assign(static_cast<std::size_t>(camera.width) * camera.height * 3, 0);
        frame.depth.assign(static_cast<std::size_t>(camera.width) * camera.height, RenderedFrame::nothing);
        const Vec3 forward = camera.forward();
        arena_.execute([&] {
            tbb::parallel_for(0, camera.height, [&](int y) {
                for (int x = 0; x < camera.width; ++x) {
                    const std::size_t i = static_cast<std::size_t>(y) * camera.width + x;
                    const Vec3 d = camera.ray(x, y);
                    RTCIntersectContext context;
                    rtcInitIntersectContext(&context);
                    RTCRayHit rh = make_ray(Vec3::Zero(), d, static_cast<float>(camera.far / d.dot(forward)));
                    rh.ray.tnear = static_cast<float>(camera.near / d.dot(forward));
                    embree().rtcIntersect1(scene.get(), &context, &rh);
                    const Rgb8 c = rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? shaded.background : shaded.colours[rh.hit.primID];
                    std::copy(c.begin(), c.end(), frame.rgb.begin() + i * 3);
                    if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) frame.depth[i] = static_cast<float>(rh.ray.tfar * d.dot(forward));
                }
            });
        });
        errors_.check(device_.get(), "scene picture rays");
        return frame;
    }
    void set_conservative(bool on) override { conservative_next_ = on; }

    void prepare(const View& view, const Environment& env, double contact_tolerance) override {
        env_ = nullptr;
        conservative_env_.reset();
        view_.emplace(view);
        clip_ = env.clip;
        tolerance_ = contact_tolerance;
        if (conservative_next_) {
            // No rays: the rule is evaluated on whole triangles (conservative_rule.hpp).
            ConservativeDepth depth(view.region());
            for (const TriangleMesh* mesh : env.meshes)
                if (may_reach_view(view, clip_, mesh->bounds())) depth.add(view, cut(*mesh));
            if (env.cells) {
                if (!selector_ || selector_->fingerprint() != env.cells->fingerprint) selector_.emplace(*env.cells);
                depth.add(view, cut_cells(*env.cells, selector_->select(view, clip_), clip_, view.resolution() / 8));
            }
            conservative_env_.emplace(std::move(depth));
            return;
        }
        layer_merge_ = kLayerMergeUlps * FLT_EPSILON * view.depth_range();
        EnvScene& e = environment_scene(env);
        for (auto& m : e.switchable) m->on = false;
        forget_depths();
        env_ = &e;
    }

    void add_to_environment(const TriangleMesh& mesh_world) override {
        require_prepared();
        if (conservative_env_) {
            if (may_reach_view(*view_, clip_, mesh_world.bounds())) conservative_env_->add(*view_, cut(mesh_world));
            return;
        }
        EnvScene& e = *env_;
        const std::uint64_t key = fingerprint(mesh_world);
        auto it = std::find_if(e.switchable.begin(), e.switchable.end(), [&](const auto& m) { return m->fingerprint == key; });
        if (it == e.switchable.end()) {
            // Built into the environment's BVH once, switched on from then on.
            env_ = nullptr;  // left unprepared if the rebuild fails
            try {
                if (e.switchable.size() >= kSwitchableMeshes) {
                    const auto off = std::find_if(e.switchable.begin(), e.switchable.end(), [](const auto& m) { return !m->on; });
                    if (off != e.switchable.end()) {
                        if ((*off)->geometry != RTC_INVALID_GEOMETRY_ID) embree().rtcDetachGeometry(e.scene.get(), (*off)->geometry);
                        e.switchable.erase(off);
                    }
                }
                auto m = std::make_unique<SwitchableMesh>(SwitchableMesh{&clip_, key});
                m->geometry = attach(e.scene.get(), mesh_world, &keep_if_switched_on, m.get());
                e.switchable.push_back(std::move(m));
                embree().rtcCommitScene(e.scene.get());
                environment_builds.add();
                errors_.check(device_.get(), "the environment build");
            } catch (...) {
                forget_scene(e);
                throw;
            }
            it = std::prev(e.switchable.end());
            env_ = &e;
        }
        (*it)->on = true;
        forget_depths();
    }

    std::uint64_t occluded_samples(const TriangleMesh& body, const Pose& pose, QueryPicture* picture) override {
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
    std::vector<std::uint64_t> batch_occluded_samples(std::span<const BodyQuery> queries) override {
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

private:
    struct Body {
        SceneHandle scene;
        std::vector<Vec3> normals;
        AlignedBox bounds;
    };

    // Rows [y0, y1) of one query's footprint, columns [x0, x1): one task of a batch.
    struct RowSpan {
        std::size_t query;
        int x0, x1, y0, y1;
    };
    // A pose's rays in the body's frame: its BVH stays in its own frame and each ray goes
    // there instead (t is unchanged).
    struct BodyFrame {
        Pose to_body;
        Vec3 direction;
        BodyFrame(const View& view, const Pose& pose)
            : to_body(pose.inverse()), direction(pose.linear().transpose() * view.forward()) {}
    };

    // The back-face layers of the body along one pixel's ray, nearest first, into `hits`.
    void body_layers(const Body& b, const BodyFrame& frame, const Vec3& origin, std::vector<Hit>& hits) const {
        hits.clear();
        BodyRay ray{{}, b.normals.data(), frame.direction, &hits};
        rtcInitIntersectContext(&ray.embree);
        RTCRayHit rh = make_ray(frame.to_body * origin, frame.direction, static_cast<float>(view_->depth_range()));
        embree().rtcIntersect1(b.scene.get(), &ray.embree, &rh);
        to_layers(hits, layer_merge_);
    }

    std::uint32_t occluded_layers(const std::vector<Hit>& hits, float env) const {
        std::uint32_t occluded = 0;
        for (const Hit& h : hits)
            if (double(h.t) > double(env) + tolerance_) ++occluded;
        return occluded;
    }

    PixelRect checked_footprint(const Body& b, const Pose& pose) const {
        return view_->query_footprint(b.bounds, pose);
    }

    // The conservative environment: per pixel of the view's region, the least near bound of
    // the environment's triangles there (+inf where none touches).
    struct ConservativeDepth {
        PixelRect region;
        std::vector<float> depth;
        explicit ConservativeDepth(const PixelRect& r)
            : region(r), depth(static_cast<std::size_t>(r.area()), kNoHit) {}
        float& at(int x, int y) { return depth[static_cast<std::size_t>(y - region.y0) * region.width() + (x - region.x0)]; }
        void add(const View& view, const TriangleMesh& mesh) {
            for (const auto& tri : mesh.triangles) {
                const conservative::GridTriangle t =
                    conservative::to_grid(view, mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]);
                const PixelRect r = conservative::candidate_pixels(t, region);
                for (int y = r.y0; y < r.y1; ++y)
                    for (int x = r.x0; x < r.x1; ++x)
                        if (conservative::overlaps_pixel(t, x, y)) {
                            float& d = at(x, y);
                            d = std::min(d, static_cast<float>(conservative::depth_bound(t, x, y, true)));
                        }
            }
        }
    };

    const TriangleMesh& cut(const TriangleMesh& mesh) { return cut_.get(mesh, clip_, view_->resolution() / 8); }

    // The conservative rule for one query: each back-face triangle (clockwise in the grid) at
    // each pixel whose square it overlaps is a sample, occluded when its far bound lies more
    // than the tolerance behind the pixel's environment depth.
    std::uint64_t conservative_samples(const TriangleMesh& body, const Pose& pose, QueryPicture* picture) {
        const View& view = *view_;
        ConservativeDepth& env = *conservative_env_;
        const PixelRect footprint = view.query_footprint(body.bounds(), pose);
        if (picture) {
            picture->rect = view.picture_rect(footprint);
            const auto n = static_cast<std::size_t>(picture->rect.area());
            picture->env_depth.assign(n, kNoHit);
            picture->body_depth.assign(n, kNoHit);
            picture->occluded.assign(n, 0);
            for (int y = picture->rect.y0; y < picture->rect.y1; ++y)
                for (int x = picture->rect.x0; x < picture->rect.x1; ++x) picture->env_depth[picture->index(x, y)] = env.at(x, y);
        }
        std::uint64_t total = 0;
        for (const auto& tri : body.triangles) {
            const conservative::GridTriangle t = conservative::to_grid(
                view, pose * body.vertices[tri[0]], pose * body.vertices[tri[1]], pose * body.vertices[tri[2]]);
            if (!t.back_facing()) continue;
            const PixelRect r = conservative::candidate_pixels(t, footprint);
            for (int y = r.y0; y < r.y1; ++y)
                for (int x = r.x0; x < r.x1; ++x) {
                    if (!conservative::overlaps_pixel(t, x, y)) continue;
                    const double far = conservative::depth_bound(t, x, y, false);
                    const bool occluded = far - tolerance_ > double(env.at(x, y));
                    total += occluded;
                    if (picture) {
                        const std::size_t i = picture->index(x, y);
                        picture->occluded[i] += occluded;
                        float& b = picture->body_depth[i];
                        b = b == kNoHit ? static_cast<float>(far) : std::max(b, static_cast<float>(far));
                    }
                }
        }
        return total;
    }

    // One environment's BVH, built once and used by every view and pass of it: a view's rays
    // are cast in world coordinates and the clip region is part of the key, so nothing in it
    // depends on the direction.
    struct EnvScene {
        std::uint64_t key = 0;
        SceneHandle scene;
        std::unique_ptr<CellBoxes> cells;  // its user geometry reads them
        std::vector<std::unique_ptr<SwitchableMesh>> switchable;
    };


    EnvScene& environment_scene(const Environment& env) {
        const std::uint64_t key = environment_fingerprint(env);
        for (EnvScene& e : scenes_)
            if (e.key == key) return e;
        if (scenes_.size() >= kCachedEnvironments) scenes_.pop_front();
        EnvScene e;
        e.key = key;
        e.scene = new_scene();
        for (const TriangleMesh* mesh : env.meshes) attach(e.scene.get(), *mesh, &keep_inside_clip, &clip_);
        if (env.cells) e.cells = attach_cells(e.scene.get(), *env.cells);
        embree().rtcCommitScene(e.scene.get());
        environment_builds.add();
        errors_.check(device_.get(), "the environment build");
        scenes_.push_back(std::move(e));
        return scenes_.back();
    }

    void forget_scene(const EnvScene& e) {
        for (auto it = scenes_.begin(); it != scenes_.end(); ++it)
            if (&*it == &e) {
                scenes_.erase(it);
                return;
            }
    }

    void require_prepared() const {
        if (conservative_env_) return;
        if (!env_) throw OracleFailure("the ray-cast oracle was queried without a successful prepare()");
    }

    SceneHandle new_scene() {
        SceneHandle scene(embree().rtcNewScene(device_.get()));
        errors_.check(device_.get(), "scene creation");
        embree().rtcSetSceneFlags(scene.get(), RTC_SCENE_FLAG_ROBUST);  // watertight: no ray slips between triangles
        return scene;
    }

    // Float vertices, as the GL oracle uploads them. Returns the geometry's id in the scene.
    unsigned attach(RTCScene scene, const TriangleMesh& mesh, RTCFilterFunctionN filter, void* user) {
        if (mesh.triangles.empty()) return RTC_INVALID_GEOMETRY_ID;
        RTCGeometry g = embree().rtcNewGeometry(device_.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
        errors_.check(device_.get(), "geometry creation");
        auto* v = static_cast<float*>(embree().rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                              3 * sizeof(float), mesh.vertices.size()));
        auto* t = static_cast<unsigned*>(embree().rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(unsigned), mesh.triangles.size()));
        if (!v || !t) {
            embree().rtcReleaseGeometry(g);
            errors_.check(device_.get(), "geometry buffers");
            throw OracleFailure("Embree returned no geometry buffer");
        }
        for (const Vec3& p : mesh.vertices)
            for (int k = 0; k < 3; ++k) *v++ = static_cast<float>(p[k]);
        for (const auto& tri : mesh.triangles)
            for (int k = 0; k < 3; ++k) *t++ = tri[k];
        embree().rtcSetGeometryIntersectFilterFunction(g, filter);
        embree().rtcSetGeometryUserData(g, user);
        embree().rtcCommitGeometry(g);
        const unsigned id = embree().rtcAttachGeometry(scene, g);
        embree().rtcReleaseGeometry(g);  // the scene holds it now
        errors_.check(device_.get(), "geometry set-up");
        return id;
    }

    // The cells that reach the clip region, of every view, as one user geometry (a cell out
    // of a view's region lies off every ray of it).
    std::unique_ptr<CellBoxes> attach_cells(RTCScene scene, const CellSet& cells) {
        auto boxes = std::make_unique<CellBoxes>();
        boxes->clip = &clip_;
        for (const std::uint32_t i : cells_reaching(cells, clip_)) boxes->add(cells.cells[i]);
        if (boxes->size() == 0) return boxes;
        RTCGeometry g = embree().rtcNewGeometry(device_.get(), RTC_GEOMETRY_TYPE_USER);
        errors_.check(device_.get(), "cell geometry creation");
        embree().rtcSetGeometryUserPrimitiveCount(g, static_cast<unsigned>(boxes->size()));
        embree().rtcSetGeometryUserData(g, boxes.get());
        embree().rtcSetGeometryBoundsFunction(g, &cell_bounds, nullptr);
        embree().rtcSetGeometryIntersectFunction(g, &cell_intersect);
        embree().rtcCommitGeometry(g);
        embree().rtcAttachGeometry(scene, g);
        embree().rtcReleaseGeometry(g);
        errors_.check(device_.get(), "cell geometry set-up");
        return boxes;
    }

    // The environment changed (a prepare(), a mesh switched on): every memoised depth goes.
    void forget_depths() {
        const View& view = *view_;
        tiles_x_ = (view.width() + kTile - 1) / kTile;
        tiles_.clear();
        tiles_.resize(static_cast<std::size_t>(tiles_x_) * ((view.height() + kTile - 1) / kTile));
    }

    const Body& body_scene(const TriangleMesh& mesh) {
        auto [it, inserted] = bodies_.try_emplace(fingerprint(mesh));
        if (!inserted) return it->second;
        try {
            Body& b = it->second;
            b.scene = new_scene();
            attach(b.scene.get(), mesh, &collect_back_faces, nullptr);
            embree().rtcCommitScene(b.scene.get());
            errors_.check(device_.get(), "a body build");
            b.normals.reserve(mesh.triangles.size());
            for (const auto& tri : mesh.triangles) {
                const Vec3 &p0 = mesh.vertices[tri[0]], &p1 = mesh.vertices[tri[1]], &p2 = mesh.vertices[tri[2]];
                b.normals.push_back((p1 - p0).cross(p2 - p0));
            }
            b.bounds = mesh.bounds();
            return b;
        } catch (...) {
            bodies_.erase(it);
            throw;
        }
    }

    void allocate_tiles(const PixelRect& rect) {
        for (int ty = rect.y0 / kTile; ty <= (rect.y1 - 1) / kTile; ++ty)
            for (int tx = rect.x0 / kTile; tx <= (rect.x1 - 1) / kTile; ++tx) {
                auto& tile = tiles_[static_cast<std::size_t>(ty) * tiles_x_ + tx];
                if (!tile) {
                    tile = std::make_unique<float[]>(kTile * kTile);
                    std::fill_n(tile.get(), kTile * kTile, kNotCast);
                }
            }
    }

    float& depth_slot(int x, int y) {
        return tiles_[static_cast<std::size_t>(y / kTile) * tiles_x_ + x / kTile][(y % kTile) * kTile + x % kTile];
    }

    // The nearest environment hit inside the clip along one pixel's ray (+inf where none).
    // Rays stop at the view's environment cut-off: farther, no hit can make a sample pass.
    float cast_environment(const Vec3& origin) const {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        const double cutoff = view_->environment_cutoff(tolerance_);
        RTCRayHit rh = make_ray(origin, view_->forward(), static_cast<float>(std::min(view_->depth_range(), cutoff)));
        embree().rtcIntersect1(env_->scene.get(), &context, &rh);
        return rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? kNoHit : rh.ray.tfar;
    }

    // The environment depth, cast once per pixel and prepare(). Tasks of a batch may share a
    // pixel: the first to claim its slot casts, any other waits the one ray for it.
    float environment_depth(int x, int y, const Vec3& origin, std::uint64_t& rays) {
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

    // Runs row(y, scratch) for every row of rect as TBB tasks in this oracle's arena of
    // threads_ threads; per-pixel results do not depend on the thread, and the sum is of
    // integers, so the total is the same whatever the thread count.
    template <class Row>
    std::uint64_t for_rows(const PixelRect& rect, Row&& row) {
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

    const unsigned threads_;
    tbb::task_arena arena_;  // the queries' threads
    ErrorLog errors_;        // before the device: the device reports into it until released
    DeviceHandle device_;
    std::unordered_map<std::uint64_t, Body> bodies_;  // by fingerprint()
    std::deque<EnvScene> scenes_;  // built environments, the latest last (a deque keeps their addresses)
    EnvScene* env_ = nullptr;      // of the latest prepare(), in scenes_
    std::optional<CellSelector> selector_;  // of the latest cell set prepared (conservative mode)
    std::optional<View> view_;
    Clip clip_;
    double tolerance_ = 0.0;
    bool conservative_next_ = false;                 // for the next prepare()
    std::optional<ConservativeDepth> conservative_env_;  // in conservative mode, instead of env_
    CutCache cut_;
    double layer_merge_ = 0.0;
    int tiles_x_ = 0;
    std::vector<std::unique_ptr<float[]>> tiles_;
};

}  // namespace

std::unique_ptr<Oracle> make_raycast_oracle(unsigned threads) { return std::make_unique<RaycastOracle>(threads); }

}  // namespace visaccess
