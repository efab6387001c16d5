#include "visaccess/oracle/environment_chunks.hpp"

#include <algorithm>
#include <array>
#include <mutex>
#include <queue>
#include <unordered_map>

#include "visaccess/oracle/cell_selection.hpp"
#include "visaccess/oracle/morton_code.hpp"

namespace visaccess {
namespace {


constexpr int cell_shift = 3 * (morton_bits - 4);  // the codes' top 4 bits per axis: a 16^3 grid

// A triangle on its way into a chunk: its corners (vertex numbers) and where it lies.
struct Triangle {
    std::array<std::uint32_t, 3> corners;
    Vec3 centroid, extent;  // of its bounds
    bool inside_clip;
    bool closed;  // of an octree cell's cube, inside the clip region
    std::uint64_t morton = 0;
    bool large = false;  // wider than two cells of the 16^3 grid along some axis
    std::int8_t axis = 0;  // a cell's face: ChunkedEnvironment::cube_axis
    int group() const { return closed ? 0 : inside_clip ? 1 : 2; }
};

// The unit cube's corners and faces, as the GL oracle draws an octree cell.
constexpr float cube_corners[8][3] = {{-0.5f, -0.5f, -0.5f}, {0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, -0.5f}, {-0.5f, 0.5f, -0.5f},
                                      {-0.5f, -0.5f, 0.5f},  {0.5f, -0.5f, 0.5f},  {0.5f, 0.5f, 0.5f},  {-0.5f, 0.5f, 0.5f}};
constexpr std::uint32_t cube_faces[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                                             {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};

// Face f's outward normal as +-(axis + 1), from the corners' cross product.
constexpr std::int8_t face_axis(int f) {
    const auto& c = cube_corners;
    const auto& t = cube_faces[f];
    float e1[3], e2[3], n[3];
    for (int a = 0; a < 3; ++a) e1[a] = c[t[1]][a] - c[t[0]][a], e2[a] = c[t[2]][a] - c[t[0]][a];
    n[0] = e1[1] * e2[2] - e1[2] * e2[1], n[1] = e1[2] * e2[0] - e1[0] * e2[2], n[2] = e1[0] * e2[1] - e1[1] * e2[0];
    for (int a = 0; a < 3; ++a)
        if (n[a] != 0) return static_cast<std::int8_t>(n[a] > 0 ? a + 1 : -(a + 1));
    return 0;
}

Vec3 vertex(const std::vector<float>& positions, std::uint32_t i) {
    return {positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]};
}

// Keeps a triangle that can reach the clip region, noting whether it lies wholly inside
// (judged on the float vertices that are drawn).
void collect(std::vector<Triangle>& out, const std::vector<float>& positions, const std::array<std::uint32_t, 3>& corners,
             const Clip& clip, bool cube, std::int8_t axis = 0) {
    AlignedBox b;
    bool inside = true;
    for (const std::uint32_t i : corners) {
        const Vec3 p = vertex(positions, i);
        b.extend(p);
        inside = inside && clip.contains(p);
    }
    AlignedBox reach = b;  // with the slack again (see the header)
    reach.min.array() -= Clip::slack;
    reach.max.array() += Clip::slack;
    if (reaches_clip(clip, reach)) out.push_back({corners, b.centre(), b.max - b.min, inside, cube && inside, 0, false, axis});
}

}  // namespace

std::shared_ptr<const ChunkedEnvironment> ChunkedEnvironment::shared(std::span<const TriangleMesh* const> meshes,
                                                                    const CellSet* cells, const Clip& clip) {
    static std::mutex mutex;
    static std::unordered_map<std::uint64_t, std::weak_ptr<const ChunkedEnvironment>> live;  // by key
    static std::vector<std::shared_ptr<const ChunkedEnvironment>> latest;  // kept alive, the latest first
    constexpr std::size_t kept = 4;
    const std::uint64_t k = key(meshes, cells, clip);
    const std::lock_guard lock(mutex);
    std::shared_ptr<const ChunkedEnvironment> found = live[k].lock();
    if (!found) {
        found = std::make_shared<const ChunkedEnvironment>(meshes, cells, clip);
        live[k] = found;
        std::erase_if(live, [](const auto& entry) { return entry.second.expired(); });
    }
    std::erase(latest, found);
    latest.insert(latest.begin(), found);
    if (latest.size() > kept) latest.pop_back();
    return found;
}

std::uint64_t ChunkedEnvironment::key(std::span<const TriangleMesh* const> meshes, const CellSet* cells, const Clip& clip) {
    return environment_fingerprint(meshes, cells, clip);
}

ChunkedEnvironment::ChunkedEnvironment(std::span<const TriangleMesh* const> meshes, const CellSet* cells, const Clip& clip)
    : key_(key(meshes, cells, clip)) {
    std::vector<Triangle> triangles;
    std::size_t most = cells ? 12 * cells->cells.size() : 0, vertices = cells ? 8 * cells->cells.size() : 0;
    for (const TriangleMesh* m : meshes) most += m->triangles.size(), vertices += m->vertices.size();
    triangles.reserve(most);  // records of 88 bytes: growing by copies cost as much as the rest
    positions.reserve(3 * vertices);
    for (const TriangleMesh* m : meshes) {
        const auto base = static_cast<std::uint32_t>(positions.size() / 3);
        for (const Vec3& v : m->vertices)
            for (int a = 0; a < 3; ++a) positions.push_back(static_cast<float>(v[a]));
        for (const auto& t : m->triangles) collect(triangles, positions, {base + t[0], base + t[1], base + t[2]}, clip, false);
    }
    if (cells)
        for (const Cell& c : cells->cells) {
            // The shader's arithmetic: a float centre plus a float edge times +-0.5 (exact).
            const auto base = static_cast<std::uint32_t>(positions.size() / 3);
            const float centre[3] = {float(c.centre.x()), float(c.centre.y()), float(c.centre.z())}, edge = float(c.edge);
            for (const auto& corner : cube_corners)
                for (int a = 0; a < 3; ++a) positions.push_back(centre[a] + edge * corner[a]);
            // A cube wholly inside the clip region is closed there: all its faces or none.
            AlignedBox cube;
            for (int k = 0; k < 8; ++k) cube.extend(vertex(positions, base + k));
            const bool closed = inside_clip(clip, cube);
            for (int f = 0; f < 12; ++f)
                collect(triangles, positions, {base + cube_faces[f][0], base + cube_faces[f][1], base + cube_faces[f][2]}, clip,
                        closed, face_axis(f));
        }
    if (triangles.empty()) return;

    AlignedBox all;
    for (const Triangle& t : triangles) all.extend(t.centroid);
    const Vec3 scale = morton_scale(all);
    const Vec3 large_extent = (all.max - all.min) / 8;  // two cells of the 16^3 grid
    for (Triangle& t : triangles) {
        t.large = (t.extent.array() > large_extent.array()).any();
        const Vec3 q = ((t.centroid - all.min).array() * scale.array()).round();
        t.morton = morton_code(q);
    }
    // Group by group, then by code, equal codes in the input's order: sorted as small keys
    // (sorting the records themselves moved 88 bytes a step).
    struct Order {
        int group;
        std::uint64_t morton;
        std::uint32_t index;
        bool operator<(const Order& o) const {
            return group != o.group ? group < o.group : morton != o.morton ? morton < o.morton : index < o.index;
        }
    };
    std::vector<Order> order(triangles.size());
    for (std::size_t i = 0; i < triangles.size(); ++i)
        order[i] = {triangles[i].group(), triangles[i].morton, static_cast<std::uint32_t>(i)};
    std::sort(order.begin(), order.end());

    indices.reserve(triangles.size() * 3);
    cube_axis.reserve(triangles.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
        const Triangle& t = triangles[order[i].index];
        const Triangle* previous = i ? &triangles[order[i - 1].index] : nullptr;
        // A chunk also ends where the codes leave a cell of a 16^3 grid over the environment,
        // so that one chunk never spans far-apart meshes (a plate and a floor below it), and a
        // triangle wider than two cells (a plane, a wall) lies alone: its bounds would keep the
        // small triangles beside it in every view that sees it, and its depth in every one
        // that does not (a table behind the target).
        const bool new_cell = !previous || (t.morton >> cell_shift) != (previous->morton >> cell_shift) || t.large ||
                              previous->large;
        if (chunks.empty() || chunks.back().inside_clip != t.inside_clip || chunks.back().closed != t.closed ||
            new_cell || chunks.back().count == 3 * triangles_per_chunk)
            chunks.push_back({AlignedBox(), static_cast<std::uint32_t>(indices.size()), 0, t.inside_clip, t.closed});
        EnvironmentChunk& chunk = chunks.back();
        cube_axis.push_back(t.axis);
        for (const std::uint32_t v : t.corners) {
            indices.push_back(v);
            chunk.bounds.extend(vertex(positions, v));
        }
        chunk.count += 3;
    }
    if (!chunks.empty()) build_tree(0, static_cast<std::uint32_t>(chunks.size()));
}

void ChunkedEnvironment::build_tree(std::uint32_t first, std::uint32_t last) {
    const std::size_t at = tree_.size();
    tree_.push_back({{}, first, last, 0});
    if (last - first > chunks_per_leaf) {
        const std::uint32_t middle = first + (last - first) / 2;
        const std::size_t left = tree_.size();
        build_tree(first, middle);
        const std::size_t right = tree_.size();
        build_tree(middle, last);
        for (const std::size_t child : {left, right})
            tree_[at].bounds.extend(tree_[child].bounds.min), tree_[at].bounds.extend(tree_[child].bounds.max);
    } else {
        for (std::uint32_t k = first; k < last; ++k)
            tree_[at].bounds.extend(chunks[k].bounds.min), tree_[at].bounds.extend(chunks[k].bounds.max);
    }
    tree_[at].next = static_cast<std::uint32_t>(tree_.size());
}

ChunkSelection ChunkedEnvironment::select(const View& view, double contact_tolerance) const {
    ChunkSelection s;
    const double cutoff = view.environment_cutoff(contact_tolerance);
    // Every chunk holds only triangles that reach the clip region (collect), so its box
    // and its nodes' do too.
    const auto may_draw = [&](const AlignedBox& b) { return may_reach_region_before(view, b, cutoff); };
    for (std::size_t i = 0; i < tree_.size();) {
        const Node& n = tree_[i];
        if (!may_draw(n.bounds)) {  // nor can any chunk under it
            i = n.next;
            continue;
        }
        if (n.next != i + 1) {  // an inner node: its children follow
            ++i;
            continue;
        }
        for (std::uint32_t k = n.first; k < n.last; ++k) {
            const EnvironmentChunk& c = chunks[k];
            if (!may_draw(c.bounds)) continue;
            (c.closed ? s.closed : c.inside_clip ? s.inside_clip : s.straddling).push_back(k);
            s.triangles += c.count / 3;
            s.covered = bounding_rect(s.covered, view.footprint(c.bounds));
        }
        i = n.next;
    }
    s.covered = intersection(s.covered, view.region());
    return s;
}

void ChunkedEnvironment::visit_nearest_first(const View& view, double contact_tolerance,
                                             const std::function<bool(std::uint32_t chunk)>& visit) const {
    if (tree_.empty()) return;
    const double cutoff = view.environment_cutoff(contact_tolerance);
    struct Entry {
        double depth;  // the box's nearest
        std::uint32_t index;
        bool chunk;  // a chunk's number, or a node's
    };
    const auto later = [](const Entry& a, const Entry& b) {
        return a.depth > b.depth || (a.depth == b.depth && (a.chunk != b.chunk ? a.chunk : a.index > b.index));
    };
    std::priority_queue<Entry, std::vector<Entry>, decltype(later)> queue(later);
    const auto push = [&](const AlignedBox& b, std::uint32_t index, bool chunk) {
        if (const std::optional<double> nearest = nearest_depth_reaching_region(view, b, cutoff))
            queue.push({*nearest, index, chunk});
    };
    push(tree_[0].bounds, 0, false);
    while (!queue.empty()) {
        const Entry e = queue.top();
        queue.pop();
        if (e.chunk) {
            if (visit(e.index)) return;
            continue;
        }
        const Node& n = tree_[e.index];
        if (n.next != e.index + 1) {  // an inner node: its children are the next node and the one after its subtree
            push(tree_[e.index + 1].bounds, e.index + 1, false);
            push(tree_[tree_[e.index + 1].next].bounds, tree_[e.index + 1].next, false);
        } else {
            for (std::uint32_t k = n.first; k < n.last; ++k) push(chunks[k].bounds, k, true);
        }
    }
}

}  // namespace visaccess
