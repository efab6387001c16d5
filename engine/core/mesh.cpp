#include "visaccess/core/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <sstream>
#include <tuple>

namespace visaccess {

std::array<Vec3, 8> AlignedBox::corners() const {
    std::array<Vec3, 8> c;
    for (int i = 0; i < 8; ++i)
        c[i] = Vec3((i & 1) ? max.x() : min.x(), (i & 2) ? max.y() : min.y(), (i & 4) ? max.z() : min.z());
    return c;
}

void TriangleMesh::append(const TriangleMesh& other) {
    const auto base = static_cast<std::uint32_t>(vertices.size());
    vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
    for (const auto& t : other.triangles) triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

TriangleMesh TriangleMesh::transformed(const Pose& pose) const {
    TriangleMesh out;
    out.triangles = triangles;
    out.vertices.reserve(vertices.size());
    for (const auto& v : vertices) out.vertices.push_back(pose * v);
    return out;
}

const TriangleMesh::Summary* TriangleMesh::valid_summary() const {
    if (!summary_ || summary_->vertex_count != vertices.size() || summary_->triangle_count != triangles.size())
        return nullptr;
    return &*summary_;
}

void TriangleMesh::seal() {
    summary_.reset();
    const std::uint64_t f = fingerprint(*this);
    summary_ = Summary{f, bounds(), vertices.size(), triangles.size()};
}

AlignedBox TriangleMesh::bounds() const {
    if (const Summary* s = valid_summary()) return s->bounds;
    AlignedBox b;
    for (const auto& v : vertices) b.extend(v);
    return b;
}

double TriangleMesh::signed_volume() const {
    double six_v = 0.0;
    for (const auto& t : triangles)
        six_v += vertices[t[0]].dot(vertices[t[1]].cross(vertices[t[2]]));
    return six_v / 6.0;
}

TriangleMesh make_box(const Vec3& size, const Vec3& centre) {
    TriangleMesh m;
    const Vec3 h = 0.5 * size;
    for (int i = 0; i < 8; ++i)
        m.vertices.push_back(centre + Vec3((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z()));
    // Each face as a quad (a, b, c, d) counter-clockwise seen from outside.
    const std::uint32_t faces[6][4] = {
        {0, 4, 6, 2},  // -x
        {1, 3, 7, 5},  // +x
        {0, 1, 5, 4},  // -y
        {2, 6, 7, 3},  // +y
        {0, 2, 3, 1},  // -z
        {4, 5, 7, 6},  // +z
    };
    for (const auto& f : faces) {
        m.triangles.push_back({f[0], f[1], f[2]});
        m.triangles.push_back({f[0], f[2], f[3]});
    }
    return m;
}

TriangleMesh make_cylinder(double radius, double height, int segments) {
    TriangleMesh m;
    const double hz = 0.5 * height;
    const auto n = static_cast<std::uint32_t>(segments);
    for (std::uint32_t i = 0; i < n; ++i) {
        const double a = 2.0 * M_PI * i / n;
        m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), -hz);
        m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), hz);
    }
    const std::uint32_t bottom = 2 * n, top = 2 * n + 1;
    m.vertices.emplace_back(0, 0, -hz);
    m.vertices.emplace_back(0, 0, hz);
    for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t j = (i + 1) % n;
        const std::uint32_t b0 = 2 * i, t0 = 2 * i + 1, b1 = 2 * j, t1 = 2 * j + 1;
        m.triangles.push_back({b0, b1, t1});
        m.triangles.push_back({b0, t1, t0});
        m.triangles.push_back({bottom, b1, b0});
        m.triangles.push_back({top, t0, t1});
    }
    return m;
}

