#pragma once
// What a scene picture shows (visaccess render), in world coordinates, before any camera:
// the workspace as lines, planes, obstacles, octree cells by level, captured points by what
// the pipeline made of them, the objects with the target highlighted, the sensor's frustum,
// and, with a result, an arrow per access direction at the target (its verdict's colour)
// and the gripper at the chosen sample. Each solid part keeps its base colour; the picture
// lights it (scene_picture.hpp).
#include <optional>
#include <string>
#include <vector>

#include "visaccess/analysis/analysis.hpp"
#include "visaccess/report/drawing.hpp"
#include "visaccess/world/world.hpp"

namespace visaccess {

// The colours of a scene picture (its legend says them in words).
namespace scene_colours {
inline constexpr Rgb background{248, 248, 250}, workspace{130, 130, 140}, plane{214, 196, 160},
    obstacle{150, 152, 162}, object{112, 150, 205}, target{250, 196, 30}, gripper{168, 120, 222},
    accessible{40, 170, 70}, gripper_blocked{245, 140, 20}, blocked{215, 35, 35}, not_evaluated{150, 150, 150},
    frustum{60, 70, 210}, plane_point{150, 110, 60}, object_point{215, 80, 150}, obstacle_point{40, 40, 48},
    axis_x{220, 30, 30}, axis_y{30, 150, 40}, axis_z{40, 70, 225}, ink{25, 25, 30};
// Octree cells by level (OctreeSettings::levels index; beyond the list, the last).
Rgb cell(std::size_t level);
}  // namespace scene_colours

struct DrawnSolid {
    std::string what;  // "target", "object", "obstacle", "plane", "cells", "arrow -y", "gripper"
    TriangleMesh mesh;  // world frame
    Rgb colour;
};
struct DrawnLine {
    Vec3 a, b;
    Rgb colour;
    bool always_visible = false;  // drawn over everything (axes, scale bar), else depth-tested
};
struct DrawnPoint {
    Vec3 p;
    Rgb colour;
};
struct DrawnLabel {
    Vec3 anchor;  // the text's left end, vertically centred
    std::string text;
    Rgb colour;
};

struct SceneDrawing {
    std::vector<DrawnSolid> solids;
    std::vector<DrawnLine> lines;
    std::vector<DrawnPoint> points;
    std::vector<DrawnLabel> labels;
    double scale_bar = 0;  // metres: the length of the scale bar drawn (for its label)
};

// What the analysis said of one access direction, as its arrow's colour: accessible,
// retrievable but no gripper sample fits, not retrievable, or not evaluated (far mode).
Rgb verdict_colour(const DirectionResult& d);

// `result` (optional) must be of this world (its directions name the target's access).
SceneDrawing draw_scene(const World& world, const AnalysisResult* result);

// The nice length (1, 2 or 5 times a power of ten) at most `limit` metres.
double nice_length(double limit);

}  // namespace visaccess
