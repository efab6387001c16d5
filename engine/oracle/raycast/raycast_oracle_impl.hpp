#pragma once
// The ray caster's class, shared by its files: set-up, BVHs, queries, conservative mode.
#include <tbb/task_arena.h>

#include <cstdint>
#include <deque>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "visaccess/oracle/cell_selection.hpp"
#include "visaccess/oracle/conservative_environment.hpp"
#include "visaccess/oracle/oracle.hpp"
#include "visaccess/oracle/raycast/raycast_embree.hpp"

namespace visaccess::raycast {

constexpr float kNoHit = std::numeric_limits<float>::infinity();

class RaycastOracle final : public Oracle {
public:
    explicit RaycastOracle(unsigned threads);

    std::string name() const override { return "raycast"; }
    std::string renderer() const override { return "Embree ray caster"; }

    RenderedFrame render(const ShadedScene& shaded, const PerspectiveCamera& camera) override;
    void set_conservative(bool on) override { conservative_next_ = on; }

    // raycast_scenes.cpp
    void prepare(const View& view, const Environment& env, double contact_tolerance) override;
    void add_to_environment(const TriangleMesh& mesh_world) override;

    // raycast_queries.cpp
    std::uint64_t occluded_samples(const TriangleMesh& body, const Pose& pose, QueryPicture* picture) override;
    std::vector<std::uint64_t> batch_occluded_samples(std::span<const BodyQuery> queries) override;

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

    // The conservative environment: per pixel of the view's region, the least near bound of
    // the environment's triangles there (+inf where none touches).
    struct ConservativeDepth {
        PixelRect region;
        std::vector<float> depth;
        explicit ConservativeDepth(const PixelRect& r)
            : region(r), depth(static_cast<std::size_t>(r.area()), kNoHit) {}
        float& at(int x, int y) { return depth[static_cast<std::size_t>(y - region.y0) * region.width() + (x - region.x0)]; }
        void add(const View& view, const TriangleMesh& mesh);  // raycast_conservative.cpp
    };

    // One environment's BVH, built once and used by every view and pass of it: a view's rays
    // are cast in world coordinates and the clip region is part of the key, so nothing in it
    // depends on the direction.
    struct EnvScene {
        std::uint64_t key = 0;
        SceneHandle scene;
        std::unique_ptr<CellBoxes> cells;  // its user geometry reads them
        std::vector<std::unique_ptr<SwitchableMesh>> switchable;
    };

    // raycast_scenes.cpp
    EnvScene& environment_scene(const Environment& env);
    void forget_scene(const EnvScene& e);
    void require_prepared() const;
    SceneHandle new_scene();
    unsigned attach(RTCScene scene, const TriangleMesh& mesh, RTCFilterFunctionN filter, void* user);
    std::unique_ptr<CellBoxes> attach_cells(RTCScene scene, const CellSet& cells);
    const Body& body_scene(const TriangleMesh& mesh);

    // raycast_queries.cpp
    void body_layers(const Body& b, const BodyFrame& frame, const Vec3& origin, std::vector<Hit>& hits) const;
    std::uint32_t occluded_layers(const std::vector<Hit>& hits, float env) const;
    PixelRect checked_footprint(const Body& b, const Pose& pose) const;
    void forget_depths();
    void allocate_tiles(const PixelRect& rect);
    float& depth_slot(int x, int y);
    float cast_environment(const Vec3& origin) const;
    float environment_depth(int x, int y, const Vec3& origin, std::uint64_t& rays);
    template <class Row>
    std::uint64_t for_rows(const PixelRect& rect, Row&& row);

    // raycast_conservative.cpp
    const TriangleMesh& cut(const TriangleMesh& mesh);
    std::uint64_t conservative_samples(const TriangleMesh& body, const Pose& pose, QueryPicture* picture);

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

}  // namespace visaccess::raycast