std::uint64_t fingerprint(const TriangleMesh& mesh) {
    if (const TriangleMesh::Summary* s = mesh.valid_summary()) return s->fingerprint;
    // FNV-1a over 32-bit words (every part below is a whole number of them), then a final
    // avalanche: fast on meshes of millions of vertices, and no collision in practice.
    std::uint64_t h = 1469598103934665603ull;
    const auto mix = [&h](const void* data, std::size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i + 4 <= n; i += 4) {
            std::uint32_t w;
            std::memcpy(&w, p + i, 4);
            h = (h ^ w) * 1099511628211ull;
        }
    };
    const std::size_t counts[2] = {mesh.vertices.size(), mesh.triangles.size()};
    mix(counts, sizeof counts);
    for (const auto& v : mesh.vertices) mix(v.data(), 3 * sizeof(double));
    mix(mesh.triangles.data(), mesh.triangles.size() * sizeof(mesh.triangles[0]));
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
    return h;
}

TriangleMesh weld_vertices(const TriangleMesh& mesh) {
    const std::size_t n = mesh.vertices.size();
    for (const auto& t : mesh.triangles)
        for (const std::uint32_t i : t)
            if (i >= n)
                throw std::out_of_range("weld_vertices: a triangle names vertex " + std::to_string(i) + " of " + std::to_string(n));
    // Sorted indices instead of a map of positions: 4 bytes a vertex rather than a tree node
    // (a 10-million-vertex mesh would need gigabytes). Equal positions (0 and -0 included,
    // as the map's ordering had it) end up adjacent, the lowest index first.
    std::vector<std::uint32_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(i);
    const auto key = [&](std::uint32_t i) {
        const Vec3& v = mesh.vertices[i];
        return std::make_tuple(v.x(), v.y(), v.z());
    };
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
    std::vector<std::uint32_t> first(n);  // the lowest index at the same position
    for (std::size_t k = 0; k < n; ++k)
        first[order[k]] = (k > 0 && !(key(order[k - 1]) < key(order[k]))) ? first[order[k - 1]] : order[k];
    // Output vertices in the order of their first occurrence, as before.
    TriangleMesh out;
    std::vector<std::uint32_t> remap(n);
    for (std::size_t i = 0; i < n; ++i) {
        if (first[i] == i) {
            remap[i] = static_cast<std::uint32_t>(out.vertices.size());
            out.vertices.push_back(mesh.vertices[i]);
        } else {
            remap[i] = remap[first[i]];
        }
    }
    for (const auto& t : mesh.triangles) {
        const std::array<std::uint32_t, 3> w{remap[t[0]], remap[t[1]], remap[t[2]]};
        if (w[0] != w[1] && w[1] != w[2] && w[0] != w[2]) out.triangles.push_back(w);
    }
    return out;
}

static std::string point_text(const Vec3& p) {
    std::ostringstream s;
    s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
    return s.str();
}

std::optional<std::string> closed_mesh_defect(const TriangleMesh& mesh) {
    if (mesh.triangles.empty()) return "it has no triangles";
    // Each directed edge must appear once, and its reverse once: closed and consistently wound.
    // A sorted vector of 64-bit edge keys (from << 32 | to) rather than a map: 8 bytes an
    // edge, and the same order, so the same edge is reported first.
    std::vector<std::uint64_t> directed;
    directed.reserve(3 * mesh.triangles.size());
    for (const auto& t : mesh.triangles)
        for (int e = 0; e < 3; ++e) directed.push_back(std::uint64_t{t[e]} << 32 | t[(e + 1) % 3]);
    std::sort(directed.begin(), directed.end());
    for (std::size_t k = 0; k < directed.size(); ++k) {
        const auto from = static_cast<std::uint32_t>(directed[k] >> 32), to = static_cast<std::uint32_t>(directed[k]);
        const Vec3& a = mesh.vertices[from];
        const Vec3& b = mesh.vertices[to];
        if (k + 1 < directed.size() && directed[k + 1] == directed[k])
            return "inconsistent winding: edge " + point_text(a) + " - " + point_text(b) +
                   " is used twice in the same direction";
        if (!std::binary_search(directed.begin(), directed.end(), std::uint64_t{to} << 32 | from))
            return "it is not closed: open edge " + point_text(a) + " - " + point_text(b);
    }
    if (mesh.signed_volume() <= 0.0) return "it is wound inward (its signed volume is not positive)";
    return std::nullopt;
}

}  // namespace visaccess
