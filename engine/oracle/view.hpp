#pragma once
// The orthographic view along an access direction and its pixel grid. Both oracles use
// this one definition, so a disagreement between them is a rendering fact, never a
// framing accident.
//
// Frame: forward f = the access direction; right u and up v with u x v = -f (a right-handed
// eye frame looking down its -z, as OpenGL's). Pixel (i, j) has its centre at
//   origin + (u_min + (i + 0.5) res) u + (v_min + (j + 0.5) res) v,
// j = 0 at the bottom. Depth is the distance along f from the near plane, in metres.
#include <Eigen/Core>

#include <limits>
#include <utility>

#include "visaccess/core/mesh.hpp"
#include "visaccess/world/world.hpp"

namespace visaccess {

struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // half-open [x0, x1) x [y0, y1)
    int width() const { return x1 - x0; }
    int height() const { return y1 - y0; }
    bool empty() const { return x1 <= x0 || y1 <= y0; }
    long long area() const { return empty() ? 0 : static_cast<long long>(width()) * height(); }
    bool operator==(const PixelRect&) const = default;
};

class View {
public:
    // The grid covers the workspace's projection; the depth range covers the workspace
    // and `depth_margin` metres more on each side (room for the tested bodies).
    View(const Vec3& direction, const AlignedBox& workspace, double resolution, double depth_margin);

    const Vec3& forward() const { return f_; }
    const Vec3& right() const { return u_; }
    const Vec3& up() const { return v_; }
    const Vec3& origin() const { return origin_; }
    double resolution() const { return res_; }
    int width() const { return width_; }
    int height() const { return height_; }
    double depth_range() const { return far_ - near_; }

    // Ray of pixel (i, j): starts on the near plane, runs along forward().
    Vec3 pixel_ray_origin(int i, int j) const;
    // Grid coordinates (pixel units, continuous) and depth of a world point (inline: the
    // CPU proofs project every vertex of a scanned body with it).
    Eigen::Vector3d to_grid(const Vec3& p) const {
        const Vec3 d = p - origin_;
        return {(d.dot(u_) - u_min_) / res_, (d.dot(v_) - v_min_) / res_, d.dot(f_) - near_};
    }
    // World point -> OpenGL clip space (x, y, z in [-1, 1]; depth increasing along f).
    Eigen::Matrix4d clip_from_world() const;
    // Pixels whose centres may be covered by the box's projection, clamped to the grid.
    PixelRect footprint(const AlignedBox& box_world) const;
    PixelRect footprint(const AlignedBox& box_local, const Pose& pose) const;
    PixelRect full() const { return {0, 0, width_, height_}; }
    // The pixels that queries of this view may touch (all, unless narrowed): oracles may
    // draw the environment only there. A query whose footprint leaves it is a logic error.
    const PixelRect& region() const { return region_; }
    void narrow_region(const PixelRect& region) { region_ = region; }
    // The depth no back face of this view's queries lies beyond (+inf unless narrowed):
    // environment wholly farther cannot block a sample, so oracles may leave it out. A query
    // whose body reaches past it is a logic error, as one leaving the region.
    double depth_limit() const { return depth_limit_; }
    void narrow_depth(double depth) { depth_limit_ = depth; }
    // The depth beyond which the environment cannot make a sample pass, and oracles may
    // leave it out: a back face at depth d <= depth_limit() counts only where the
    // environment lies nearer than d - contact_tolerance (so a table under the target,
    // behind its bottom face, is never drawn), with a quarter pixel of slack for the float
    // depths of the rasterizer (thousands of times their rounding at any grid accepted).
    double environment_cutoff(double contact_tolerance) const {
        return depth_limit_ - contact_tolerance + 0.25 * res_;
    }
    // The depth range of a box's corners (the box in its own frame, placed at `pose`).
    std::pair<double, double> depth_span(const AlignedBox& box_local, const Pose& pose = Pose::Identity()) const;
    // The footprint of a query's body (its bounds, placed at `pose`); throws OracleFailure
    // when the body leaves the region or reaches beyond the depth limit.
    PixelRect query_footprint(const AlignedBox& box_local, const Pose& pose) const;
    // A query's footprint with some surroundings, inside the region: what pictures show.
    PixelRect picture_rect(const PixelRect& footprint) const;
    bool in_region(const PixelRect& r) const {
        return r.empty() || (r.x0 >= region_.x0 && r.y0 >= region_.y0 && r.x1 <= region_.x1 && r.y1 <= region_.y1);
    }

    // Coarser grids over the same frame and depth range, `factor` pixels of this grid per
    // pixel edge (region: the whole coarse grid). Each keeps a property that lets a count on
    // it decide a count on this grid (analysis.counts: fast):
    // - coarsened_centres (odd factor): pixel I's centre is this grid's pixel
    //   factor I + (factor - 1) / 2, and only pixels whose centres lie on this grid are kept,
    //   so its samples are some of this grid's;
    // - coarsened_squares: pixel I's square is the union of this grid's pixels
    //   factor I ... factor I + factor - 1, and the squares cover this grid (they may reach past it).
    View coarsened_centres(int factor) const;
    View coarsened_squares(int factor) const;
    // The same pixel centres, the grid cut to the region: pixel (i, j) here is pixel
    // (region.x0 + i, region.y0 + j) of this grid, and the region is the whole new grid. An
    // oracle sizes its buffers by the region's far corner, so a view of a small target
    // anywhere in a large workspace (an accessibility map's thousand views) costs a buffer
    // of the target's size.
    View cropped_to_region() const;

    // The largest grid edge accepted, in pixels: the world's limit (world/world.hpp).
    static constexpr int max_edge = max_grid_pixels;

private:
    Vec3 f_, u_, v_, origin_;
    double res_;
    double u_min_, v_min_, near_, far_;
    int width_, height_;
    PixelRect region_;
    double depth_limit_ = std::numeric_limits<double>::infinity();
};

// The smallest rect holding both.
PixelRect bounding_rect(const PixelRect& a, const PixelRect& b);
// The pixels in both (empty when they do not meet).
PixelRect intersection(const PixelRect& a, const PixelRect& b);

}  // namespace visaccess
