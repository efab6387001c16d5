#include "urdf_geometry.hpp"

// GripperBuilder: URDF primitives as closed meshes no smaller than the shape, mesh files
// found by URI and read once each, all within the triangle budget.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "urdf_common.hpp"
#include "visaccess/io/mesh_file.hpp"
#include "visaccess/io/urdf_gripper.hpp"

namespace visaccess::detail {
namespace fs = std::filesystem;
namespace {

// A URI or name from the URDF as a message shows it: whole when it is printable and of a
// sane length (a package:// URI often passes shown()'s 60 characters), else shown()'s cut.
std::string uri_text(const std::string& uri) {
    const bool printable = std::all_of(uri.begin(), uri.end(), [](unsigned char c) { return c >= 0x20 && c < 0x7f; });
    return printable && uri.size() <= 256 ? uri : shown(uri);
}

// Shapes: URDF primitives as closed meshes no smaller than the shape.

// `m` (around the origin) scaled so that every face plane lies at least `radius` from it.
TriangleMesh circumscribed(TriangleMesh m, double radius) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& t : m.triangles) {
        const Vec3 n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).normalized();
        nearest = std::min(nearest, std::abs(n.dot(m.vertices[t[0]])));
    }
    for (Vec3& v : m.vertices) v *= radius / nearest;
    return m;
}

// A UV sphere of unit radius (vertices on it), outward-wound, closed.
TriangleMesh unit_sphere(int slices) {
    const int stacks = slices / 2;
    TriangleMesh m;
    m.vertices.emplace_back(0, 0, -1);
    for (int i = 1; i < stacks; ++i) {
        const double polar = M_PI * i / stacks;
        for (int j = 0; j < slices; ++j) {
            const double a = 2 * M_PI * j / slices;
            m.vertices.emplace_back(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a), -std::cos(polar));
        }
    }
    m.vertices.emplace_back(0, 0, 1);
    const auto ring = [&](int i, int j) { return static_cast<std::uint32_t>(1 + (i - 1) * slices + (j % slices)); };
    const auto top = static_cast<std::uint32_t>(m.vertices.size() - 1);
    for (int j = 0; j < slices; ++j) {
        m.triangles.push_back({0, ring(1, j + 1), ring(1, j)});
        m.triangles.push_back({top, ring(stacks - 1, j), ring(stacks - 1, j + 1)});
        for (int i = 1; i + 1 < stacks; ++i) {
            m.triangles.push_back({ring(i, j), ring(i, j + 1), ring(i + 1, j + 1)});
            m.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i + 1, j)});
        }
    }
    return m;
}

}  // namespace

GripperBuilder::GripperBuilder(const fs::path& urdf_path, std::vector<std::pair<std::string, fs::path>> packages)
    : urdf_path_(urdf_path), packages_(std::move(packages)), budget_(mesh_limits().max_triangles) {}

void GripperBuilder::add(const urdf::Geometry& g, const Pose& placed, const SourceLocation& where, const std::string& link) {
    TriangleMesh mesh;
    const std::string of = " of link '" + link + "'";
    switch (g.type) {
        case urdf::Geometry::BOX: {
            const auto& box = static_cast<const urdf::Box&>(g);
            const Vec3 size(box.dim.x, box.dim.y, box.dim.z);
            for (int k = 0; k < 3; ++k)
                if (!finite_within(size[k]) || size[k] <= 0)
                    throw InputError(where, "the box" + of + " must have a size above zero and at most 10000 m on every axis, got " +
                                                number_text(size.x()) + " " + number_text(size.y()) + " " + number_text(size.z()));
            mesh = make_box(size);
            break;
        }
        case urdf::Geometry::CYLINDER: {
            const auto& c = static_cast<const urdf::Cylinder&>(g);
            if (!finite_within(c.radius) || c.radius <= 0 || !finite_within(c.length) || c.length <= 0)
                throw InputError(where, "the cylinder" + of + " must have a radius and a length above zero and at most 10000 m, got radius " +
                                            number_text(c.radius) + ", length " + number_text(c.length));
            // Its vertices at r / cos(pi / n): every side face touches the cylinder.
            mesh = make_cylinder(c.radius / std::cos(M_PI / urdf_cylinder_segments), c.length, urdf_cylinder_segments);
            break;
        }
        case urdf::Geometry::SPHERE: {
            const auto& s = static_cast<const urdf::Sphere&>(g);
            if (!finite_within(s.radius) || s.radius <= 0)
                throw InputError(where, "the sphere" + of + " must have a radius above zero and at most 10000 m, got " + number_text(s.radius));
            mesh = circumscribed(unit_sphere(urdf_sphere_slices), s.radius);
            break;
        }
        case urdf::Geometry::MESH: mesh = mesh_part(static_cast<const urdf::Mesh&>(g), where, of); break;
    }
    if (mesh.triangles.size() > budget_)
        throw InputError(where, "the gripper's geometries pass " + std::to_string(mesh_limits().max_triangles) +
                                    " triangles here; the limit is " + std::to_string(mesh_limits().max_triangles) +
                                    " triangles (raise it with the environment variable VISACCESS_MAX_TRIANGLES)");
    budget_ -= mesh.triangles.size();
    gripper_.append(mesh.transformed(placed));
    ++parts_;
}

