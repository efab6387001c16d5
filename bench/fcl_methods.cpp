#include "fcl_methods.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/continuous_collision.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <unordered_map>

#include "visaccess/analysis/analysis.hpp"
#include "visaccess/core/pose.hpp"
#include "visaccess/exact/query_judge.hpp"
#include "visaccess/world/clip_geometry.hpp"

namespace visaccess::bench {
namespace {

using Bvh = fcl::BVHModel<fcl::OBBRSSd>;

std::shared_ptr<Bvh> build_bvh(const TriangleMesh& mesh) {
    auto bvh = std::make_shared<Bvh>();
    bvh->beginModel(static_cast<int>(mesh.triangles.size()), static_cast<int>(mesh.vertices.size()));
    for (const auto& t : mesh.triangles) bvh->addTriangle(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
    bvh->endModel();
    return bvh;
}

// A mesh that is a box, as fcl::Box and its pose: 8 distinct vertices, 12 triangles, three
// mutually orthogonal edges from one corner spanning all eight.
std::optional<std::pair<Vec3, Pose>> as_box(const TriangleMesh& mesh) {
    if (mesh.triangles.size() != 12) return std::nullopt;
    std::vector<Vec3> v;
    for (const Vec3& p : mesh.vertices)
        if (std::none_of(v.begin(), v.end(), [&](const Vec3& q) { return (q - p).norm() < 1e-12; })) v.push_back(p);
    if (v.size() != 8) return std::nullopt;
    std::vector<Vec3> e;
    for (std::size_t i = 1; i < 8; ++i) e.push_back(v[i] - v[0]);
    std::sort(e.begin(), e.end(), [](const Vec3& a, const Vec3& b) { return a.norm() < b.norm(); });
    const double scale = e.back().norm();
    if (scale == 0.0) return std::nullopt;
    for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j)
            if (std::abs(e[i].dot(e[j])) > 1e-9 * scale * scale) return std::nullopt;
    for (const Vec3& p : v) {
        const Vec3 d = p - v[0];
        bool corner = false;
        for (int m = 0; m < 8 && !corner; ++m) {
            Vec3 c = Vec3::Zero();
            for (int k = 0; k < 3; ++k)
                if (m & (1 << k)) c += e[k];
            corner = (c - d).norm() < 1e-9 * scale;
        }
        if (!corner) return std::nullopt;
    }
    Eigen::Matrix3d r;
    for (int k = 0; k < 3; ++k) r.col(k) = e[k].normalized();
    if (r.determinant() < 0) r.col(2) = -r.col(2);
    Pose pose = Pose::Identity();
    pose.linear() = r;
    pose.translation() = v[0] + 0.5 * (e[0] + e[1] + e[2]);
    return std::make_pair(Vec3(e[0].norm(), e[1].norm(), e[2].norm()), pose);
}

Pose moved(const Pose& pose, const Vec3& direction, double t) {
    Pose p = pose;
    p.translation() -= t * direction;
    return p;
}

// What the broadphase callbacks share: the body, and the piece of the first collision.
struct PairQuery {
    const fcl::CollisionObjectd* body = nullptr;
    fcl::CollisionRequestd request;  // MoveIt's: the defaults (libccd GJK), one contact
    bool collect = false;             // ccd: gather the broadphase's candidates, test nothing
    std::vector<std::size_t> candidates;
    std::optional<std::size_t> hit;
};

std::size_t piece_of(const fcl::CollisionObjectd* a, const fcl::CollisionObjectd* b, const PairQuery& q) {
    const fcl::CollisionObjectd* other = a == q.body ? b : a;
    return *static_cast<const std::size_t*>(other->getUserData());
}

bool on_pair(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data) {
    auto& q = *static_cast<PairQuery*>(data);
    if (q.hit) return true;
    if (q.collect) {
        q.candidates.push_back(piece_of(a, b, q));
        return false;
    }
    fcl::CollisionResultd result;
    if (fcl::collide(a, b, q.request, result) > 0) q.hit = piece_of(a, b, q);
    return q.hit.has_value();
}

}  // namespace

namespace {

// Each method's key, title and meaning, in one place (indexed by FclUserMethod).
struct MethodText {
    FclUserMethod method;
    const char *key, *title, *meaning;
};
#define VISACCESS_FCL_WORLD "; world: DynamicAABBTreeCollisionManager, boxes as fcl::Box, meshes as BVHModel<OBBRSS>"
constexpr MethodText method_texts[] = {
    {FclUserMethod::ccd_libccd, "fcl_ccd_libccd", "FCL ccd, libccd",
     "fcl::continuousCollide, TranslationMotion (CCDM_TRANS), CCDC_CONSERVATIVE_ADVANCEMENT, GST_LIBCCD, "
     "against the broadphase's candidates for the swept box" VISACCESS_FCL_WORLD ", cells as fcl::Box"},
    {FclUserMethod::ccd_indep, "fcl_ccd_indep", "FCL ccd, INDEP",
     "fcl::continuousCollide, TranslationMotion (CCDM_TRANS), CCDC_CONSERVATIVE_ADVANCEMENT, GST_INDEP, "
     "against the broadphase's candidates for the swept box" VISACCESS_FCL_WORLD ", cells as fcl::Box"},
    {FclUserMethod::moveit_segment, "fcl_moveit_segment", "FCL MoveIt 1%",
     "fcl::collide through the manager at poses every 0.01 of the path (MoveIt's default "
     "longest_valid_segment_fraction) and at its end, first collision stops" VISACCESS_FCL_WORLD ", cells as fcl::Box"},
    {FclUserMethod::moveit_resolution, "fcl_moveit_resolution", "FCL MoveIt, resolution",
     "fcl::collide through the manager at poses every resolution step and at the path's end, first "
     "collision stops" VISACCESS_FCL_WORLD ", cells as fcl::Box"},
    {FclUserMethod::moveit_octree, "fcl_moveit_octree", "FCL MoveIt 1%, OcTree",
     "as MoveIt 1%, the cells as one fcl::OcTree (an octomap::OcTree at the finest cell edge, each cell's "
     "voxels occupied), as MoveIt's occupancy map" VISACCESS_FCL_WORLD},
};
#undef VISACCESS_FCL_WORLD

const MethodText& text_of(FclUserMethod m) {
    for (const MethodText& t : method_texts)
        if (t.method == m) return t;
    return method_texts[0];  // unreachable: every method has its row
}

}  // namespace

std::string method_key(FclUserMethod m) { return text_of(m).key; }
std::string method_title(FclUserMethod m) { return text_of(m).title; }
std::string method_meaning(FclUserMethod m) { return text_of(m).meaning; }

struct FclUserWorld::Impl {
    std::vector<std::shared_ptr<fcl::CollisionGeometryd>> geometry;
    std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
    std::vector<std::string> names;
    std::vector<std::size_t> ids;  // user data of each object: its index in names
    fcl::DynamicAABBTreeCollisionManagerd manager;
    AlignedBox workspace;
    struct Body {
        std::shared_ptr<Bvh> bvh;
        AlignedBox bounds;
    };
    std::unordered_map<std::uint64_t, Body> bodies;  // by fingerprint()

