// The GL oracle's occlusion queries: one body's back faces drawn per query, batched, submitted and collected.
#include <cstdint>
#include <span>
#include <vector>

#include "visaccess/core/timers.hpp"
#include "visaccess/oracle/gl/gl_checks.hpp"
#include "visaccess/oracle/gl/gl_oracle_impl.hpp"

namespace visaccess::gl {
namespace {

Counter queries_issued("gl.queries_issued");  // occlusion queries run (not those that count 0 undrawn)

}  // namespace

std::uint64_t GlOracle::occluded_samples(const TriangleMesh& body, const Pose& pose, QueryPicture* picture) {
    if (!picture) {
        const BodyQuery query{&body, pose};
        return batch_occluded_samples({&query, 1})[0];
    }
    require_prepared();
    const PixelRect rect = footprint(body, pose);
    if (rect.empty()) {
        *picture = empty_picture(rect);
        return 0;
    }
    const QueriesTaken taken(used_);
    extend_drawn(view_->region());  // pictures read depth around the footprint, drawn or not
    ensure_colour();
    const GLuint query = take_query();
    begin_queries();
    const Program& program = issue(body, pose, rect, query);
    const GLuint64 samples = read_query(query);
    fill_picture(upload(body), program, view_->picture_rect(rect), samples, *picture);
    end_queries();
    return samples;
}

// Every query is issued before the first result is read: the rasterizer works through
// them all and the oracle waits on it once, not once per query.
std::vector<std::uint64_t> GlOracle::batch_occluded_samples(std::span<const BodyQuery> queries) {
    const QueriesTaken taken(used_);
    return read_all(issue_all(queries));
}

// Issued now, read in collect(): views prepared in between draw into the same depth
// buffer after these queries in GL's command order, so each query counts against the
// environment it was issued on.
void GlOracle::submit(std::span<const BodyQuery> queries) {
    try {
        const std::vector<GLuint> issued = issue_all(queries);
        pending_.insert(pending_.end(), issued.begin(), issued.end());
    } catch (...) {
        forget_submitted();
        throw;
    }
}

std::vector<std::uint64_t> GlOracle::collect() {
    try {
        const std::vector<std::uint64_t> counts = read_all(pending_);
        forget_submitted();
        return counts;
    } catch (...) {
        forget_submitted();
        throw;
    }
}

void GlOracle::forget_submitted() {
    pending_.clear();
    used_ = 0;
}

// Issues every query on the prepared environment, each on a query object after those in
// use: per query its object, or 0 (never a query object) where it counts 0 undrawn: its
// footprint misses every pixel drawn into the depth buffer since prepare(). Elsewhere the
// depth is cleared to the far plane, which no fragment lies beyond, so the query draws
// only over what was drawn: the same count. Every footprint is checked before anything
// is issued.
std::vector<GLuint> GlOracle::issue_all(std::span<const BodyQuery> queries) {
    require_prepared();
    std::vector<PixelRect> rects;
    rects.reserve(queries.size());
    for (const BodyQuery& q : queries) rects.push_back(intersection(footprint(*q.body, q.pose), drawn_));
    std::vector<GLuint> issued(queries.size(), 0);
    begin_queries();
    for (std::size_t i = 0; i < queries.size(); ++i)
        if (!rects[i].empty()) issue(*queries[i].body, queries[i].pose, rects[i], issued[i] = take_query());
    end_queries();
    return issued;
}

std::vector<std::uint64_t> GlOracle::read_all(const std::vector<GLuint>& issued) {
    std::vector<std::uint64_t> counts;
    counts.reserve(issued.size());
    for (const GLuint query : issued) counts.push_back(query ? read_query(query) : 0);
    return counts;
}

// The next free occlusion query object; made when every one is in use, and kept.
GLuint GlOracle::take_query() {
    if (used_ == queries_.size()) {
        queries_.push_back(0);
        glGenQueries(1, &queries_.back());
        check_gl("occlusion query objects");
    }
    return queries_[used_++];
}

// The pixels a query may count (the body's footprint), which must lie in the view's region.
PixelRect GlOracle::footprint(const TriangleMesh& body, const Pose& pose) const {
    return view_->query_footprint(body.bounds(), pose);
}

// The state every query of a batch shares: the environment's depth tested, not written.
void GlOracle::begin_queries() {
    glEnable(GL_SCISSOR_TEST);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_FALSE);
    glDrawBuffer(GL_NONE);
}

void GlOracle::end_queries() const {
    glDisable(GL_CULL_FACE);
    glDepthMask(GL_TRUE);
    const PixelRect& region = view_->region();
    glScissor(region.x0, region.y0, region.width(), region.height());
    check_gl("occlusion queries");
}

// Draws one body's back faces over its footprint `rect` inside `query`; returns the
// program it drew with (pictures draw again with it).
const Program& GlOracle::issue(const TriangleMesh& body, const Pose& pose, const PixelRect& rect, GLuint query) {
    const GpuMesh& gpu = upload(body);
    const Program& program = conservative_ ? conservative_body_.get() : body_.get();
    glUseProgram(program.id);
    set_matrix(program.clip_from_model, view_->clip_from_world() * pose.matrix());
    glUniform1i(program.write_depth, 0);
    if (conservative_) {
        set_conservative_uniforms(program, 1);
        glUniform1f(program.tolerance_depth, static_cast<float>(tolerance_ / view_->depth_range()));
        glDisable(GL_CULL_FACE);  // the geometry shader keeps back faces only
    } else {
        glUniform1f(program.depth_offset, static_cast<float>(2.0 * tolerance_ / view_->depth_range()));
        glEnable(GL_CULL_FACE);
        glCullFace(GL_FRONT);  // back faces only
    }
    // The query costs only the pixels of the body's footprint; counts are unchanged.
    glScissor(rect.x0, rect.y0, rect.width(), rect.height());
    glBindVertexArray(gpu.vao);
    glBeginQuery(GL_SAMPLES_PASSED, query);
    queries_issued.add();
    glDrawElements(GL_TRIANGLES, gpu.index_count, GL_UNSIGNED_INT, nullptr);
    triangles_drawn.add(static_cast<std::uint64_t>(gpu.index_count / 3));
    glEndQuery(GL_SAMPLES_PASSED);
    check_gl("occlusion query");
    return program;
}

// Waits for the query's result; a failed wait throws, never reads as 0.
GLuint64 GlOracle::read_query(GLuint query) {
    GLuint64 samples = 0;
    glGetQueryObjectui64v(query, GL_QUERY_RESULT, &samples);
    check_gl("occlusion query result");
    return samples;
}

}  // namespace visaccess::gl
