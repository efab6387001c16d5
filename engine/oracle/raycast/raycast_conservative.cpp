// The ray caster's conservative mode: no rays, the rule evaluated on whole triangles (conservative_rule.hpp).
#include <algorithm>
#include <cstdint>
#include <vector>

#include "visaccess/oracle/conservative_rule.hpp"
#include "visaccess/oracle/raycast/raycast_oracle_impl.hpp"

namespace visaccess::raycast {

void RaycastOracle::ConservativeDepth::add(const View& view, const TriangleMesh& mesh) {
    for (const auto& tri : mesh.triangles) {
        const conservative::GridTriangle t =
            conservative::to_grid(view, mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]);
        const PixelRect r = conservative::candidate_pixels(t, region);
        for (int y = r.y0; y < r.y1; ++y)
            for (int x = r.x0; x < r.x1; ++x)
                if (conservative::overlaps_pixel(t, x, y)) {
                    float& d = at(x, y);
                    d = std::min(d, static_cast<float>(conservative::depth_bound(t, x, y, true)));
                }
    }
}

const TriangleMesh& RaycastOracle::cut(const TriangleMesh& mesh) { return cut_.get(mesh, clip_, view_->resolution() / 8); }

// The conservative rule for one query: each back-face triangle (clockwise in the grid) at
// each pixel whose square it overlaps is a sample, occluded when its far bound lies more
// than the tolerance behind the pixel's environment depth.
std::uint64_t RaycastOracle::conservative_samples(const TriangleMesh& body, const Pose& pose, QueryPicture* picture) {
    const View& view = *view_;
    ConservativeDepth& env = *conservative_env_;
    const PixelRect footprint = view.query_footprint(body.bounds(), pose);
    if (picture) {
        picture->rect = view.picture_rect(footprint);
        const auto n = static_cast<std::size_t>(picture->rect.area());
        picture->env_depth.assign(n, kNoHit);
        picture->body_depth.assign(n, kNoHit);
        picture->occluded.assign(n, 0);
        for (int y = picture->rect.y0; y < picture->rect.y1; ++y)
            for (int x = picture->rect.x0; x < picture->rect.x1; ++x) picture->env_depth[picture->index(x, y)] = env.at(x, y);
    }
    std::uint64_t total = 0;
    for (const auto& tri : body.triangles) {
        const conservative::GridTriangle t = conservative::to_grid(
            view, pose * body.vertices[tri[0]], pose * body.vertices[tri[1]], pose * body.vertices[tri[2]]);
        if (!t.back_facing()) continue;
        const PixelRect r = conservative::candidate_pixels(t, footprint);
        for (int y = r.y0; y < r.y1; ++y)
            for (int x = r.x0; x < r.x1; ++x) {
                if (!conservative::overlaps_pixel(t, x, y)) continue;
                const double far = conservative::depth_bound(t, x, y, false);
                const bool occluded = far - tolerance_ > double(env.at(x, y));
                total += occluded;
                if (picture) {
                    const std::size_t i = picture->index(x, y);
                    picture->occluded[i] += occluded;
                    float& b = picture->body_depth[i];
                    b = b == kNoHit ? static_cast<float>(far) : std::max(b, static_cast<float>(far));
                }
            }
    }
    return total;
}

}  // namespace visaccess::raycast
