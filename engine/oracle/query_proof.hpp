#pragma once
// Proofs on the CPU, without rendering, of what a query counts on the plain pixel rule
// (oracle.hpp), whichever oracle would answer it: fast counts (analysis.counts: fast) then
// report the answer without asking. A handful of triangles decide what a GL pass and a
// read-back of the rasterizer, or a few thousand rays, would.
//
// Free (proves_free: the query counts 0, the full count itself). Where nothing lies near a
// body's footprint but the target, the free direction of a scene, every sample of it.
// The bound is the conservative rule's (conservative_rule.hpp) on squares as large as the
// body's footprint and halves of them down to single pixels: over a square, every back face
// of the body lies no deeper than the far bound of the body's triangles there, and every
// environment surface no nearer than the least near bound of the environment's triangles
// there. A sample at a pixel centre is occluded only where its back face lies deeper than
// the environment there by more than the tolerance; a square whose bounds leave no such
// room holds no occluded sample. Where the bounds leave none, the planes of each pair of a
// body and an environment triangle over the square may: their depths' difference is affine
// on the grid, so its most over the centres both may cover is at a corner of that region (a
// box on its table differs from it by about 0 along their whole contact, seen however
// obliquely). Squares are split until the room is shown everywhere
// (proved) or a single pixel lacks it; there only the triangles within 1/16 pixel of its
// centre count, bounded over that reach (the plain rule samples centres only: a surface
// seen edge-on beside the centre takes no room), and a pixel still lacking room is not
// proved (the oracle is asked). It errs one way:
// - every triangle of the body counts, front faces and edge-on ones too, and every
//   environment triangle that reaches the clip region (the GL oracle's chunks, shared):
//   more triangles can only hide room, never make it; the environment lies no nearer
//   than where a square's rays enter the clip region (grown by a pixel);
// - a rasterizer that snaps a vertex by a fraction of a pixel, or computes in float,
//   samples the same planes within a pixel centre's half pixel of its square, and 1e-5 of
//   the view's depth range is taken off the room for float depths (the GL oracle's depth
//   buffer holds 32-bit floats in [0, 1]: its rounding is a hundred times less).
//
// Blocked (proved_blocked: some samples the full grid counts, the mirror of the free
// proof). A sample is one back face of the body at one pixel centre; it is occluded when
// the environment there lies nearer than the back face by more than the tolerance, and
// any one environment triangle there bounds the environment's depth from above (more
// triangles only lie nearer). So a pixel centre proves a sample occluded where, with room
// for everything the oracles round:
// - a back face of the body and an environment triangle both cover it by 1/16 pixel more
//   than their edges (a rasterizer snaps vertices to 1/256 pixel, float grid coordinates
//   err by 1e-3 pixel at the largest grid; Embree hits a triangle that covers its ray);
// - the back face's plane there lies deeper than the triangle's by more than the
//   tolerance, plus each plane's depth change over 1/64 pixel (the snapping), plus 1e-4 of
//   the view's depth range (float depths, and the ray caster's merging of back-face hits
//   within 256 float epsilons of the range, which keeps the nearest);
// - the triangle's point there lies inside the clip region by an eighth of a pixel (both
//   oracles drop environment outside it), and, for octree cells' cubes (whose back faces
//   the GL oracle culls), faces the view.
// The centres tried are a lattice of at most 16 x 16 of the footprint's pixels (and, for a
// body of at most 64 back faces and 1024 triangles, the centre nearest each environment
// triangle's centroid, where it lies in the footprint; a larger body's triangles are tried
// in blocks of 8 near one another, and a block whose bounds on the grid hold no point of the
// lattice is passed over whole);
// the environment's chunks near the footprint are tried nearest first, and the first triangle
// that proves a sample gives the count: the samples of the lattice it alone proves, each
// one of the full count's, so the count is at most the full one. At most
// max_blocking_triangles are tried; then nothing is proved and the oracle is asked.
//
// Neither is for the conservative counting of analysis.conservative, whose environment is
// cut to the clip region and counted by its own rule.
#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "visaccess/oracle/centre_geometry.hpp"
#include "visaccess/oracle/conservative_rule.hpp"
#include "visaccess/oracle/environment_chunks.hpp"
#include "visaccess/oracle/view.hpp"
#include "visaccess/world/world.hpp"

