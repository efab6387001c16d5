// The ray caster's BVHs: each environment's (kept, with meshes switched on per prepare()) and each body's.
#include <algorithm>
#include <cfloat>
#include <cstdint>
#include <iterator>
#include <memory>
#include <utility>

#include "visaccess/core/error.hpp"
#include "visaccess/core/timers.hpp"
#include "visaccess/oracle/raycast/raycast_oracle_impl.hpp"

namespace visaccess::raycast {
namespace {

// Environment BVHs built (or rebuilt with a mesh added): one per world, plus one for its target.
Counter environment_builds("raycast.environment_builds");

// Back-face hits of two triangles through their shared edge or vertex come from the same
// float ray and float vertices but different planes, so their t differ by rounding: a few
// ulps of the magnitudes involved (all within the depth range), more for faces seen at a
// grazing angle. 256 ulps of the depth range (30 um for 1 m) covers faces to within a
// degree of edge-on, yet is far thinner than any wall or gap of a tested body: two real
// back-face layers are always separated by the body's material and a front face.
constexpr double kLayerMergeUlps = 256.0;

// Environment BVHs kept (the earliest built goes first): an analysis uses one, and with
// fast counts over many cells one more per direction (analysis/coarse_cells.hpp, each a
// few hundred cells and the meshes); a bench interleaving two worlds twice that.
constexpr std::size_t kCachedEnvironments = 8;
// Meshes added to one cached environment (switched on after a prepare() of it) kept at most.
constexpr std::size_t kSwitchableMeshes = 4;

}  // namespace

void RaycastOracle::prepare(const View& view, const Environment& env, double contact_tolerance) {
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

void RaycastOracle::add_to_environment(const TriangleMesh& mesh_world) {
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

RaycastOracle::EnvScene& RaycastOracle::environment_scene(const Environment& env) {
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

void RaycastOracle::forget_scene(const EnvScene& e) {
    for (auto it = scenes_.begin(); it != scenes_.end(); ++it)
        if (&*it == &e) {
            scenes_.erase(it);
            return;
        }
}

void RaycastOracle::require_prepared() const {
    if (conservative_env_) return;
    if (!env_) throw OracleFailure("the ray-cast oracle was queried without a successful prepare()");
}

SceneHandle RaycastOracle::new_scene() {
    SceneHandle scene(embree().rtcNewScene(device_.get()));
    errors_.check(device_.get(), "scene creation");
    embree().rtcSetSceneFlags(scene.get(), RTC_SCENE_FLAG_ROBUST);  // watertight: no ray slips between triangles
    return scene;
}

// Float vertices, as the GL oracle uploads them. Returns the geometry's id in the scene.
unsigned RaycastOracle::attach(RTCScene scene, const TriangleMesh& mesh, RTCFilterFunctionN filter, void* user) {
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
std::unique_ptr<CellBoxes> RaycastOracle::attach_cells(RTCScene scene, const CellSet& cells) {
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

const RaycastOracle::Body& RaycastOracle::body_scene(const TriangleMesh& mesh) {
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

}  // namespace visaccess::raycast
