#pragma once
// A perspective, shaded picture of a scene and its analysis for the person who wrote it
// (visaccess render, analyze --images): scene_drawing.hpp's parts lit from a fixed light
// and drawn by an oracle (GL or the ray caster), lines and points over them with the
// oracle's depth, supersampled and filtered down, with a caption strip above (scene,
// target, answer; renderer and camera) and a legend strip below. Deterministic: the same
// world, result, camera and oracle give the same pixels.
#include <optional>
#include <string>

#include "visaccess/analysis/analysis.hpp"
#include "visaccess/oracle/oracle.hpp"
#include "visaccess/report/png.hpp"
#include "visaccess/report/scene_drawing.hpp"

namespace visaccess {

struct ScenePictureOptions {
    int width = 1024, height = 768;  // of the 3-D view (the strips come above and below it)
    std::optional<Vec3> eye = std::nullopt, look_at = std::nullopt;  // default: default_scene_camera()
    int supersample = 2;  // pixels per picture pixel along each axis, filtered down
};

// From above and in front (-y), turned a little toward +x, the whole workspace in view:
// its bounding sphere fills the vertical field of view.
PerspectiveCamera default_scene_camera(const World& world, int width, int height);

struct ScenePicture {
    RgbImage image{1, 1};
    PerspectiveCamera camera;  // of the 3-D view, at the picture's own size
    int view_top = 0;          // the 3-D view's first row in `image` (below the caption)
    std::string caption[2];    // the caption's two texts, drawn wrapped at " | " to the picture's width
    // Where world point p lands in `image` (column, row), if in front of the camera.
    std::optional<std::pair<int, int>> pixel_of(const Vec3& p) const;
};

// Caption line 1: "SCENE | target ID | ANSWER" (the answer: "accessible along D (sample K)",
// "not accessible", or "no analysis" without a result).
std::string scene_answer(const AnalysisResult* result);

// Throws OracleFailure where the oracle cannot draw, std::invalid_argument for a size out of
// [16, 4096] or an eye on its look-at point.
ScenePicture render_scene_picture(const World& world, const AnalysisResult* result, Oracle& oracle,
                                  const ScenePictureOptions& options = {});

}  // namespace visaccess
