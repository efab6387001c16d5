#include "visaccess/world/world.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace visaccess {

// A tiny slack keeps an exact multiple (0.6 m / 0.5 mm) from gaining a pixel to rounding.
double grid_cells(double extent, double resolution) { return std::max(1.0, std::ceil(extent / resolution - 1e-9)); }

double max_grid_edge(const AlignedBox& workspace, double resolution) {
    return grid_cells((workspace.max - workspace.min).norm(), resolution);
}

std::optional<std::string> grid_defect(const AlignedBox& workspace, double resolution) {
    char text[200];
    const double smallest_edge = (workspace.max - workspace.min).minCoeff();
    if (resolution > smallest_edge) {
        std::snprintf(text, sizeof text, "resolution %g m is larger than the workspace: the limit is its smallest edge, %g m",
                      resolution, smallest_edge);
        return text;
    }
    const double edge = max_grid_edge(workspace, resolution);
    if (edge > max_grid_pixels) {
        std::snprintf(text, sizeof text, "resolution %g m over this workspace needs up to %.4g pixels per edge; the limit is %d",
                      resolution, edge, max_grid_pixels);
        return text;
    }
    return std::nullopt;
}

Clip world_clip(const World& world) {
    Clip clip;
    clip.workspace = world.workspace;
    if (world.settings.locality_radius) {
        clip.sphere_centre = world.target_object().centre;
        clip.sphere_radius = *world.settings.locality_radius;
    }
    return clip;
}

std::uint64_t environment_fingerprint(std::span<const TriangleMesh* const> meshes, const CellSet* cells, const Clip& clip) {
    // FNV-1a over 64-bit words with a shift per word: the meshes' fingerprints are digests already.
    std::uint64_t h = 1469598103934665603ull;
    const auto mix = [&h](std::uint64_t w) { h = (h ^ w) * 1099511628211ull; h ^= h >> 29; };
    const auto mix_double = [&](double d) { mix(std::bit_cast<std::uint64_t>(d)); };
    mix(meshes.size());
    for (const TriangleMesh* m : meshes) mix(fingerprint(*m));
    mix(cells ? cells->fingerprint : 0);
    for (int k = 0; k < 3; ++k) mix_double(clip.workspace.min[k]), mix_double(clip.workspace.max[k]);
    mix(clip.sphere_centre.has_value());
    if (clip.sphere_centre)
        for (int k = 0; k < 3; ++k) mix_double((*clip.sphere_centre)[k]);
    mix_double(clip.sphere_radius);
    return h;
}

static Environment environment(const World& world, bool with_target) {
    Environment env;
    env.clip = world_clip(world);
    for (const auto& p : world.planes) env.meshes.push_back(&p);
    for (const auto& o : world.obstacles) env.meshes.push_back(&o);
    if (world.cells && !world.cells->empty()) env.cells = &*world.cells;
    for (std::size_t i = 0; i < world.objects.size(); ++i)
        if (i != world.target || with_target) env.meshes.push_back(&world.objects[i].world);
    return env;
}

void seal_meshes(World& world) {
    for (auto* list : {&world.planes, &world.obstacles})
        for (TriangleMesh& m : *list) m.seal();
    for (Object& o : world.objects) {
        o.local.seal();
        o.world.seal();
    }
    world.gripper.mesh.seal();
}

Environment object_test_environment(const World& world) { return environment(world, false); }
Environment gripper_test_environment(const World& world) { return environment(world, true); }

Pose gripper_pose(const Vec3& contact, const Vec3& approach, const Vec3& closing) {
    const Vec3 z = approach.normalized();
    const Vec3 x = (closing - closing.dot(z) * z).normalized();
    const Vec3 y = z.cross(x);
    Pose pose = Pose::Identity();
    pose.linear().col(0) = x;
    pose.linear().col(1) = y;
    pose.linear().col(2) = z;
    pose.translation() = contact;
    return pose;
}

TriangleMesh Gripper::grown(double c) const {
    if (sideways.size() != mesh.vertices.size())
        throw std::logic_error("Gripper::grown: sideways offsets not computed for this mesh (sideways_offsets)");
    TriangleMesh m = mesh;
    for (std::size_t i = 0; i < m.vertices.size(); ++i) m.vertices[i] += c * sideways[i];
    return m;
}

std::vector<Vec3> sideways_offsets(const TriangleMesh& mesh) {
    // Normal equations of the least-squares fit, per vertex: sum u u^T o = sum u.
    std::vector<Eigen::Matrix2d> a(mesh.vertices.size(), Eigen::Matrix2d::Zero());
    std::vector<Eigen::Vector2d> b(mesh.vertices.size(), Eigen::Vector2d::Zero());
    for (const auto& t : mesh.triangles) {
        const Vec3 n = (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
        const Eigen::Vector2d xy(n.x(), n.y());
        // A face that is (almost) horizontal does not move sideways.
        if (xy.norm() < 1e-6 * n.norm() || n.norm() == 0) continue;
        const Eigen::Vector2d u = xy.normalized();
        for (std::uint32_t v : t) {
            a[v] += u * u.transpose();
            b[v] += u;
        }
    }
    std::vector<Vec3> out(mesh.vertices.size(), Vec3::Zero());
    for (std::size_t v = 0; v < out.size(); ++v) {
        if (b[v].isZero() && a[v].isZero()) continue;
        // All faces around facing one way (a flat side): move along it.
        const Eigen::Vector2d o = std::abs(a[v].determinant()) < 1e-9 * a[v].squaredNorm()
                                      ? Eigen::Vector2d(b[v] / a[v].trace())
                                      : Eigen::Vector2d(a[v].ldlt().solve(b[v]));
        out[v] = Vec3(o.x(), o.y(), 0);
    }
    return out;
}

bool set_priority(World& world, const std::string& name, double priority) {
    Object& target = world.objects[world.target];
    for (AccessInstance& a : target.access) {
        if (a.name != name) continue;
        a.priority = priority;
        auto& given = world.settings.priorities;
        const auto same = [&](const auto& p) { return p.first == name; };
        if (auto it = std::find_if(given.begin(), given.end(), same); it != given.end()) it->second = priority;
        else given.emplace_back(name, priority);
        return true;
    }
    return false;
}

}  // namespace visaccess