namespace visaccess {

class QueryProof {
public:
    // A body whose footprint has more environment triangles near it (before the cut-off)
    // is left to the oracle untried: clutter that close mostly blocks, and finding the
    // blocked pixel cost 0.07-0.16 ms a query against 600-1900 triangles (the report's
    // 1000 boxes in the sweeps and clutter clouds), more than the query it would save.
    static constexpr std::uint64_t max_environment_triangles = 512;
    // The target joined for the gripper is what the gripper is made to clear, and mostly
    // lies beyond it: a scanned target's 16k triangles, 1300-2400 of them under a parallel
    // gripper's footprint, are shown free in about 0.25 ms a query, where the oracle would
    // draw it and ask nine queries. Its triangles are counted over the footprint, on the
    // grid (their chunks' bounds reach farther), up to this many more; its chunks are
    // projected first (once a view) unless they hold more than max_projected_triangles.
    static constexpr std::uint64_t max_target_triangles = 4096;
    static constexpr std::uint64_t max_projected_triangles = 32768;

    // A free proof bounds at most this many squares, then gives up: a surface within the
    // tolerance along a long contact line (a box on its table, seen obliquely) takes tens
    // of thousands, costlier than the pass and query they would save.
    static constexpr std::size_t max_squares = 2048;
    // Tried against at most this many environment triangles near a footprint (nearest
    // chunks first), a blocked proof gives up: a free query costs every one of them.
    static constexpr std::uint64_t max_blocking_triangles = 4096;

    // The environment the next proofs are against: `env`, and `joined` when given (the
    // target, for the gripper), on `view`'s grid; before the first proof. Each must outlive
    // the proofs made on it.
    void use(const View& view, const Environment& env, const TriangleMesh* joined, double contact_tolerance);
    // True only where the query counts 0 on the plain pixel rule; false proves nothing.
    // The footprint is checked as the oracles check it (View::query_footprint throws).
    bool proves_free(const TriangleMesh& body, const Pose& pose);
    // Samples of the query proved occluded (at least 1, at most its count on the plain
    // pixel rule); 0 proves nothing. The footprint is checked as proves_free checks it.
    std::uint64_t proved_blocked(const TriangleMesh& body, const Pose& pose);
    // Before the view or environment in use goes out of scope: the next use() starts afresh.
    void forget();

private:
    struct GridTriangle {
        conservative::GridTriangle g;
        double x0, y0, x1, y1, zmin;  // its bounds on the grid, and its nearest depth
    };
    // One chunked part of the environment (an Environment, or the joined mesh) and, for the
    // view in use, the chunks its region may see and their triangles on the grid, projected
    // when a proof first needs them.
    struct Part {
        const void* source = nullptr;  // what it was made of
        std::shared_ptr<const ChunkedEnvironment> chunks;  // made at its first proof
        std::uint32_t generation = 0;          // of the view the rest is for
        std::vector<std::uint32_t> projected;  // per chunk: the generation it was projected in
        std::vector<std::uint32_t> first;      // per chunk: its first triangle in `triangles`
        std::vector<GridTriangle> triangles;
        // The chunks the view's region may see, when few: a proof tests those instead of the tree.
        std::optional<std::vector<std::uint32_t>> seen;
        bool seen_listed = false;  // whether `seen` was looked for, for this view
    };
    // Beyond this many chunks in a view's region, a proof searches the chunks' tree.
    static constexpr std::size_t max_listed_chunks = 256;
    // A triangle on the view's grid, with its bounds there and its nearest depth: from its
    // world vertices, or from vertices already on the grid.
    static GridTriangle on_grid(const View& view, const Vec3& a, const Vec3& b, const Vec3& c);
    static GridTriangle from_grid(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);
    // The body's vertices, posed, on the grid (body_grid_): each projected once, however many
    // triangles share it (a scanned target's 16k triangles share 8k vertices).
    void project_body(const TriangleMesh& body, const Pose& pose);
    GridTriangle body_triangle(const std::array<std::uint32_t, 3>& tri) const {
        return from_grid(body_grid_[tri[0]], body_grid_[tri[1]], body_grid_[tri[2]]);
    }
    static std::array<Vec3, 3> chunk_triangle(const ChunkedEnvironment& ce, std::uint32_t first);
    Part& part_of(const void* source, const Environment& env, const TriangleMesh* mesh);
    void refresh(Part& part);
    const GridTriangle* project(Part& part, std::uint32_t chunk);
    std::uint64_t near_footprint(Part& part, const View& near, std::vector<std::uint32_t>& chunks) const;
    bool free_over(int i, int j, int size, std::size_t depth);
    bool free_at_centre(int i, int j, std::size_t depth) const;
    bool planes_leave_room(int i, int j, int size, std::size_t depth) const;
    static constexpr double centre_margin = 1.0 / 16;  // pixels
    static constexpr double snap_room = 1.0 / 64;      // pixels a rasterizer may move a vertex, with room
    // The planes of a body and an environment triangle compared over a square: each
    // triangle's coverage grown, and its plane moved, by twice the 1/256 pixel of a
    // rasterizer's 8-bit sub-pixel grid (float grid coordinates err by 1e-3 pixel at the
    // largest grid; the GL oracle draws every query where GL_SUBPIXEL_BITS is less than 8).
    // Not 1/16: a box's side seen within a few degrees of edge-on changes depth by 10-20 mm
    // a pixel, and 1/16 pixel of that beyond its edge would lie deeper than its table.
    static constexpr double plane_margin = 1.0 / 128;
    // Beyond this many pairs of body and environment triangles over a square, its planes
    // are not compared (the square is split instead).
    static constexpr std::size_t max_plane_pairs = 4096;
    double clip_entry(int i, int j, int size) const;
    std::uint64_t blocked_by(const GridTriangle& t, bool closed) const;

