// The GL oracle's query pictures: a query's counts, environment and body depths read back pixel by pixel.
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "visaccess/core/error.hpp"
#include "visaccess/oracle/gl/gl_checks.hpp"
#include "visaccess/oracle/gl/gl_oracle_impl.hpp"

namespace visaccess::gl {

QueryPicture GlOracle::empty_picture(const PixelRect& rect) const {
    QueryPicture p;
    p.rect = rect;
    p.depth_range = static_cast<float>(view_->depth_range());
    return p;
}

// Two extra passes into the colour buffer over the picture's rect: passing fragments summed
// per pixel (the query's count, pixel by pixel), then the farthest back-face depth.
void GlOracle::fill_picture(const GpuMesh& gpu, const Program& program, const PixelRect& rect, GLuint64 samples,
                            QueryPicture& picture) {
    picture = empty_picture(rect);
    const auto n = static_cast<std::size_t>(rect.area());
    std::vector<float> buffer(n);
    const float range = picture.depth_range;
    glScissor(rect.x0, rect.y0, rect.width(), rect.height());
    const auto read = [&](GLenum format) {
        glReadPixels(rect.x0, rect.y0, rect.width(), rect.height(), format, GL_FLOAT, buffer.data());
    };
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    read(GL_DEPTH_COMPONENT);
    picture.env_depth.resize(n);
    // Beyond the environment cut-off the plain passes do not draw the environment whole
    // (chunks behind it are left out): none is shown there, as the ray caster casts no farther.
    const double limit = conservative_ ? std::numeric_limits<double>::infinity() : view_->environment_cutoff(tolerance_);
    for (std::size_t i = 0; i < n; ++i)
        picture.env_depth[i] = buffer[i] >= 1.0f || buffer[i] * range > limit ? std::numeric_limits<float>::infinity()
                                                                             : buffer[i] * range;

    glDrawBuffer(GL_COLOR_ATTACHMENT0);
    glEnable(GL_BLEND);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);  // scissored to the footprint
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ONE);
    glDrawElements(GL_TRIANGLES, gpu.index_count, GL_UNSIGNED_INT, nullptr);
    read(GL_RED);
    picture.occluded.resize(n);
    std::uint64_t total = 0;
    for (std::size_t i = 0; i < n; ++i) total += picture.occluded[i] = static_cast<std::uint32_t>(std::lround(buffer[i]));

    glClearColor(-1, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    glBlendEquation(GL_MAX);
    glUniform1i(program.write_depth, 1);
    glDrawElements(GL_TRIANGLES, gpu.index_count, GL_UNSIGNED_INT, nullptr);
    read(GL_RED);
    picture.body_depth.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        picture.body_depth[i] = buffer[i] < 0.0f ? std::numeric_limits<float>::infinity() : buffer[i] * range;

    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glDrawBuffer(GL_NONE);
    check_gl("query picture");
    if (total != samples)
        throw OracleFailure("query picture holds " + std::to_string(total) + " samples, the query " +
                            std::to_string(samples));
}

}  // namespace visaccess::gl
