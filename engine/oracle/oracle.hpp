#pragma once
// The one question both oracles answer, on one pixel grid: how many back-face samples of
// a body, at a pose, lie behind the prepared environment by more than the contact
// tolerance? Every back-face layer counts (as GL_SAMPLES_PASSED counts fragments).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "visaccess/core/error.hpp"
#include "visaccess/oracle/view.hpp"
#include "visaccess/world/world.hpp"

namespace visaccess {

// Per-pixel detail of one query over its footprint, for pictures and diffs.
struct QueryPicture {
    PixelRect rect;                  // View::picture_rect of the footprint, in grid pixels
    std::vector<float> env_depth;    // metres from the near plane; +inf where no environment
    std::vector<float> body_depth;   // farthest back-face depth; +inf where the body has none
    std::vector<std::uint32_t> occluded;  // occluded back-face samples per pixel
    float depth_range = 0.0f;        // the view's depth range, for scaling pictures
    std::size_t index(int x, int y) const {
        return static_cast<std::size_t>(y - rect.y0) * rect.width() + (x - rect.x0);
    }
};

class Oracle {
public:
    virtual ~Oracle() = default;
    virtual std::string name() const = 0;  // "gl" or "raycast"

    // From the next prepare() on: count by the conservative pixel rule (conservative_rule.hpp)
    // instead of at pixel centres. Oracles without it refuse to be set.
    virtual void set_conservative(bool on) {
        if (on) throw OracleFailure("the " + name() + " oracle has no conservative mode");
    }
    // Fixes the view and draws the environment (one pass, reused by the queries after it).
    virtual void prepare(const View& view, const Environment& env, double contact_tolerance) = 0;
    // Adds one more mesh (clipped as the environment) to the prepared environment.
    virtual void add_to_environment(const TriangleMesh& mesh_world) = 0;
    // Oracles cache GPU buffers and BVHs by the meshes' fingerprint(): one oracle may serve
    // any number of worlds, one after the other.
    // Occluded back-face samples of `body` (its own frame) placed at `pose`. With a
    // picture, also fills it. Throws OracleFailure rather than report a failed query.
    virtual std::uint64_t occluded_samples(const TriangleMesh& body, const Pose& pose,
                                           QueryPicture* picture = nullptr) = 0;
};

}  // namespace visaccess
