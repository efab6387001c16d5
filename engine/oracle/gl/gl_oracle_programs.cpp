// The GL oracle's shader programs: the GLSL of its passes, and how each is linked or read back.
#include "visaccess/oracle/gl/gl_oracle_programs.hpp"

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "visaccess/core/error.hpp"
#include "visaccess/core/timers.hpp"
#include "visaccess/oracle/conservative_rule.hpp"
#include "visaccess/oracle/gl/gl_checks.hpp"

namespace visaccess::gl {
namespace {

Counter programs_compiled("gl.programs_compiled");  // from GLSL
Counter programs_read("gl.programs_read");          // from binaries kept by an earlier oracle (program_store.hpp)

}  // namespace

// The environment: world positions in, fragments outside the workspace or the locality
// sphere discarded (per fragment, so a body straddling the boundary is cut exactly).
const char* env_vertex_shader = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 clip_from_model;
out vec3 world;
void main() {
    world = position;
    gl_Position = clip_from_model * vec4(position, 1.0);
})";

const char* env_fragment_shader = R"(#version 330 core
in vec3 world;
uniform vec3 clip_min;
uniform vec3 clip_max;
uniform vec4 sphere;  // centre, radius; radius < 0: no sphere
void main() {
    if (any(lessThan(world, clip_min)) || any(greaterThan(world, clip_max))) discard;
    if (sphere.w >= 0.0 && distance(world, sphere.xyz) > sphere.w) discard;
})";

// The same without clipping, for meshes wholly inside the clip region: without a discard
// the rasterizer may test depth before shading.
const char* env_unclipped_fragment_shader = R"(#version 330 core
void main() {})";

// The tested body: moved toward the camera by the contact tolerance. Orthographic depth
// is linear, so a tolerance in metres is an exact, constant depth offset.
const char* body_vertex_shader = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 clip_from_model;
uniform float depth_offset;
out float true_depth;
void main() {
    vec4 p = clip_from_model * vec4(position, 1.0);
    true_depth = 0.5 * p.z + 0.5;
    p.z -= depth_offset;
    gl_Position = p;
})";

// Only for pictures: 1 per passing fragment (summed by blending), or the body's depth (max-blended).
const char* body_fragment_shader = R"(#version 330 core
in float true_depth;
uniform int write_depth;
out float value;
void main() { value = write_depth == 1 ? true_depth : 1.0; })";

namespace {

// Conservative mode (conservative_rule.hpp): each triangle becomes its pixel-space bounding
// box grown by half a pixel, so that every pixel whose square it may touch gets a fragment;
// the fragment shader keeps those whose square it overlaps and writes the rule's depth
// bound. Back-face culling happens here, on the original triangle (the emitted box has its
// own winding): `cull` 1 keeps clockwise (back-facing) triangles only.
const char* conservative_geometry_header = R"(#version 330 core
layout(triangles) in;
layout(triangle_strip, max_vertices = 4) out;
uniform vec2 viewport;
uniform int cull;
flat out vec2 p0;
flat out vec2 p1;
flat out vec2 p2;
flat out vec3 zs;
)";
const char* conservative_geometry_main = R"(
void main() {
    vec2 q[3];
    vec3 z;
    for (int k = 0; k < 3; ++k) {
        vec3 ndc = gl_in[k].gl_Position.xyz / gl_in[k].gl_Position.w;
        q[k] = (ndc.xy * 0.5 + 0.5) * viewport;
        z[k] = ndc.z * 0.5 + 0.5;
    }
    if (cull == 1 && !back_facing(q[0], q[1], q[2])) return;
    vec2 lo = min(q[0], min(q[1], q[2])) - 0.51, hi = max(q[0], max(q[1], q[2])) + 0.51;
    vec2 corners[4] = vec2[4](vec2(lo.x, lo.y), vec2(hi.x, lo.y), vec2(lo.x, hi.y), vec2(hi.x, hi.y));
    for (int k = 0; k < 4; ++k) {
        p0 = q[0]; p1 = q[1]; p2 = q[2]; zs = z;
        gl_Position = vec4(corners[k] / viewport * 2.0 - 1.0, 0.0, 1.0);
        EmitVertex();
    }
    EndPrimitive();
})";

const char* conservative_fragment_header = R"(#version 330 core
flat in vec2 p0;
flat in vec2 p1;
flat in vec2 p2;
flat in vec3 zs;
)";

}  // namespace

// The environment: its nearest depth over the pixel's square.
const char* conservative_env_main = R"(
void main() {
    vec2 c = gl_FragCoord.xy;
    if (!overlaps_pixel(c, p0, p1, p2)) discard;
    gl_FragDepth = clamp(depth_bound(c, p0, p1, p2, zs, true), 0.0, 1.0);
})";

