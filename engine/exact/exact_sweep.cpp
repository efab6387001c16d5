#include "visaccess/exact/exact_sweep.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "visaccess/world/clip_geometry.hpp"

namespace visaccess {
namespace {

using Bvh = fcl::BVHModel<fcl::OBBRSSd>;

std::shared_ptr<Bvh> build_bvh(const TriangleMesh& mesh) {
    auto bvh = std::make_shared<Bvh>();
    bvh->beginModel(static_cast<int>(mesh.triangles.size()), static_cast<int>(mesh.vertices.size()));
    for (const auto& t : mesh.triangles)
        bvh->addTriangle(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
    bvh->endModel();
    return bvh;
}

Pose moved(const Pose& pose, const Vec3& direction, double t) {
    Pose p = pose;
    p.translation() -= t * direction;
    return p;
}

// The t in [lo, hi] for which box `b` moved by -t * d overlaps box `p` (slab by slab).
std::pair<double, double> overlap_interval(const AlignedBox& b, const AlignedBox& p, const Vec3& d, double lo,
                                           double hi) {
    for (int k = 0; k < 3 && lo <= hi; ++k) {
        // Overlap on axis k: b.min - t d <= p.max and b.max - t d >= p.min.
        if (d[k] == 0.0) {
            if (b.min[k] > p.max[k] || b.max[k] < p.min[k]) return {1, 0};
            continue;
        }
        double t1 = (b.min[k] - p.max[k]) / d[k], t2 = (b.max[k] - p.min[k]) / d[k];
        if (t1 > t2) std::swap(t1, t2);
        lo = std::max(lo, t1);
        hi = std::min(hi, t2);
    }
    return {lo, hi};
}

}  // namespace

struct ExactEnvironment::Model {
    std::shared_ptr<Bvh> bvh;
    AlignedBox bounds;    // world frame for pieces, body frame for bodies
    TriangleMesh shrunk;  // bodies only: the shrunk body, its frame
};

namespace {

// Does any back face, swept from t = a to t = b, meet the piece? Each swept triangle is a
// convex prism (the triangle and its translate), tested solid against the piece's
// triangles by FCL's own GJK.
bool prisms_meet(const std::vector<std::array<Vec3, 3>>& back_faces, double a, double b, const Vec3& d,
                 const Bvh& piece) {
    static const auto faces = std::make_shared<const std::vector<int>>(
        std::vector<int>{3, 0, 2, 1, 3, 3, 4, 5, 4, 0, 1, 4, 3, 4, 1, 2, 5, 4, 4, 2, 0, 3, 5});
    fcl::CollisionRequestd request;
    request.gjk_solver_type = fcl::GST_INDEP;
    for (const auto& f : back_faces) {
        auto v = std::make_shared<std::vector<Vec3>>(std::vector<Vec3>{f[0] - a * d, f[1] - a * d, f[2] - a * d,
                                                                       f[0] - b * d, f[1] - b * d, f[2] - b * d});
        const fcl::Convexd prism(v, 5, faces);
        fcl::CollisionResultd result;
        if (fcl::collide(&prism, fcl::Transform3d::Identity(), &piece, fcl::Transform3d::Identity(), request,
                         result))
            return true;
    }
    return false;
}

}  // namespace

TriangleMesh shrink_body(const TriangleMesh& body, double margin) {
    std::vector<std::vector<Vec3>> normals(body.vertices.size());
    for (const auto& t : body.triangles) {
        const Vec3 n = (body.vertices[t[1]] - body.vertices[t[0]]).cross(body.vertices[t[2]] - body.vertices[t[0]]);
        if (n.norm() == 0.0) continue;
        const Vec3 u = n.normalized();
        for (const std::uint32_t v : t) {
            auto& list = normals[v];
            if (std::none_of(list.begin(), list.end(), [&](const Vec3& m) { return (m - u).norm() < 1e-9; }))
                list.push_back(u);
        }
    }
    TriangleMesh out = body;
    for (std::size_t i = 0; i < out.vertices.size(); ++i) {
        // Least squares for n_k . offset = -margin over the distinct face normals, by the
        // pseudo-inverse: exact where the faces allow it (flat, edges, box corners).
        Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
        Vec3 b = Vec3::Zero();
        for (const Vec3& n : normals[i]) {
            a += n * n.transpose();
            b -= margin * n;
        }
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(a);
        const double largest = eig.eigenvalues().maxCoeff();
        Vec3 offset = Vec3::Zero();
        for (int k = 0; k < 3; ++k) {
            const double l = eig.eigenvalues()[k];
            if (l > 1e-6 * largest && l > 0) offset += eig.eigenvectors().col(k) * (eig.eigenvectors().col(k).dot(b) / l);
        }
        out.vertices[i] += offset;
    }
    return out;
}

ExactEnvironment::ExactEnvironment(const std::vector<NamedMesh>& pieces, const CellSet* cells, const Clip& clip,
                                   double sphere_detail)
    : clip_(clip) {
    const auto add = [&](const std::string& name, const TriangleMesh& mesh) {
        const TriangleMesh cut = clip_to_region(mesh, clip, sphere_detail);
        if (cut.triangles.empty()) return;
        auto m = std::make_unique<Model>();
        m->bvh = build_bvh(cut);
        m->bounds = cut.bounds();
        names_.push_back(name);
        pieces_.push_back(std::move(m));
    };
    for (const NamedMesh& p : pieces) add(p.name, *p.mesh);
    if (cells && !cells->empty()) {
        TriangleMesh all;
        for (const Cell& c : cells->cells) {
            AlignedBox b;
            b.extend(c.centre - Vec3::Constant(0.5 * c.edge));
            b.extend(c.centre + Vec3::Constant(0.5 * c.edge));
            b = clip_box_to_workspace(b, clip);
            if (!b.empty()) all.append(make_box(b.max - b.min, b.centre()));
        }
        add("cell", all);
    }
}

ExactEnvironment::~ExactEnvironment() = default;

const ExactEnvironment::Model& ExactEnvironment::body_model(const TriangleMesh& body) {
    auto [it, inserted] = bodies_.try_emplace(fingerprint(body));
    if (inserted) {
        const TriangleMesh shrunk = shrink_body(body, touch_margin);
        it->second = std::make_unique<Model>();
        it->second->bvh = build_bvh(shrunk);
        it->second->bounds = shrunk.bounds();
        it->second->shrunk = shrunk;
    }
    return *it->second;
}

SweepVerdict ExactEnvironment::sweep(const TriangleMesh& body, const Pose& pose, const Vec3& direction,
                                     double contact_tolerance, SweepMethod method, double step) {
    SweepVerdict verdict;
    if (body.triangles.empty() || pieces_.empty()) return verdict;
    const Model& b = body_model(body);
    AlignedBox placed;  // the body's box at the pose, world frame
    for (const Vec3& c : b.bounds.corners()) placed.extend(pose * c);
    // T: the body's farthest point along d passes the workspace's nearest.
    double ws_near = std::numeric_limits<double>::infinity(), body_far = -ws_near;
    for (const Vec3& c : clip_.workspace.corners()) ws_near = std::min(ws_near, c.dot(direction));
    for (const Vec3& c : placed.corners()) body_far = std::max(body_far, c.dot(direction));
    const double t0 = contact_tolerance, t_end = std::max(t0, body_far - ws_near + 1e-3);

    std::vector<std::array<Vec3, 3>> back_faces;
    if (method == SweepMethod::continuous)
        for (const auto& t : b.shrunk.triangles) {
            const std::array<Vec3, 3> w{pose * b.shrunk.vertices[t[0]], pose * b.shrunk.vertices[t[1]],
                                        pose * b.shrunk.vertices[t[2]]};
            if ((w[1] - w[0]).cross(w[2] - w[0]).dot(direction) > 0) back_faces.push_back(w);
        }
    double first = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < pieces_.size(); ++i) {
        const Model& piece = *pieces_[i];
        const auto [lo, hi] = overlap_interval(placed, piece.bounds, direction, t0, t_end);
        if (lo > hi || lo >= first) continue;
        std::optional<double> hit;
        if (method == SweepMethod::continuous) {
            if (prisms_meet(back_faces, lo, hi, direction, *piece.bvh)) {
                // Bisection to the least t at which a back face meets the piece, to 10 um.
                double a = lo, z = hi;
                while (z - a > 1e-5) {
                    const double mid = 0.5 * (a + z);
                    if (prisms_meet(back_faces, a, mid, direction, *piece.bvh)) z = mid;
                    else a = mid;
                }
                hit = a;
            }
        } else {
            // Poses on one grid of t from t0, the same for every piece, and the interval's end.
            const double k0 = std::ceil((lo - t0) / step);
            for (double k = std::max(0.0, k0);; ++k) {
                const double t = std::min(hi, t0 + k * step);
                if (t >= first) break;
                fcl::CollisionRequestd request;
                request.gjk_solver_type = fcl::GST_INDEP;
                fcl::CollisionResultd result;
                fcl::collide(b.bvh.get(), moved(pose, direction, t), piece.bvh.get(), fcl::Transform3d::Identity(),
                             request, result);
                if (result.isCollision()) {
                    hit = t;
                    break;
                }
                if (t >= hi) break;
            }
        }
        if (hit && *hit < first) {
            first = *hit;
            verdict.collides = true;
            verdict.obstacle = names_[i];
            verdict.distance = *hit;
        }
    }
    return verdict;
}

static std::unique_ptr<ExactEnvironment> exact_environment(const World& world, bool with_target) {
    std::vector<NamedMesh> pieces;
    for (std::size_t i = 0; i < world.planes.size(); ++i) pieces.push_back({"planes[" + std::to_string(i) + "]", &world.planes[i]});
    for (std::size_t i = 0; i < world.obstacles.size(); ++i)
        pieces.push_back({"obstacles[" + std::to_string(i) + "]", &world.obstacles[i]});
    for (std::size_t i = 0; i < world.objects.size(); ++i)
        if (i != world.target || with_target) pieces.push_back({world.objects[i].id, &world.objects[i].world});
    const CellSet* cells = world.cells && !world.cells->empty() ? &*world.cells : nullptr;
    return std::make_unique<ExactEnvironment>(pieces, cells, world_clip(world), world.settings.resolution / 8);
}

std::unique_ptr<ExactEnvironment> exact_object_environment(const World& world) { return exact_environment(world, false); }
std::unique_ptr<ExactEnvironment> exact_gripper_environment(const World& world) { return exact_environment(world, true); }

}  // namespace visaccess
