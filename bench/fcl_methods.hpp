#pragma once
// FCL as its users call it (issue 26, item 2): the sweeps of the analysis checked the way a
// robotics user checks them, beside the FCL peer's exact prisms (fcl_peer.hpp):
//   ccd_libccd, ccd_indep   fcl::continuousCollide, translation motion (CCDM_TRANS), conservative
//                           advancement (CCDC_CONSERVATIVE_ADVANCEMENT; CCDC_RAY_SHOOTING is empty
//                           in FCL 0.7 and CCDC_POLYNOMIAL_SOLVER rewrites the models' vertices),
//                           its GJK solver libccd or INDEP; the candidates from a broadphase
//                           manager queried with the swept box
//   moveit_segment          discrete poses every 0.01 of the path (MoveIt's default
//                           longest_valid_segment_fraction) and at its end
//   moveit_resolution       discrete poses every resolution step and at the path's end
//   moveit_octree           as moveit_segment, with the point cloud's cells as one fcl::OcTree
// Every method has its world "as MoveIt builds it": one fcl::CollisionObject per piece in a
// fcl::DynamicAABBTreeCollisionManager; a piece that is a box (8 vertices, 12 triangles, right
// angles) an fcl::Box, any other mesh an fcl::BVHModel<OBBRSS>, octree cells one fcl::Box each
// (or the octree). The moving body is a BVHModel<OBBRSS>, shrunk by the exact check's touch
// margin, so that a resting contact is no collision in any method. The pieces are cut to the
// clip region as the exact check cuts them (a box cut by the workspace stays a box).
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "visaccess/exact/exact_sweep.hpp"
#include "visaccess/exact/query_judge.hpp"
#include "visaccess/oracle/oracle.hpp"

namespace visaccess::bench {

enum class FclUserMethod { ccd_libccd, ccd_indep, moveit_segment, moveit_resolution, moveit_octree };
inline constexpr FclUserMethod fcl_user_methods[] = {FclUserMethod::ccd_libccd, FclUserMethod::ccd_indep,
                                                     FclUserMethod::moveit_segment, FclUserMethod::moveit_resolution,
                                                     FclUserMethod::moveit_octree};
std::string method_key(FclUserMethod m);    // "fcl_ccd_libccd", ...
std::string method_title(FclUserMethod m);  // "FCL ccd, libccd", ...
std::string method_meaning(FclUserMethod m);  // solver, step and broadphase, one line

// MoveIt's default longest_valid_segment_fraction: a discrete pose every 0.01 of the path.
inline constexpr double moveit_segment_fraction = 0.01;

// One world as MoveIt builds it, and the sweep question of exact_sweep.hpp asked of it.
class FclUserWorld {
public:
    FclUserWorld(const std::vector<NamedMesh>& pieces, const CellSet* cells, const Clip& clip, double sphere_detail,
                 bool cells_as_octree);
    ~FclUserWorld();
    FclUserWorld(const FclUserWorld&) = delete;
    FclUserWorld& operator=(const FclUserWorld&) = delete;
    // The body (its frame) at `pose` moved along -direction from t = contact_tolerance to past
    // the workspace; `resolution`: the step of moveit_resolution. `distance`: the t of the
    // contact FCL reports (ccd: its time of contact; discrete: the first colliding pose).
    SweepVerdict sweep(const TriangleMesh& body, const Pose& pose, const Vec3& direction, double contact_tolerance,
                       FclUserMethod method, double resolution);
    std::size_t objects() const;   // collision objects in the manager
    std::size_t boxes() const { return boxes_; }  // of them fcl::Box shapes

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    std::size_t boxes_ = 0;
};

// The analysis on one of these methods: answers 1 when the sweep collides, 0 when free.
class FclUserOracle : public Oracle {
public:
    explicit FclUserOracle(FclUserMethod method);
    ~FclUserOracle() override;
    std::string name() const override { return method_key(method_); }
    bool counts_on_the_grid() const override { return false; }  // sweeps, not pixels: no CPU proof answers for it
    void prepare(const View& view, const Environment& env, double contact_tolerance) override;
    void add_to_environment(const TriangleMesh& mesh_world) override;
    std::uint64_t occluded_samples(const TriangleMesh& body, const Pose& pose, QueryPicture* picture) override;

private:
    FclUserWorld& world(const std::vector<const TriangleMesh*>& meshes);
    FclUserMethod method_;
    std::optional<View> view_;
    Environment env_;
    std::vector<const TriangleMesh*> meshes_;
    double tolerance_ = 0;
    FclUserWorld* current_ = nullptr;
    std::map<std::uint64_t, std::unique_ptr<FclUserWorld>> built_;
};

// An FCL oracle's verdicts against the exact check (continuous prisms), query by query, on the
// queries its own analysis of `world` asks.
struct MethodMisses {
    std::size_t queries = 0, false_accepts = 0, false_rejects = 0;
    std::vector<std::string> where;  // one line per disagreement: the query and what each said
};
MethodMisses misses_against_exact(const World& world, Oracle& oracle);
// The same with a judge of `world` shared between columns (it keeps its verdicts).
MethodMisses misses_against_exact(const World& world, Oracle& oracle, QueryJudge& judge);

}  // namespace visaccess::bench
