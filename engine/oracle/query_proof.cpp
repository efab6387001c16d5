#include "visaccess/oracle/query_proof.hpp"

#include <algorithm>

#include "visaccess/oracle/cell_selection.hpp"

namespace visaccess {
namespace {

// `clip` and `by` metres more on every side (less, where negative).
Clip grown(const Clip& clip, double by) {
    Clip g = clip;
    g.workspace.min.array() -= by;
    g.workspace.max.array() += by;
    g.sphere_radius += by;
    return g;
}

// Every chunk of a selection, whatever its kind.
std::vector<std::uint32_t> all_chunks(const ChunkSelection& s) {
    std::vector<std::uint32_t> all = s.closed;
    all.insert(all.end(), s.inside_clip.begin(), s.inside_clip.end());
    all.insert(all.end(), s.straddling.begin(), s.straddling.end());
    return all;
}

}  // namespace

void QueryProof::use(const View& view, const Environment& env, const TriangleMesh* joined, double contact_tolerance) {
    const bool new_view = &view != view_;
    if (new_view) ++generation_;  // every projection is of another grid
    if (new_view || &env != env_) {
        // The clip region on this grid: the workspace box's faces and the sphere's centre.
        clip_ = grown(env.clip, view.resolution());
        const TriangleMesh box = make_box(clip_.workspace.max - clip_.workspace.min, clip_.workspace.centre());
        clip_box_.clear();
        for (const auto& t : box.triangles)
            clip_box_.push_back(conservative::to_grid(view, box.vertices[t[0]], box.vertices[t[1]], box.vertices[t[2]]));
        if (clip_.sphere_centre) sphere_centre_ = view.to_grid(*clip_.sphere_centre);
        // Where both oracles surely keep the environment (blocked proofs).
        inner_clip_ = grown(env.clip, -(view.resolution() / 8 + 2 * Clip::slack));
        inner_clip_.sphere_radius = std::max(0.0, inner_clip_.sphere_radius);
    }
    view_ = &view, env_ = &env, joined_ = joined;
    tolerance_ = contact_tolerance;
    room_lost_ = 1e-5 * view.depth_range();
}

void QueryProof::forget() {
    view_ = nullptr, env_ = nullptr, joined_ = nullptr;
    parts_.clear();
}

QueryProof::GridTriangle QueryProof::on_grid(const View& view, const Vec3& a, const Vec3& b, const Vec3& c) {
    return from_grid(view.to_grid(a), view.to_grid(b), view.to_grid(c));
}

QueryProof::GridTriangle QueryProof::from_grid(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    GridTriangle t;
    const Eigen::Vector3d* p[3] = {&a, &b, &c};
    for (int k = 0; k < 3; ++k) t.g.x[k] = p[k]->x(), t.g.y[k] = p[k]->y(), t.g.z[k] = p[k]->z();
    t.x0 = std::min({t.g.x[0], t.g.x[1], t.g.x[2]}), t.x1 = std::max({t.g.x[0], t.g.x[1], t.g.x[2]});
    t.y0 = std::min({t.g.y[0], t.g.y[1], t.g.y[2]}), t.y1 = std::max({t.g.y[0], t.g.y[1], t.g.y[2]});
    t.zmin = std::min({t.g.z[0], t.g.z[1], t.g.z[2]});
    return t;
}

void QueryProof::project_body(const TriangleMesh& body, const Pose& pose) {
    body_grid_.resize(body.vertices.size());
    for (std::size_t i = 0; i < body.vertices.size(); ++i) body_grid_[i] = view_->to_grid(pose * body.vertices[i]);
}

// The part made of `source` (the environment, or the joined mesh when given), its chunks
// found at its first proof.
QueryProof::Part& QueryProof::part_of(const void* source, const Environment& env, const TriangleMesh* mesh) {
    for (Part& p : parts_)
        if (p.source == source) return p;
    Part& part = parts_.emplace_back();
    part.source = source;
    // The GL oracle's own chunks: every triangle either oracle may count.
    const TriangleMesh* meshes[] = {mesh};
    part.chunks = mesh ? ChunkedEnvironment::shared(meshes, nullptr, env.clip)
                       : ChunkedEnvironment::shared(env.meshes, env.cells, env.clip);
    part.projected.assign(part.chunks->chunks.size(), 0);  // generations start at 1
    part.first.assign(part.chunks->chunks.size(), 0);
    return part;
}

// What the part holds of another view goes: its projections, and the chunks it saw.
void QueryProof::refresh(Part& part) {
    if (part.generation == generation_) return;
    part.generation = generation_;
    part.triangles.clear();
    part.seen.reset();
    part.seen_listed = false;
}

// The float vertices drawn, of the triangle whose first index is `first`.
std::array<Vec3, 3> QueryProof::chunk_triangle(const ChunkedEnvironment& ce, std::uint32_t first) {
    std::array<Vec3, 3> t;
    for (std::uint32_t k = 0; k < 3; ++k) {
        const std::uint32_t v = ce.indices[first + k];
        t[k] = Vec3(ce.positions[3 * v], ce.positions[3 * v + 1], ce.positions[3 * v + 2]);
    }
    return t;
}

const QueryProof::GridTriangle* QueryProof::project(Part& part, std::uint32_t chunk) {
    if (part.projected[chunk] != generation_) {
        const ChunkedEnvironment& ce = *part.chunks;
        const EnvironmentChunk& c = ce.chunks[chunk];
        part.projected[chunk] = generation_;
        part.first[chunk] = static_cast<std::uint32_t>(part.triangles.size());
        for (std::uint32_t i = c.first; i < c.first + c.count; i += 3) {
            const auto [a, b, d] = chunk_triangle(ce, i);
            part.triangles.push_back(on_grid(*view_, a, b, d));
        }
    }
    return part.triangles.data() + part.first[chunk];
}

// The part's chunks that may make a sample of `near` (a view narrowed to a footprint) pass,
// into `chunks`; returns their triangles. The chunks the whole view's region sees are listed
// at the view's first footprint, when few, and later footprints test those alone (many
// queries on one view).
std::uint64_t QueryProof::near_footprint(Part& part, const View& near, std::vector<std::uint32_t>& chunks) const {
    const ChunkedEnvironment& ce = *part.chunks;
    if (!part.seen_listed) {
        part.seen_listed = true;
        std::vector<std::uint32_t> seen = all_chunks(ce.select(*view_, tolerance_));
        if (seen.size() <= max_listed_chunks) part.seen = std::move(seen);
    }
    if (part.seen) {  // as select() tests its chunks, over the few the view's region sees
        chunks.clear();
        const double cutoff = near.environment_cutoff(tolerance_);
        for (const std::uint32_t k : *part.seen)
            if (may_reach_region_before(near, ce.chunks[k].bounds, cutoff)) chunks.push_back(k);
    } else {
        chunks = all_chunks(ce.select(near, tolerance_));
    }
    std::uint64_t triangles = 0;
    for (const std::uint32_t k : chunks) triangles += ce.chunks[k].count / 3;
    return triangles;
}

}  // namespace visaccess
