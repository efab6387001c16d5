#include "oracle/raycast/raycast_oracle.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <atomic>
#include <cfloat>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>
#include <unordered_map>
#include <vector>

#include "core/error.hpp"
#include "core/timers.hpp"
#include "oracle/cell_selection.hpp"
#include "oracle/conservative_environment.hpp"
#include "oracle/conservative_rule.hpp"

namespace visaccess {
namespace {

// Rays cast by queries: one per body pixel, and one per environment pixel the first time it is needed.
Counter rays_cast("raycast.rays_cast");


constexpr float kNoHit = std::numeric_limits<float>::infinity();
constexpr float kNotCast = std::numeric_limits<float>::quiet_NaN();

// Back-face hits of two triangles through their shared edge or vertex come from the same
// float ray and float vertices but different planes, so their t differ by rounding: a few
// ulps of the magnitudes involved (all within the depth range), more for faces seen at a
// grazing angle. 256 ulps of the depth range (30 um for 1 m) covers faces to within a
// degree of edge-on, yet is far thinner than any wall or gap of a tested body: two real
// back-face layers are always separated by the body's material and a front face.
constexpr double kLayerMergeUlps = 256.0;

// Each worker gets at least this many pixels: a thread costs tens of microseconds to
// start, and a small footprint is cast in about that time on the calling thread alone.
constexpr long long kPixelsPerWorker = 4096;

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
        const RTCError code = rtcGetDeviceError(device);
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
    void operator()(RTCDevice d) const { rtcReleaseDevice(d); }
};
struct SceneRelease {
    void operator()(RTCScene s) const { rtcReleaseScene(s); }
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
        : threads_(threads ? threads : std::max(1u, std::thread::hardware_concurrency())) {
        device_.reset(rtcNewDevice(nullptr));
        if (!device_)
            throw OracleFailure(std::string("Embree device creation failed: ") +
                                embree_error_name(rtcGetDeviceError(nullptr)));
        rtcSetDeviceErrorFunction(device_.get(), &ErrorLog::callback, &errors_);
        const auto property = [&](RTCDeviceProperty p) { return rtcGetDeviceProperty(device_.get(), p); };
        if (!property(RTC_DEVICE_PROPERTY_TRIANGLE_GEOMETRY_SUPPORTED) ||
            !property(RTC_DEVICE_PROPERTY_FILTER_FUNCTION_SUPPORTED) ||
            property(RTC_DEVICE_PROPERTY_BACKFACE_CULLING_ENABLED))
            throw OracleFailure("this Embree build lacks triangles or filter functions, or culls back faces");
        errors_.check(device_.get(), "device set-up");
    }

    std::string name() const override { return "raycast"; }
    void set_conservative(bool on) override { conservative_next_ = on; }

    void prepare(const View& view, const Environment& env, double contact_tolerance) override {
        env_scene_.reset();
        conservative_env_.reset();
        view_.emplace(view);
        clip_ = env.clip;
        tolerance_ = contact_tolerance;
        if (conservative_next_) {
            // No rays: the rule is evaluated on whole triangles (conservative_rule.hpp).
            ConservativeDepth depth(view.region());
            for (const TriangleMesh* mesh : env.meshes) depth.add(view, cut(*mesh));
            if (env.cells) {
                if (!selector_ || selector_->fingerprint() != env.cells->fingerprint) selector_.emplace(*env.cells);
                depth.add(view, cut_cells(*env.cells, selector_->select(view, clip_), clip_, view.resolution() / 8));
            }
            conservative_env_.emplace(std::move(depth));
            return;
        }
        layer_merge_ = kLayerMergeUlps * FLT_EPSILON * view.depth_range();
        SceneHandle scene = new_scene();
        for (const TriangleMesh* mesh : env.meshes) attach(scene.get(), *mesh, &keep_inside_clip, &clip_);
        if (env.cells) attach_cells(scene.get(), *env.cells);
        commit_environment(scene.get());
        env_scene_ = std::move(scene);
    }

    void add_to_environment(const TriangleMesh& mesh_world) override {
        require_prepared();
        if (conservative_env_) {
            conservative_env_->add(*view_, cut(mesh_world));
            return;
        }
        SceneHandle scene = std::move(env_scene_);  // left unprepared if the rebuild fails
        attach(scene.get(), mesh_world, &keep_inside_clip, &clip_);
        commit_environment(scene.get());
        env_scene_ = std::move(scene);
    }