    // What use() was given.
    const View* view_ = nullptr;
    const Environment* env_ = nullptr;
    const TriangleMesh* joined_ = nullptr;
    double tolerance_ = 0, room_lost_ = 0;
    Clip clip_;  // the environment's, grown by a pixel
    Clip inner_clip_;  // the environment's, shrunk by an eighth of a pixel (and Clip::slack)
    std::vector<conservative::GridTriangle> clip_box_;  // its workspace's faces on the grid
    Eigen::Vector3d sphere_centre_;                    // its sphere's centre on the grid
    std::uint32_t generation_ = 0;  // of the view in use: what parts hold for older ones is stale
    std::deque<Part> parts_;        // one per environment and joined mesh used (a deque: parts stay put)
    // A proof's footprint and triangles, and per level of squares those that reach the square there.
    PixelRect footprint_;
    std::vector<GridTriangle> body_;
    std::vector<Eigen::Vector3d> body_grid_;
    std::vector<const GridTriangle*> near_;
    std::vector<std::vector<const GridTriangle*>> body_at_, env_at_;
    std::size_t squares_left_ = 0;  // of the free proof under way
    std::vector<std::uint32_t> near_chunks_[2];  // per part used: the chunks near a footprint
    // A blocked proof's lattice of pixel centres, and per lattice point the deepest back
    // face of the body there, less its snapping room (-inf: none covers it).
    // One axis of it: its pixels, and per pixel of the footprint's (and one past it) the
    // first point at or past it, to find the points within a triangle's bounds in two
    // look-ups (a scanned body's every back face asks).
    struct LatticeAxis {
        std::vector<int> pixels;
        std::vector<std::uint8_t> first_at;
        int first = 0;
        void spread(int lo, int hi);  // up to 16 pixels spread over [lo, hi)
        // The points whose pixel centres lie in [lo, hi], as a range of their indices.
        std::pair<std::size_t, std::size_t> range(double lo, double hi) const;
        bool holds(int pixel) const;
    };
    LatticeAxis lattice_x_, lattice_y_;
    std::vector<double> lattice_depth_;
    std::vector<centre::Edges> body_edges_;  // of body_, where blocked_by tries centroids
    // A scanned body's triangles, tried by blocks of triangles near one another (their
    // numbers, a block after another, and each block's bounds in the body's frame).
    struct BodyBlocks {
        std::uint64_t fingerprint = 0;
        std::vector<std::uint32_t> triangles;
        std::vector<AlignedBox> bounds;
    };
    static std::shared_ptr<const BodyBlocks> blocks_of(const TriangleMesh& body);
};

}  // namespace visaccess
