#pragma once
// The FCL peer: what a robotics user would do instead of occlusion queries, collision
// checking of the same sweeps against the same world with FCL (engine/exact: planes,
// boxes and meshes as BVH models, octree cells as boxes, FCL's own GJK solver), the
// target's retreat and the gripper's approach each checked continuously or as discrete
// poses. It is an Oracle so that analyse() runs the very same flow on it: a query answers
// 1 when the sweep collides, 0 when it is free. Environments are built once per distinct
// environment and reused, as the GL oracle keeps its buffers.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "visaccess/analysis/analysis.hpp"
#include "visaccess/exact/exact_sweep.hpp"
#include "visaccess/oracle/oracle.hpp"

namespace visaccess::bench {

class FclPeerOracle : public Oracle {
public:
    // Discrete poses every `step` metres; 0: the analysis resolution of each view.
    explicit FclPeerOracle(SweepMethod method, double step = 0.0);
    std::string name() const override;
    bool counts_on_the_grid() const override { return false; }  // sweeps, not pixels: no CPU proof answers for it
    void prepare(const View& view, const Environment& env, double contact_tolerance) override;
    void add_to_environment(const TriangleMesh& mesh_world) override;
    std::uint64_t occluded_samples(const TriangleMesh& body, const Pose& pose, QueryPicture* picture) override;
    std::optional<std::string> last_obstacle() const { return last_obstacle_; }

private:
    ExactEnvironment& environment(const std::vector<const TriangleMesh*>& meshes);
    SweepMethod method_;
    double step_;
    std::optional<View> view_;
    Environment env_;
    std::vector<const TriangleMesh*> meshes_;  // env_'s and those added since prepare()
    double tolerance_ = 0;
    ExactEnvironment* current_ = nullptr;
    std::map<std::uint64_t, std::unique_ptr<ExactEnvironment>> built_;  // by the meshes' and clip's fingerprint
    std::optional<std::string> last_obstacle_;
};

// One query of an analysis, as the oracles were asked it.
struct RecordedQuery {
    QueryId id;
    TriangleMesh body;  // the target, the gripper, or the gripper grown by a clearance step
    Pose pose;
    Vec3 direction;
    bool gripper_test = false;   // its environment holds the target
    std::uint64_t occluded = 0;  // our answer
};

// Every query the analysis of `world` on `oracle` asks, with its answer.
std::vector<RecordedQuery> record_queries(const World& world, Oracle& oracle);

// The exact verdicts beside ours, query by query.
struct VerdictComparison {
    std::size_t queries = 0, agree = 0;
    std::size_t subpixel_misses = 0;  // we say free, exact geometry (continuous) collides
    std::size_t coarse_steps = 0;     // we and the continuous check say blocked, discrete poses miss it
    std::size_t other = 0;            // any other disagreement (each listed)
    std::vector<std::string> details; // one line per disagreement
};
VerdictComparison compare_with_exact(const World& world, const std::vector<RecordedQuery>& queries);

}  // namespace visaccess::bench