    std::uint64_t occluded_samples(const TriangleMesh& body, const Pose& pose, QueryPicture* picture) override {
        require_prepared();
        const View& view = *view_;
        if (picture) {
            *picture = QueryPicture{};
            picture->depth_range = static_cast<float>(view.depth_range());
        }
        if (body.triangles.empty()) return 0;
        if (conservative_env_) return conservative_samples(body, pose, picture);
        const Body& b = body_scene(body);
        const PixelRect footprint = view.footprint(b.bounds, pose);
        if (!view.in_region(footprint)) throw OracleFailure("a query's footprint leaves the view's region");
        // With a picture, its surroundings are cast too (no body hits there: counts unchanged).
        const PixelRect rect = picture ? view.picture_rect(footprint) : footprint;
        if (picture) {
            const auto n = static_cast<std::size_t>(rect.area());
            picture->rect = rect;
            picture->env_depth.assign(n, kNoHit);
            picture->body_depth.assign(n, kNoHit);
            picture->occluded.assign(n, 0);
        }
        if (rect.empty()) return 0;
        allocate_tiles(rect);

        // The body's BVH stays in its own frame; each ray goes there instead (t is unchanged).
        const Pose to_body = pose.inverse();
        const Vec3 direction = pose.linear().transpose() * view.forward();
        const auto range = static_cast<float>(view.depth_range());
        const std::uint64_t total = for_rows(rect, [&](int y, std::vector<Hit>& hits) {
            std::uint64_t row_total = 0, rays = static_cast<std::uint64_t>(rect.width());
            for (int x = rect.x0; x < rect.x1; ++x) {
                const Vec3 origin = view.pixel_ray_origin(x, y);
                hits.clear();
                BodyRay ray{{}, b.normals.data(), direction, &hits};
                rtcInitIntersectContext(&ray.embree);
                RTCRayHit rh = make_ray(to_body * origin, direction, range);
                rtcIntersect1(b.scene.get(), &ray.embree, &rh);
                to_layers(hits, layer_merge_);
                if (hits.empty() && !picture) continue;
                const float env = environment_depth(x, y, origin, rays);
                std::uint32_t occluded = 0;
                for (const Hit& h : hits)
                    if (double(h.t) > double(env) + tolerance_) ++occluded;
                row_total += occluded;
                if (picture) {
                    const std::size_t i = picture->index(x, y);
                    picture->env_depth[i] = env;
                    if (!hits.empty()) picture->body_depth[i] = hits.back().t;
                    picture->occluded[i] = occluded;
                }
            }
            rays_cast.add(rays);
            return row_total;
        });
        errors_.check(device_.get(), "a query");
        return total;
    }

private:
    struct Body {
        SceneHandle scene;
        std::vector<Vec3> normals;
        AlignedBox bounds;
    };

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
        const PixelRect footprint = view.footprint(body.bounds(), pose);
        if (!view.in_region(footprint)) throw OracleFailure("a query's footprint leaves the view's region");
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

    void require_prepared() const {
        if (conservative_env_) return;
        if (!env_scene_) throw OracleFailure("the ray-cast oracle was queried without a successful prepare()");
    }

    SceneHandle new_scene() {
        SceneHandle scene(rtcNewScene(device_.get()));
        errors_.check(device_.get(), "scene creation");
        rtcSetSceneFlags(scene.get(), RTC_SCENE_FLAG_ROBUST);  // watertight: no ray slips between triangles
        return scene;
    }