    void add(const std::string& name, std::shared_ptr<fcl::CollisionGeometryd> g, const Pose& pose) {
        geometry.push_back(g);
        objects.push_back(std::make_unique<fcl::CollisionObjectd>(g, pose));
        names.push_back(name);
    }
};

FclUserWorld::FclUserWorld(const std::vector<NamedMesh>& pieces, const CellSet* cells, const Clip& clip,
                           double sphere_detail, bool cells_as_octree)
    : impl_(std::make_unique<Impl>()) {
    Impl& w = *impl_;
    w.workspace = clip.workspace;
    for (const NamedMesh& p : pieces) {
        const TriangleMesh cut = clip_to_region(*p.mesh, clip, sphere_detail);
        if (cut.triangles.empty()) continue;
        if (const auto box = as_box(cut)) {
            w.add(p.name, std::make_shared<fcl::Boxd>(box->first), box->second);
            ++boxes_;
        } else {
            w.add(p.name, build_bvh(cut), Pose::Identity());
        }
    }
    if (cells && !cells->empty()) {
        if (cells_as_octree) {
            double res = std::numeric_limits<double>::infinity();
            for (const Cell& c : cells->cells) res = std::min(res, c.edge);
            auto tree = std::make_shared<octomap::OcTree>(res);
            for (const Cell& c : cells->cells) {
                AlignedBox b;
                b.extend(c.centre - Vec3::Constant(0.5 * c.edge));
                b.extend(c.centre + Vec3::Constant(0.5 * c.edge));
                b = clip_box_to_workspace(b, clip);
                if (b.empty()) continue;
                const int n = std::max(1, static_cast<int>(std::lround(c.edge / res)));
                for (int i = 0; i < n; ++i)
                    for (int j = 0; j < n; ++j)
                        for (int k = 0; k < n; ++k) {
                            const Vec3 v = c.centre - Vec3::Constant(0.5 * c.edge) + res * Vec3(i + 0.5, j + 0.5, k + 0.5);
                            if ((v.array() < b.min.array()).any() || (v.array() > b.max.array()).any()) continue;
                            tree->updateNode(octomap::point3d(float(v.x()), float(v.y()), float(v.z())), true);
                        }
            }
            w.add("cell", std::make_shared<fcl::OcTreed>(std::shared_ptr<const octomap::OcTree>(tree)), Pose::Identity());
        } else {
            for (const Cell& c : cells->cells) {
                AlignedBox b;
                b.extend(c.centre - Vec3::Constant(0.5 * c.edge));
                b.extend(c.centre + Vec3::Constant(0.5 * c.edge));
                b = clip_box_to_workspace(b, clip);
                if (b.empty()) continue;
                Pose pose = Pose::Identity();
                pose.translation() = b.centre();
                w.add("cell", std::make_shared<fcl::Boxd>(Vec3(b.max - b.min)), pose);
                ++boxes_;
            }
        }
    }
    w.ids.resize(w.objects.size());
    std::vector<fcl::CollisionObjectd*> all;
    for (std::size_t i = 0; i < w.objects.size(); ++i) {
        w.ids[i] = i;
        w.objects[i]->setUserData(&w.ids[i]);
        w.objects[i]->computeAABB();
        all.push_back(w.objects[i].get());
    }
    w.manager.registerObjects(all);
    w.manager.setup();
}

FclUserWorld::~FclUserWorld() = default;

std::size_t FclUserWorld::objects() const { return impl_->objects.size(); }

SweepVerdict FclUserWorld::sweep(const TriangleMesh& body, const Pose& pose, const Vec3& direction,
                                 double contact_tolerance, FclUserMethod method, double resolution) {
    Impl& w = *impl_;
    SweepVerdict verdict;
    if (body.triangles.empty() || w.objects.empty()) return verdict;
    auto [it, inserted] = w.bodies.try_emplace(fingerprint(body));
    if (inserted) {
        const TriangleMesh shrunk = shrink_body(body, ExactEnvironment::touch_margin);
        it->second.bvh = build_bvh(shrunk);
        it->second.bounds = shrunk.bounds();
    }
    const Impl::Body& b = it->second;
    // The path of exact_sweep.hpp: from the tolerance until the body is wholly past the workspace.
    AlignedBox placed;
    for (const Vec3& c : b.bounds.corners()) placed.extend(pose * c);
    double ws_near = std::numeric_limits<double>::infinity(), body_far = -ws_near;
    for (const Vec3& c : w.workspace.corners()) ws_near = std::min(ws_near, c.dot(direction));
    for (const Vec3& c : placed.corners()) body_far = std::max(body_far, c.dot(direction));
    const double t0 = contact_tolerance, t_end = std::max(t0, body_far - ws_near + 1e-3);

    fcl::CollisionObjectd body_object(b.bvh, moved(pose, direction, t0));
    PairQuery q;
    q.body = &body_object;
    if (method == FclUserMethod::ccd_libccd || method == FclUserMethod::ccd_indep) {
        // The broadphase's candidates: the pieces whose boxes meet the swept box.
        AlignedBox swept = placed;
        for (const Vec3& c : placed.corners()) swept.extend(c - t_end * direction);
        fcl::CollisionObjectd sweep_box(std::make_shared<fcl::Boxd>(Vec3(swept.max - swept.min)),
                                        make_pose(swept.centre(), Eigen::Quaterniond::Identity()));
        sweep_box.computeAABB();
        q.body = &sweep_box;
        q.collect = true;
        w.manager.collide(&sweep_box, &q, on_pair);
        std::sort(q.candidates.begin(), q.candidates.end());
        fcl::ContinuousCollisionRequestd request;
        request.ccd_motion_type = fcl::CCDM_TRANS;
        request.ccd_solver_type = fcl::CCDC_CONSERVATIVE_ADVANCEMENT;
        request.gjk_solver_type = method == FclUserMethod::ccd_libccd ? fcl::GST_LIBCCD : fcl::GST_INDEP;
        const Pose begin = moved(pose, direction, t0), end = moved(pose, direction, t_end);
        for (const std::size_t i : q.candidates) {
            const fcl::CollisionObjectd& o = *w.objects[i];
            fcl::ContinuousCollisionResultd result;
            fcl::continuousCollide(b.bvh.get(), begin, end, o.collisionGeometry().get(), o.getTransform(),
                                   o.getTransform(), request, result);
            if (result.is_collide) {
                verdict.collides = true;
                verdict.obstacle = w.names[i];
                verdict.distance = t0 + result.time_of_contact * (t_end - t0);
                return verdict;
            }
        }
        return verdict;
    }
    const double step = method == FclUserMethod::moveit_resolution ? resolution : moveit_segment_fraction * (t_end - t0);
    if (!(step > 0)) throw std::logic_error("an FCL discrete method without a step");
    for (double k = 0;; ++k) {
        const double t = std::min(t_end, t0 + k * step);
        body_object.setTransform(moved(pose, direction, t));
        body_object.computeAABB();
        w.manager.collide(&body_object, &q, on_pair);
        if (q.hit) {
            verdict.collides = true;
            verdict.obstacle = w.names[*q.hit];
            verdict.distance = t;
            return verdict;
        }
        if (t >= t_end) break;
    }
    return verdict;
}

FclUserOracle::FclUserOracle(FclUserMethod method) : method_(method) {}
FclUserOracle::~FclUserOracle() = default;

FclUserWorld& FclUserOracle::world(const std::vector<const TriangleMesh*>& meshes) {
    auto& slot = built_[environment_fingerprint(meshes, env_.cells, env_.clip)];
    if (!slot) {
        std::vector<NamedMesh> pieces;
        for (std::size_t i = 0; i < meshes.size(); ++i) pieces.push_back({"environment[" + std::to_string(i) + "]", meshes[i]});
        slot = std::make_unique<FclUserWorld>(pieces, env_.cells, env_.clip, view_->resolution() / 8,
                                              method_ == FclUserMethod::moveit_octree);
    }
    return *slot;
}

void FclUserOracle::prepare(const View& view, const Environment& env, double contact_tolerance) {
    view_ = view;
    env_ = env;
    meshes_ = env.meshes;
    tolerance_ = contact_tolerance;
    current_ = &world(meshes_);
}

void FclUserOracle::add_to_environment(const TriangleMesh& mesh_world) {
    if (!current_) throw OracleFailure("the " + name() + " oracle was given a mesh before prepare()");
    meshes_.push_back(&mesh_world);
    current_ = &world(meshes_);
}

std::uint64_t FclUserOracle::occluded_samples(const TriangleMesh& body, const Pose& pose, QueryPicture* picture) {
    if (!current_) throw OracleFailure("the " + name() + " oracle was queried without prepare()");
    if (picture) throw OracleFailure("the " + name() + " oracle draws no pictures");
    return current_->sweep(body, pose, view_->forward(), tolerance_, method_, view_->resolution()).collides ? 1 : 0;
}

MethodMisses misses_against_exact(const World& world, Oracle& oracle) {
    QueryJudge judge(world, SweepMethod::continuous);
    return misses_against_exact(world, oracle, judge);
}

MethodMisses misses_against_exact(const World& world, Oracle& oracle, QueryJudge& judge) {
    MethodMisses m;
    AnalysisOptions options;
    options.observer = [&](const QueryId& id, const View&, std::uint64_t occluded, const QueryPicture*) {
        const SweepVerdict& exact = judge.verdict(id);
        const ExactAgreement a = judge_query(occluded, exact);
        ++m.queries;
        if (a == ExactAgreement::agree) return;
        (a == ExactAgreement::false_accept ? m.false_accepts : m.false_rejects)++;
        std::string what = id.direction + " " + id.body + (id.sample ? " s" + std::to_string(*id.sample) : "");
        char step[64] = "";
        if (id.stand_off > 0) std::snprintf(step, sizeof step, " back %.2f mm", id.stand_off * 1e3);
        if (id.grown > 0) std::snprintf(step, sizeof step, " grown %.2f mm", id.grown * 1e3);
        m.where.push_back(what + step + (a == ExactAgreement::false_accept ? ": missed (exact: blocked by " + exact.obstacle + ")"
                                                                           : ": false reject (exact: free)"));
    };
    analyse(world, oracle, options);
    return m;
}

}  // namespace visaccess::bench
