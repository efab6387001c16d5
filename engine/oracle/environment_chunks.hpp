#pragma once
// An environment (its meshes and octree cells, already in world coordinates) as one vertex
// and index buffer cut into spatial chunks, so that a pass draws what the view can reach in
// a few calls instead of one per mesh. Built once per environment and clip region:
// - triangles that cannot reach the clip region are left out (judged with twice its slack, so
//   that a triangle left out lies farther from it than any float rounding of either oracle
//   could carry a sample: what the ray caster could hit inside the region is here too);
// - triangles wholly inside it are kept apart from those crossing it, so that a chunk is
//   either drawn without per-fragment clipping (the rasterizer may then test depth early)
//   or clipped as a whole;
// - inside the clip region, the octree cells' cubes are kept apart from the meshes: their
//   back faces may be culled. A closed convex cube's front faces cover the same pixel
//   centres as its back faces (they share the silhouette edges and lie on the same side of
//   them, and the rasterizer's fill rule does not depend on the winding) and lie nearer, so
//   the nearest depth is the same without them. Meshes may be open (planes): both sides
//   count. A clipped cube may lose its front faces to the clip, so it keeps all;
// - within each group, triangles follow the Morton code of their centroid, a chunk holds
//   at most `triangles_per_chunk` consecutive ones within one cell of a 16^3 grid over the
//   environment, and large meshes split like any other; a triangle wider than two cells (a
//   plane, a wall) makes a chunk of its own, so that its bounds cull only itself.
// The depth buffer keeps the nearest fragment whatever the order of the triangles, and
// every triangle keeps its float vertices, so the passes' depths are those of drawing the
// meshes one by one.
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "visaccess/oracle/view.hpp"
#include "visaccess/world/world.hpp"

namespace visaccess {

struct EnvironmentChunk {
    AlignedBox bounds;         // of its triangles' vertices
    std::uint32_t first = 0;   // its first index in ChunkedEnvironment::indices
    std::uint32_t count = 0;   // its indices, 3 per triangle
    bool inside_clip = false;  // every triangle wholly inside the clip region
    bool closed = false;       // octree cells' cubes only (inside the clip): back faces may be culled
};

// The chunks one view draws: their index ranges, for one multi-draw per program.
struct ChunkSelection {
    std::vector<std::uint32_t> closed;       // cells' cubes inside the clip region (chunk numbers)
    std::vector<std::uint32_t> inside_clip;  // meshes' triangles inside it
    std::vector<std::uint32_t> straddling;   // triangles crossing its boundary
    std::uint64_t triangles = 0;
    PixelRect covered;  // inside the view's region, every pixel they may draw (empty: none)
};

class ChunkedEnvironment {
public:
    static constexpr std::size_t triangles_per_chunk = 256;

    ChunkedEnvironment(std::span<const TriangleMesh* const> meshes, const CellSet* cells, const Clip& clip);

    // The chunks of this environment, built once and shared while anyone holds them (and the
    // latest few kept besides): the GL oracle draws them, and fast counts' free-space proof
    // reads the same triangles. Thread-safe.
    static std::shared_ptr<const ChunkedEnvironment> shared(std::span<const TriangleMesh* const> meshes,
                                                             const CellSet* cells, const Clip& clip);

    // What the chunks were built from: the meshes', the cells' and the clip's fingerprints.
    static std::uint64_t key(std::span<const TriangleMesh* const> meshes, const CellSet* cells, const Clip& clip);
    std::uint64_t key() const { return key_; }

    // Chunks whose box may cover a pixel centre of the view's region (every chunk reaches
    // the clip region) and does not lie wholly beyond the view's environment cut-off
    // (View::environment_cutoff): there it cannot make a sample pass.
    ChunkSelection select(const View& view, double contact_tolerance) const;
    // The chunks select() would give, one by one, nearest first (by their boxes' nearest
    // depth, ties by number), to `visit` until it returns true: the tree is opened only as
    // far as the visit goes, so a proof that the nearest chunks settle costs a few boxes.
    void visit_nearest_first(const View& view, double contact_tolerance,
                             const std::function<bool(std::uint32_t chunk)>& visit) const;

    std::vector<float> positions;        // x, y, z per vertex, world coordinates
    std::vector<std::uint32_t> indices;  // 3 per triangle, chunk after chunk
    // Per triangle (indices / 3): for a face of a cell's cube, its outward normal as +-(axis
    // + 1) (exactly along the axis: the cube's float corners differ only along it); 0 for a
    // mesh's. A proof reads whether a face is turned away from a view, or seen edge-on,
    // without its vertices.
    std::vector<std::int8_t> cube_axis;
    std::vector<EnvironmentChunk> chunks;

private:
    // A binary tree over runs of consecutive chunks (close in Morton order), in pre-order:
    // a view culls a node its bounds cannot reach, and every chunk under it, at once, so a
    // pass over a world of many meshes out of its sight tests a few boxes, not every chunk.
    // A chunk's box lies in its node's: what the node's cannot reach, the chunk's cannot.
    struct Node {
        AlignedBox bounds;
        std::uint32_t first = 0, last = 0;  // its chunks [first, last)
        std::uint32_t next = 0;             // the node after its subtree
    };
    static constexpr std::uint32_t chunks_per_leaf = 4;
    void build_tree(std::uint32_t first, std::uint32_t last);
    std::vector<Node> tree_;
    std::uint64_t key_;
};

}  // namespace visaccess
