#include "visaccess/oracle/view.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "visaccess/core/error.hpp"

namespace visaccess {

// Grid sizes and pixel coordinates are validated against View::max_edge at the boundary;
// this only keeps a conversion to int defined whatever the input.
static int to_pixels(double v) { return static_cast<int>(std::clamp(v, -1e9, 1e9)); }

View::View(const Vec3& direction, const AlignedBox& workspace, double resolution, double depth_margin)
    : f_(direction.normalized()), res_(resolution) {
    // The image's up is the world's z where possible, so pictures look natural.
    const Vec3 hint = std::abs(f_.z()) > 0.9 ? Vec3::UnitY() : Vec3::UnitZ();
    u_ = f_.cross(hint).normalized();
    v_ = u_.cross(f_);
    origin_ = workspace.centre();
    u_min_ = v_min_ = near_ = std::numeric_limits<double>::infinity();
    double u_max = -u_min_, v_max = -u_min_, far = -u_min_;
    for (const auto& c : workspace.corners()) {
        const Vec3 d = c - origin_;
        u_min_ = std::min(u_min_, d.dot(u_)); u_max = std::max(u_max, d.dot(u_));
        v_min_ = std::min(v_min_, d.dot(v_)); v_max = std::max(v_max, d.dot(v_));
        near_ = std::min(near_, d.dot(f_)); far = std::max(far, d.dot(f_));
    }
    near_ -= depth_margin;
    far_ = far + depth_margin;
    width_ = to_pixels(grid_cells(u_max - u_min_, res_));
    height_ = to_pixels(grid_cells(v_max - v_min_, res_));
    region_ = full();
}

Vec3 View::pixel_ray_origin(int i, int j) const {
    return origin_ + (u_min_ + (i + 0.5) * res_) * u_ + (v_min_ + (j + 0.5) * res_) * v_ + near_ * f_;
}

Eigen::Matrix4d View::clip_from_world() const {
    // x_clip = 2 (u.(p - o) - u_min) / (W res) - 1, likewise y; z_clip = 2 (f.(p - o) - near) / range - 1.
    const double sx = 2.0 / (width_ * res_), sy = 2.0 / (height_ * res_), sz = 2.0 / (far_ - near_);
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.block<1, 3>(0, 0) = sx * u_.transpose();
    m.block<1, 3>(1, 0) = sy * v_.transpose();
    m.block<1, 3>(2, 0) = sz * f_.transpose();
    m(0, 3) = -sx * (u_.dot(origin_) + u_min_) - 1.0;
    m(1, 3) = -sy * (v_.dot(origin_) + v_min_) - 1.0;
    m(2, 3) = -sz * (f_.dot(origin_) + near_) - 1.0;
    return m;
}

View View::coarsened_centres(int factor) const {
    if (factor < 1 || factor % 2 == 0) throw std::invalid_argument("coarsened_centres: the factor must be odd");
    View c = *this;
    const int half = (factor - 1) / 2;
    // Pixels I with factor I + half <= edge - 1.
    const auto kept = [&](int edge) { return edge > half ? (edge - 1 - half) / factor + 1 : 0; };
    c.res_ = factor * res_;
    c.width_ = kept(width_);
    c.height_ = kept(height_);
    c.region_ = c.full();
    return c;
}

View View::coarsened_squares(int factor) const {
    if (factor < 1) throw std::invalid_argument("coarsened_squares: the factor must be positive");
    View c = *this;
    c.res_ = factor * res_;
    c.width_ = (width_ + factor - 1) / factor;
    c.height_ = (height_ + factor - 1) / factor;
    c.region_ = c.full();
    return c;
}

View View::cropped_to_region() const {
    View c = *this;
    c.u_min_ += region_.x0 * res_;
    c.v_min_ += region_.y0 * res_;
    c.width_ = region_.width();
    c.height_ = region_.height();
    c.region_ = c.full();
    return c;
}

PixelRect View::footprint(const AlignedBox& box_world) const {
    if (box_world.empty()) return {};
    // The box's projection on each grid axis: its centre's, widened by the half extents
    // along that axis (the corners' bounds, up to rounding the pixel of slack dwarfs).
    const Vec3 half = 0.5 * (box_world.max - box_world.min);
    const Eigen::Vector3d g = to_grid(box_world.centre());
    const double hu = u_.cwiseAbs().dot(half) / res_, hv = v_.cwiseAbs().dot(half) / res_;
    const double x0 = g.x() - hu, x1 = g.x() + hu, y0 = g.y() - hv, y1 = g.y() + hv;
    // Pixel i's centre is at i + 0.5: covered centres lie in [x0 - 0.5, x1 - 0.5]; one pixel of slack.
    PixelRect r;
    r.x0 = std::clamp(to_pixels(std::ceil(x0 - 0.5)) - 1, 0, width_);
    r.y0 = std::clamp(to_pixels(std::ceil(y0 - 0.5)) - 1, 0, height_);
    r.x1 = std::clamp(to_pixels(std::floor(x1 - 0.5)) + 2, 0, width_);
    r.y1 = std::clamp(to_pixels(std::floor(y1 - 0.5)) + 2, 0, height_);
    return r;
}

PixelRect View::footprint(const AlignedBox& box_local, const Pose& pose) const {
    AlignedBox b;
    for (const auto& c : box_local.corners()) b.extend(pose * c);
    return footprint(b);
}

std::pair<double, double> View::depth_span(const AlignedBox& box_local, const Pose& pose) const {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& c : box_local.corners()) {
        const double d = f_.dot(pose * c - origin_) - near_;
        lo = std::min(lo, d);
        hi = std::max(hi, d);
    }
    return {lo, hi};
}

PixelRect View::query_footprint(const AlignedBox& box_local, const Pose& pose) const {
    const PixelRect rect = footprint(box_local, pose);
    if (!in_region(rect)) throw OracleFailure("a query's footprint leaves the view's region");
    // A nanometre of rounding: a body as deep as the limit's own box (an eroded target seen
    // along a turned axis: the same depth from other corners) may round one ulp past it. Far
    // below environment_cutoff's quarter pixel of slack, so it changes no count.
    constexpr double rounding = 1e-9;  // metres
    if (depth_span(box_local, pose).second > depth_limit_ + rounding)
        throw OracleFailure("a query's body reaches beyond the view's depth limit");
    return rect;
}

PixelRect View::picture_rect(const PixelRect& f) const {
    if (f.empty()) return f;
    const int m = std::max(12, std::max(f.width(), f.height()) / 4);
    return {std::max(f.x0 - m, region_.x0), std::max(f.y0 - m, region_.y0), std::min(f.x1 + m, region_.x1),
            std::min(f.y1 + m, region_.y1)};
}

PixelRect bounding_rect(const PixelRect& a, const PixelRect& b) {
    if (a.empty()) return b;
    if (b.empty()) return a;
    return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

PixelRect intersection(const PixelRect& a, const PixelRect& b) {
    const PixelRect r{std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
    return r.empty() ? PixelRect{} : r;
}

}  // namespace visaccess