// A back face: its farthest depth over the square, moved toward the camera by the tolerance
// (tested GREATER against the environment). Pictures: 1 per sample, or the far bound.
const char* conservative_body_main = R"(
uniform float tolerance_depth;
uniform int write_depth;
out float value;
void main() {
    vec2 c = gl_FragCoord.xy;
    if (!overlaps_pixel(c, p0, p1, p2)) discard;
    float far = depth_bound(c, p0, p1, p2, zs, false);
    gl_FragDepth = clamp(far - tolerance_depth, 0.0, 1.0);
    value = write_depth == 1 ? far : 1.0;
})";

std::string conservative_fragment(const char* main) {
    return std::string(conservative_fragment_header) + conservative::conservative_rule_glsl + main;
}
std::string conservative_geometry() {
    return std::string(conservative_geometry_header) + conservative::conservative_rule_glsl + conservative_geometry_main;
}

namespace {

// The program kept for `key`, linked from its binary; 0 where there is none or the driver
// refuses it (another Mesa build): that is no failure, the program is compiled instead.
GLuint read_program(const ProgramBinaries& binaries, const std::string& key) {
    if (!GLAD_GL_ARB_get_program_binary) return 0;
    const std::optional<ProgramBinary> binary = binaries.store.load(key);
    if (!binary) return 0;
    GLint count = 0;
    glGetIntegerv(GL_NUM_PROGRAM_BINARY_FORMATS, &count);
    std::vector<GLint> formats(static_cast<std::size_t>(std::max(count, 0)));
    if (count > 0) glGetIntegerv(GL_PROGRAM_BINARY_FORMATS, formats.data());
    // Another format would be GL_INVALID_ENUM, not a refusal.
    if (std::find(formats.begin(), formats.end(), static_cast<GLint>(binary->format)) == formats.end()) return 0;
    const GLuint id = glCreateProgram();
    glProgramBinary(id, binary->format, binary->bytes.data(), static_cast<GLsizei>(binary->bytes.size()));
    GLint ok = 0;
    glGetProgramiv(id, GL_LINK_STATUS, &ok);
    if (ok) {
        check_gl("program binary");
        programs_read.add(1);
        return id;
    }
    glDeleteProgram(id);
    while (glGetError() != GL_NO_ERROR) {}
    gl::clear_debug_message();
    return 0;
}

void keep_program(const ProgramBinaries& binaries, const std::string& key, GLuint id) {
    if (!binaries.store.enabled() || !GLAD_GL_ARB_get_program_binary) return;
    GLint length = 0;
    glGetProgramiv(id, GL_PROGRAM_BINARY_LENGTH, &length);
    if (length <= 0) return;
    ProgramBinary binary;
    binary.bytes.resize(static_cast<std::size_t>(length));
    GLsizei written = 0;
    GLenum format = 0;
    glGetProgramBinary(id, length, &written, &format, binary.bytes.data());
    check_gl("reading a program binary");
    binary.bytes.resize(static_cast<std::size_t>(std::max(written, 0)));
    binary.format = format;
    binaries.store.store(key, binary);
}

}  // namespace

void Program::build(const ProgramBinaries& binaries, const std::string& vs, const std::string& fs, const std::string& gs) {
    const std::string key = binaries.key(vs, fs, gs);
    id = read_program(binaries, key);  // 0 without a store
    if (!id) {
        id = compile_and_link(vs, fs, gs);
        keep_program(binaries, key, id);
    }
    const auto uniform = [this](const char* name) { return glGetUniformLocation(id, name); };
    clip_from_model = uniform("clip_from_model");
    clip_min = uniform("clip_min");
    clip_max = uniform("clip_max");
    sphere = uniform("sphere");
    depth_offset = uniform("depth_offset");
    write_depth = uniform("write_depth");
    viewport = uniform("viewport");
    cull = uniform("cull");
    tolerance_depth = uniform("tolerance_depth");
}

GLuint Program::compile_and_link(const std::string& vs, const std::string& fs, const std::string& gs) {
    const GLuint v = compile(GL_VERTEX_SHADER, vs), f = compile(GL_FRAGMENT_SHADER, fs);
    const GLuint g = gs.empty() ? 0 : compile(GL_GEOMETRY_SHADER, gs);
    const GLuint program = glCreateProgram();
    glAttachShader(program, v);
    glAttachShader(program, f);
    if (g) glAttachShader(program, g);
    if (GLAD_GL_ARB_get_program_binary) glProgramParameteri(program, GL_PROGRAM_BINARY_RETRIEVABLE_HINT, GL_TRUE);
    glLinkProgram(program);
    glDeleteShader(v);
    glDeleteShader(f);
    if (g) glDeleteShader(g);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetProgramInfoLog(program, sizeof log, nullptr, log);
        throw OracleFailure(std::string("GLSL link failed: ") + log);
    }
    programs_compiled.add(1);
    return program;
}

}  // namespace visaccess::gl
