#pragma once
// Pictures of queries a person can read, like the paper's Figs. 4 and 5. A query picture
// has a caption strip (scene, direction, body, sample, occluded count, verdict), three
// titled panels over the query's footprint seen along the access direction (image up =
// the view's up):
//   1. the environment's depth (near bright, far dark; no environment: dark blue), with
//      the tested body's outline in yellow,
//   2. the tested body's back faces, by depth,
//   3. both, with the back-face samples behind the environment in red (free ones green),
// and a scale bar in cm. Small footprints are scaled up (nearest neighbour) to a minimum
// size. An overview shows every direction of one analysis side by side.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "visaccess/oracle/oracle.hpp"
#include "visaccess/report/drawing.hpp"
#include "visaccess/report/png.hpp"

namespace visaccess {

// What a query picture says in words.
struct PictureLabels {
    std::string scene, direction, body;  // body: "object" or "gripper"
    std::optional<std::size_t> sample;   // the gripper's contact sample
    double resolution = 0;               // metres per grid pixel, for the scale bar
    double stand_off = 0, grown = 0;     // a quality or clearance step's gripper, metres
};

RgbImage render_query_picture(const QueryPicture& picture, const PictureLabels& labels);

// A query picture's caption, as render_query_picture draws it: `line1` (scene, direction,
// body, sample, step) at (picture_pad, picture_pad), `line2` (the occluded count and the
// verdict; red when blocked, green when free) one text line and 6 pixels below, both at
// picture_text_scale on the caption strip's colour.
struct QueryCaption {
    std::string line1, line2;
    bool blocked = false;
};
QueryCaption query_caption(const QueryPicture& picture, const PictureLabels& labels);
inline constexpr int picture_text_scale = 2;  // 12 x 16 pixels a character
inline constexpr int picture_pad = 8;
inline constexpr Rgb picture_caption_background{235, 235, 240};

// One direction of an overview: the target's query picture and what the analysis said.
struct OverviewPanel {
    std::string direction;
    QueryPicture picture;  // of the object query
    double resolution = 0;
    std::uint64_t occluded = 0;
    std::string verdict;  // "accessible", "blocked: 84000 occluded", ...
};

// Every direction's environment seen along it, the target outlined, its verdict beneath.
RgbImage render_overview(const std::string& scene, const std::vector<OverviewPanel>& panels);

// Where two oracles differ over the same footprint, per pixel over environment grey:
// occluded for `a` only (magenta), for `b` only (cyan), for both with equal counts (red),
// for both with different layer counts (yellow).
RgbImage render_difference_picture(const QueryPicture& a, const QueryPicture& b);

// "q03_-y_gripper_s4.png": query order first, so a folder lists in the order tried.
std::string query_picture_name(std::size_t sequence, const std::string& direction, const std::string& body,
                               const std::string& sample_suffix);

}  // namespace visaccess
