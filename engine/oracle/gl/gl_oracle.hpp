#pragma once
#include <memory>

#include "visaccess/oracle/gl/gl_context.hpp"
#include "visaccess/oracle/oracle.hpp"

namespace visaccess {

// The paper's oracle: environment drawn with depth test LESS, then the body's back faces
// drawn with depth test GREATER inside a GL_SAMPLES_PASSED occlusion query.
// Throws ContextUnavailable when no context can be made.
std::unique_ptr<Oracle> make_gl_oracle(GlBackend backend);
// The GL renderer and version of a GL oracle ("" for another oracle).
std::string gl_renderer(const Oracle& oracle);

}  // namespace visaccess
