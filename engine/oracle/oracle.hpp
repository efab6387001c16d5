#pragma once
// The one question both oracles answer, on one pixel grid: how many back-face samples of
// a body, at a pose, lie behind the prepared environment by more than the contact
// tolerance? Every back-face layer counts (as GL_SAMPLES_PASSED counts fragments).
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "visaccess/core/error.hpp"
#include "visaccess/oracle/shaded_render.hpp"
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

// One query of a batch: `body` (its own frame) placed at `pose`.
struct BodyQuery {
    const TriangleMesh* body = nullptr;
    Pose pose = Pose::Identity();
};

class Oracle {
public:
    virtual ~Oracle() = default;
    virtual std::string name() const = 0;  // "gl" or "raycast"
    // What answers the queries, for the result's `renderer` (GL: its backend, renderer and
    // version); an oracle with nothing more to say is described by its name.
    virtual std::string renderer() const { return name(); }

    // Whether its counts answer the question above on the view's pixel grid, so that the
    // analysis's CPU proofs (oracle/query_proof.hpp: a 0 proved free, samples proved
    // occluded) may answer for it. A peer that answers another question (FCL's exact sweeps:
    // 1 for a collision) says no, and so does a rasterizer that snaps vertices more coarsely
    // than the proofs leave room for (the GL oracle below 8 sub-pixel bits): every query
    // reaches it.
    virtual bool counts_on_the_grid() const { return true; }
    // From the next prepare() on: count by the conservative pixel rule (conservative_rule.hpp)
    // instead of at pixel centres. Oracles without it refuse to be set.
    virtual void set_conservative(bool on) {
        if (on) throw OracleFailure("the " + name() + " oracle has no conservative mode");
    }
    // A view the oracle is about to be asked to prepare (the analysis tells every view of a
    // run before the first): it may size its buffers once for all of them (GL: its
    // framebuffer, which llvmpipe zeroes whenever it is allocated). A reserve() after a
    // prepare() starts another run: the views reserved before were the last run's. No count
    // depends on it.
    virtual void reserve(const View& view) { (void)view; }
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
    // The counts of every query, in order, on the prepared environment: the numbers
    // occluded_samples() gives one by one, but an oracle may issue them all before reading
    // any (GL waits on the rasterizer once) or answer them side by side (the ray caster).
    // Throws OracleFailure rather than report a failed query. Without an override, one by one.
    virtual std::vector<std::uint64_t> batch_occluded_samples(std::span<const BodyQuery> queries) {
        std::vector<std::uint64_t> counts;
        counts.reserve(queries.size());
        for (const BodyQuery& q : queries) counts.push_back(occluded_samples(*q.body, q.pose));
        return counts;
    }
    // Queries asked now, on the prepared environment, whose counts are read later: collect()
    // gives the counts of every query submitted since the last collect(), in order, however
    // many prepare()s came between. GL issues them and waits once, in collect(), so the
    // environments of several views are drawn before the first read-back. Without an
    // override, each submission is counted at once. Throws OracleFailure rather than report
    // a failed query (and then forgets what was submitted).
    virtual void submit(std::span<const BodyQuery> queries) {
        const std::vector<std::uint64_t> counts = batch_occluded_samples(queries);
        submitted_.insert(submitted_.end(), counts.begin(), counts.end());
    }
    virtual std::vector<std::uint64_t> collect() { return std::exchange(submitted_, {}); }
    // A perspective picture of `scene` for people (report/scene_picture.hpp), drawn with the
    // oracle's own machinery (GL: its context; the ray caster: its rays). It leaves the
    // oracle as it was: the next prepare() and queries count as if it had not been called.
    // Throws OracleFailure where the oracle cannot draw one or the picture is too large.
    virtual RenderedFrame render(const ShadedScene& scene, const PerspectiveCamera& camera) {
        (void)scene, (void)camera;
        throw OracleFailure("the " + name() + " oracle cannot draw scene pictures");
    }

private:
    std::vector<std::uint64_t> submitted_;  // the default submit()'s counts, until collect()
};

}  // namespace visaccess
