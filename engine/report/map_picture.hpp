#pragma once
// Pictures of an accessibility map (analysis/access_map.hpp) a person reads at a glance.
// The sphere of ways out (the target pulled out along w = -d, d the access direction) in
// Lambert azimuthal equal-area projection, two discs: left the ways out with w_z >= 0
// (leaving upward), right those with w_z < 0, both seen from above (world x right, y up),
// so equal areas of picture are equal solid angles. Each pixel takes the verdict of the
// map direction nearest it (free green, blocked red); the world axes are marked at the
// rims and centres; the target's stored access directions are ringed and labelled with the
// analysis's verdict (and the map's, where the nearest direction says otherwise). A caption
// gives the scene, target, N, free fraction, oracle and time. PNG (the project's writer and
// font) and SVG (one dot per direction, the same layout).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "visaccess/analysis/access_map.hpp"
#include "visaccess/report/png.hpp"

namespace visaccess {

// Where the way out `w` (unit) lies on the picture's discs: disc 0 (w_z >= 0) or 1, and
// the point in the unit disc (x right, y up): Lambert's r = sqrt(1 - |w_z|) times (w_x, w_y)/|w_xy|.
struct DiscPoint {
    int disc = 0;
    double x = 0, y = 0;
};
DiscPoint project_way_out(const Vec3& w);
// The inverse: the way out at a point of a disc (nullopt outside the unit disc).
std::optional<Vec3> unproject_way_out(int disc, double x, double y);

// Where the PNG's discs lie (for tests and overlays): centres and radius in pixels.
struct MapPictureLayout {
    int radius = 170, margin = 40;
    int width = 0, height = 0, top = 0;
    int cx(int disc) const { return margin + radius + disc * (2 * radius + 2 * margin); }
    int cy() const { return top + radius; }
};
MapPictureLayout map_picture_layout(std::size_t caption_lines);

// The caption's lines, as both pictures write them.
std::vector<std::string> map_caption(const AccessMap& map, const std::vector<StoredAccessVerdict>& access);

RgbImage render_map_picture(const AccessMap& map, const std::vector<StoredAccessVerdict>& access);
std::string render_map_svg(const AccessMap& map, const std::vector<StoredAccessVerdict>& access);

}  // namespace visaccess
