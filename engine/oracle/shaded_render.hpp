#pragma once
// Perspective pictures of a scene for people (visaccess render), drawn by an oracle: flat
// coloured triangles with a depth test, nothing else. The colours come shaded already (the
// report layer lights them), so every oracle that draws them gives the same picture.
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "visaccess/core/mesh.hpp"

namespace visaccess {

using Rgb8 = std::array<std::uint8_t, 3>;

// Triangles to draw, each with its own colour.
struct ShadedScene {
    std::vector<std::array<Vec3, 3>> triangles;  // world frame
    std::vector<Rgb8> colours;                   // one per triangle
    Rgb8 background{255, 255, 255};
    // Appends `mesh` (any winding: pictures draw both sides) in one colour.
    void add(const TriangleMesh& mesh, Rgb8 colour);
};

// A pinhole camera: right-handed, `up` on the image's vertical, pixel (0, 0) the top left.
struct PerspectiveCamera {
    Vec3 eye = Vec3(1, -1, 1), look_at = Vec3::Zero(), up = Vec3::UnitZ();
    double fov_y = 0.6981317007977318;  // vertical field of view, radians (40 degrees)
    int width = 1200, height = 900;
    double near = 0.01, far = 100.0;  // metres along the view axis

    Vec3 forward() const;  // unit, eye toward look_at
    Vec3 right() const;    // unit, the image's +x
    Vec3 image_up() const; // unit, the image's -y (rows go down)
    // Where p lands: (column, row, depth along the view axis), pixel centres at +0.5; nothing
    // behind the near plane.
    std::optional<Vec3> project(const Vec3& p) const;
    // The unit ray through the centre of pixel (x, y).
    Vec3 ray(int x, int y) const;
    // Column-major OpenGL clip-from-eye-offset matrix: world point p is drawn as
    // M * (p - eye, 1), so floats hold offsets from the eye, not far-off world coordinates.
    std::array<float, 16> clip_from_eye_offset() const;
    // The same camera with every pixel dimension scaled by `factor` (supersampling).
    PerspectiveCamera scaled(int factor) const;
};

// What an oracle drew: colour and, per pixel, the depth along the view axis of the nearest
// triangle (+inf where none: the background).
struct RenderedFrame {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;  // row-major, top row first
    std::vector<float> depth;
    static constexpr float nothing = std::numeric_limits<float>::infinity();
};

}  // namespace visaccess
