#include "fcl_peer.hpp"

#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace visaccess::bench {
namespace {

std::uint64_t mix(std::uint64_t h, std::uint64_t v) { return (h ^ v) * 0x100000001b3ULL + 0x9e3779b97f4a7c15ULL; }

std::uint64_t bits(double d) {
    std::uint64_t u = 0;
    static_assert(sizeof u == sizeof d);
    std::memcpy(&u, &d, sizeof u);
    return u;
}

// What makes two environments the same FCL world: their meshes, cells and clip region.
std::uint64_t environment_key(const std::vector<const TriangleMesh*>& meshes, const Environment& env) {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (const TriangleMesh* m : meshes) h = mix(h, fingerprint(*m));
    h = mix(h, env.cells ? env.cells->fingerprint : 0);
    for (int k = 0; k < 3; ++k) h = mix(mix(h, bits(env.clip.workspace.min[k])), bits(env.clip.workspace.max[k]));
    if (env.clip.sphere_centre)
        for (int k = 0; k < 3; ++k) h = mix(h, bits((*env.clip.sphere_centre)[k]));
    return mix(h, bits(env.clip.sphere_radius));
}

}  // namespace

FclPeerOracle::FclPeerOracle(SweepMethod method, double step) : method_(method), step_(step) {}

std::string FclPeerOracle::name() const {
    return method_ == SweepMethod::continuous ? "fcl-continuous" : "fcl-discrete";
}

ExactEnvironment& FclPeerOracle::environment(const std::vector<const TriangleMesh*>& meshes) {
    const std::uint64_t key = environment_key(meshes, env_);
    auto& slot = built_[key];
    if (!slot) {
        std::vector<NamedMesh> pieces;
        for (std::size_t i = 0; i < meshes.size(); ++i) pieces.push_back({"environment[" + std::to_string(i) + "]", meshes[i]});
        const CellSet* cells = env_.cells && !env_.cells->empty() ? env_.cells : nullptr;
        slot = std::make_unique<ExactEnvironment>(pieces, cells, env_.clip, view_->resolution() / 8);
    }
    return *slot;
}

void FclPeerOracle::prepare(const View& view, const Environment& env, double contact_tolerance) {
    view_ = view;
    env_ = env;
    meshes_ = env.meshes;
    tolerance_ = contact_tolerance;
    current_ = &environment(meshes_);
}

void FclPeerOracle::add_to_environment(const TriangleMesh& mesh_world) {
    if (!current_) throw OracleFailure("the FCL peer was given a mesh before prepare()");
    meshes_.push_back(&mesh_world);
    current_ = &environment(meshes_);
}

std::uint64_t FclPeerOracle::occluded_samples(const TriangleMesh& body, const Pose& pose, QueryPicture* picture) {
    if (!current_) throw OracleFailure("the FCL peer was queried without prepare()");
    if (picture) throw OracleFailure("the FCL peer draws no pictures");
    const double step = step_ > 0 ? step_ : view_->resolution();
    const SweepVerdict v = current_->sweep(body, pose, view_->forward(), tolerance_, method_, step);
    last_obstacle_ = v.collides ? std::optional(v.obstacle) : std::nullopt;
    return v.collides ? 1 : 0;
}

std::vector<RecordedQuery> record_queries(const World& world, Oracle& oracle) {
    const Object& target = world.target_object();
    std::vector<RecordedQuery> out;
    AnalysisOptions options;
    options.observer = [&](const QueryId& id, const View& view, std::uint64_t occluded, const QueryPicture*) {
        RecordedQuery q;
        q.id = id;
        q.direction = view.forward();
        q.occluded = occluded;
        if (id.body == "object") {
            q.body = *id.query.body;  // the target as the analysis tests it (side_tolerance)
            q.pose = target.pose;
        } else {
            const AccessInstance* access = nullptr;
            for (const AccessInstance& a : target.access)
                if (a.name == id.direction) access = &a;
            if (!access || !id.sample) throw std::logic_error("a gripper query of no access sample");
            const ContactSample& s = access->samples.at(*id.sample);
            // As the analysis places it: moved back by a quality step's stand-off, grown by a clearance step.
            q.body = *id.query.body;
            q.pose = gripper_pose(s.point - id.stand_off * access->direction, access->direction, s.closing);
            q.gripper_test = true;
        }
        out.push_back(q);
    };
    analyse(world, oracle, options);
    return out;
}

VerdictComparison compare_with_exact(const World& world, const std::vector<RecordedQuery>& queries) {
    const auto object_env = exact_object_environment(world), gripper_env = exact_gripper_environment(world);
    VerdictComparison c;
    const double tol = world.settings.contact_tolerance, step = world.settings.resolution;
    for (const RecordedQuery& q : queries) {
        ExactEnvironment& env = q.gripper_test ? *gripper_env : *object_env;
        const SweepVerdict cont = env.sweep(q.body, q.pose, q.direction, tol, SweepMethod::continuous, step);
        const SweepVerdict disc = env.sweep(q.body, q.pose, q.direction, tol, SweepMethod::discrete, step);
        const bool ours = q.occluded > 0;
        ++c.queries;
        if (ours == cont.collides && ours == disc.collides) {
            ++c.agree;
            continue;
        }
        std::string kind;
        if (!ours && cont.collides) ++c.subpixel_misses, kind = "sub-pixel miss of ours";
        else if (ours && cont.collides && !disc.collides) ++c.coarse_steps, kind = "discrete step too coarse";
        else ++c.other, kind = "other";
        std::string what = q.id.direction + " " + q.id.body + (q.id.sample ? " s" + std::to_string(*q.id.sample) : "");
        char step_text[64] = "";
        if (q.id.stand_off > 0) std::snprintf(step_text, sizeof step_text, " back %.2f mm", q.id.stand_off * 1e3);
        if (q.id.grown > 0) std::snprintf(step_text, sizeof step_text, " grown %.2f mm", q.id.grown * 1e3);
        what += step_text;
        c.details.push_back(what + ": ours " + std::to_string(q.occluded) + " samples, FCL continuous " +
                            (cont.collides ? "collides (" + cont.obstacle + ")" : "free") + ", discrete " +
                            (disc.collides ? "collides (" + disc.obstacle + ")" : "free") + ": " + kind);
    }
    return c;
}

}  // namespace visaccess::bench