    // Float vertices, as the GL oracle uploads them.
    void attach(RTCScene scene, const TriangleMesh& mesh, RTCFilterFunctionN filter, void* user) {
        if (mesh.triangles.empty()) return;
        RTCGeometry g = rtcNewGeometry(device_.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
        errors_.check(device_.get(), "geometry creation");
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                              3 * sizeof(float), mesh.vertices.size()));
        auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(unsigned), mesh.triangles.size()));
        if (!v || !t) {
            rtcReleaseGeometry(g);
            errors_.check(device_.get(), "geometry buffers");
            throw OracleFailure("Embree returned no geometry buffer");
        }
        for (const Vec3& p : mesh.vertices)
            for (int k = 0; k < 3; ++k) *v++ = static_cast<float>(p[k]);
        for (const auto& tri : mesh.triangles)
            for (int k = 0; k < 3; ++k) *t++ = tri[k];
        rtcSetGeometryIntersectFilterFunction(g, filter);
        rtcSetGeometryUserData(g, user);
        rtcCommitGeometry(g);
        rtcAttachGeometry(scene, g);
        rtcReleaseGeometry(g);  // the scene holds it now
        errors_.check(device_.get(), "geometry set-up");
    }

    // The cells this view can see (the same selection as the GL oracle's) as one user geometry.
    void attach_cells(RTCScene scene, const CellSet& cells) {
        if (!selector_ || selector_->fingerprint() != cells.fingerprint) selector_.emplace(cells);
        const CellSelection selection = selector_->select(*view_, clip_);
        cell_boxes_ = CellBoxes{};
        cell_boxes_.clip = &clip_;
        for (const auto* list : {&selection.inside_clip, &selection.straddling})
            for (const std::uint32_t i : *list) cell_boxes_.add(cells.cells[i]);
        if (cell_boxes_.size() == 0) return;
        RTCGeometry g = rtcNewGeometry(device_.get(), RTC_GEOMETRY_TYPE_USER);
        errors_.check(device_.get(), "cell geometry creation");
        rtcSetGeometryUserPrimitiveCount(g, static_cast<unsigned>(cell_boxes_.size()));
        rtcSetGeometryUserData(g, &cell_boxes_);
        rtcSetGeometryBoundsFunction(g, &cell_bounds, nullptr);
        rtcSetGeometryIntersectFunction(g, &cell_intersect);
        rtcCommitGeometry(g);
        rtcAttachGeometry(scene, g);
        rtcReleaseGeometry(g);
        errors_.check(device_.get(), "cell geometry set-up");
    }

    // Builds the environment's BVH and forgets every memoised depth.
    void commit_environment(RTCScene scene) {
        rtcCommitScene(scene);
        errors_.check(device_.get(), "the environment build");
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
            rtcCommitScene(b.scene.get());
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

    // The nearest environment hit inside the clip, cast once per pixel and prepare().
    // Each pixel belongs to one row, each row to one worker: no two threads share a slot.
    float environment_depth(int x, int y, const Vec3& origin, std::uint64_t& rays) {
        float& slot = tiles_[static_cast<std::size_t>(y / kTile) * tiles_x_ + x / kTile][(y % kTile) * kTile + x % kTile];
        if (std::isnan(slot)) {
            RTCIntersectContext context;
            rtcInitIntersectContext(&context);
            RTCRayHit rh = make_ray(origin, view_->forward(), static_cast<float>(view_->depth_range()));
            rtcIntersect1(env_scene_.get(), &context, &rh);
            ++rays;
            slot = rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? kNoHit : rh.ray.tfar;
        }
        return slot;
    }

    // Runs row(y, scratch) for every row of rect on up to threads_ workers, which take rows
    // in turn; per-pixel results do not depend on the worker, so the sum is deterministic.
    template <class Row>
    std::uint64_t for_rows(const PixelRect& rect, Row&& row) {
        const auto workers = static_cast<unsigned>(
            std::clamp<long long>(rect.area() / kPixelsPerWorker, 1, std::min<long long>(threads_, rect.height())));
        std::atomic<int> next{rect.y0};
        std::vector<std::uint64_t> totals(workers, 0);
        std::vector<std::exception_ptr> failures(workers);
        const auto work = [&](unsigned w) {
            try {
                std::vector<Hit> scratch;
                for (int y; (y = next.fetch_add(1)) < rect.y1;) totals[w] += row(y, scratch);
            } catch (...) {
                failures[w] = std::current_exception();
                next = rect.y1;
            }
        };
        {
            std::vector<std::jthread> pool;
            for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work, w);
            work(0);
        }
        for (const auto& f : failures)
            if (f) std::rethrow_exception(f);
        std::uint64_t total = 0;
        for (const std::uint64_t t : totals) total += t;
        return total;
    }

    const unsigned threads_;
    ErrorLog errors_;        // before the device: the device reports into it until released
    DeviceHandle device_;
    std::unordered_map<std::uint64_t, Body> bodies_;  // by fingerprint()
    SceneHandle env_scene_;
    std::optional<CellSelector> selector_;  // of the latest cell set prepared
    CellBoxes cell_boxes_;                  // the environment's cells; its user geometry reads them
    std::optional<View> view_;
    Clip clip_;
    double tolerance_ = 0.0;
    bool conservative_next_ = false;                 // for the next prepare()
    std::optional<ConservativeDepth> conservative_env_;  // in conservative mode, instead of env_scene_
    CutCache cut_;
    double layer_merge_ = 0.0;
    int tiles_x_ = 0;
    std::vector<std::unique_ptr<float[]>> tiles_;
};

}  // namespace

std::unique_ptr<Oracle> make_raycast_oracle(unsigned threads) { return std::make_unique<RaycastOracle>(threads); }

}  // namespace visaccess