fs::path GripperBuilder::resolve(const std::string& uri, const SourceLocation& where, const std::string& of) const {
    const std::string package_scheme = "package://", file_scheme = "file://";
    if (uri.rfind(package_scheme, 0) == 0) {
        const std::string rest = uri.substr(package_scheme.size());
        const std::size_t slash = rest.find('/');
        if (slash == std::string::npos || slash == 0 || slash + 1 == rest.size())
            throw InputError(where, "mesh '" + uri_text(uri) + "'" + of + ": expected package://PACKAGE/PATH");
        const std::string name = rest.substr(0, slash), path = rest.substr(slash + 1);
        for (const auto& [package, root] : packages_)
            if (package == name) return root / path;
        if (const char* ros = std::getenv("ROS_PACKAGE_PATH")) {
            std::stringstream folders(ros);
            for (std::string folder; std::getline(folders, folder, ':');) {
                if (folder.empty()) continue;
                std::error_code ec;
                if (fs::path(folder).filename() == name && fs::is_directory(folder, ec)) return fs::path(folder) / path;
                if (fs::is_directory(fs::path(folder) / name, ec)) return fs::path(folder) / name / path;
            }
        }
        throw InputError(where, "mesh '" + uri_text(uri) + "'" + of + ": package '" + shown(name) +
                                    "' is neither in the gripper's 'packages' nor in a folder of ROS_PACKAGE_PATH (" +
                                    (std::getenv("ROS_PACKAGE_PATH") ? "'" + shown(std::getenv("ROS_PACKAGE_PATH")) + "'" : std::string("not set")) +
                                    "); add it to 'packages'");
    }
    if (uri.rfind(file_scheme, 0) == 0) return fs::path(uri.substr(file_scheme.size()));
    if (const std::size_t scheme = uri.find("://"); scheme != std::string::npos)
        throw InputError(where, "mesh '" + uri_text(uri) + "'" + of + ": only package:// and file:// URIs and paths are read");
    const fs::path p(uri);
    return p.is_absolute() ? p : urdf_path_.parent_path() / p;
}

TriangleMesh GripperBuilder::mesh_part(const urdf::Mesh& m, const SourceLocation& where, const std::string& of) {
    const Vec3 scale(m.scale.x, m.scale.y, m.scale.z);
    for (int k = 0; k < 3; ++k)
        if (!std::isfinite(scale[k]) || scale[k] == 0 || std::abs(scale[k]) > max_coordinate)
            throw InputError(where, "the mesh scale" + of + " must be finite and non-zero on every axis, got " + number_text(scale.x()) +
                                        " " + number_text(scale.y()) + " " + number_text(scale.z()));
    const fs::path path = resolve(m.filename, where, of).lexically_normal();
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
        throw InputError(where, "mesh '" + uri_text(m.filename) + "'" + of + " is missing: '" + path.string() + "' does not exist or is not a regular file");
    auto cached = meshes_.find(path.string());
    if (cached == meshes_.end()) cached = meshes_.emplace(path.string(), load_mesh_file(path, Field{YAML::Node(), where})).first;
    TriangleMesh mesh = cached->second;
    for (Vec3& v : mesh.vertices) v = v.cwiseProduct(scale);
    // A mirroring scale turns the winding inside out: turned back.
    if (scale.x() * scale.y() * scale.z() < 0)
        for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
    for (const Vec3& v : mesh.vertices)
        if (!finite_within(v.x()) || !finite_within(v.y()) || !finite_within(v.z()))
            throw InputError(where, "mesh '" + path.string() + "'" + of + ", scaled, has a vertex beyond 10000 m, the limit on every coordinate");
    // The gripper test sweeps the back faces of a closed body: through a hole in it, or
    // past a face wound the wrong way, the sweep would go unseen.
    if (auto defect = closed_mesh_defect(mesh))
        throw InputError(where, "mesh '" + path.string() + "'" + of +
                                    " must be closed and outward-wound (the gripper test sweeps a closed body's back faces), but " + *defect);
    return mesh;
}

}  // namespace visaccess::detail
