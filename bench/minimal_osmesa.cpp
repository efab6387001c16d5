// The least a program needs for the analysis' GL work on one scene: an OSMesa context
// (libOSMesa linked, not opened at run time), two programs (the environment, the body's
// back faces moved by the tolerance), and the same passes and queries as a near-mode
// analysis without quality or clearance: per direction one environment pass and the
// target's query, and where the target is free, the target drawn in and one query per
// contact sample. Everything is drawn in full (no culling, no scissor to the footprint,
// no clip region), one query read back before the next: the plain method, written by
// hand. The engine only loads the scene and frames the views (access_view), so counts
// can be checked against visaccess's: it prints them, one line per direction.
//
// bench/speed_process compares this whole process with `visaccess analyze` on the same
// scene (issue 7's goal: visaccess at most 0.8 of it).
#include <glad/gl.h>  // first: it stands in for GL/gl.h, which osmesa.h includes
#include <GL/osmesa.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <vector>

#include "visaccess/analysis/analysis.hpp"
#include "visaccess/io/scene_loader.hpp"

using namespace visaccess;

namespace {

const char* vertex_shader = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 clip_from_model;
uniform float depth_offset;
void main() {
    vec4 p = clip_from_model * vec4(position, 1.0);
    p.z -= depth_offset;
    gl_Position = p;
})";
const char* fragment_shader = R"(#version 330 core
void main() {})";

GLuint program() {
    const auto compile = [](GLenum type, const char* text) {
        const GLuint s = glCreateShader(type);
        glShaderSource(s, 1, &text, nullptr);
        glCompileShader(s);
        return s;
    };
    const GLuint p = glCreateProgram();
    glAttachShader(p, compile(GL_VERTEX_SHADER, vertex_shader));
    glAttachShader(p, compile(GL_FRAGMENT_SHADER, fragment_shader));
    glLinkProgram(p);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) throw std::runtime_error("GLSL link failed");
    return p;
}

struct Mesh {
    GLuint vao = 0;
    GLsizei indices = 0;
    explicit Mesh(const TriangleMesh& m) {
        std::vector<float> v;
        for (const Vec3& p : m.vertices) v.insert(v.end(), {float(p.x()), float(p.y()), float(p.z())});
        GLuint buffers[2];
        glGenVertexArrays(1, &vao);
        glBindVertexArray(vao);
        glGenBuffers(2, buffers);
        glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * sizeof(float)), v.data(), GL_STATIC_DRAW);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(m.triangles.size() * sizeof(m.triangles[0])), m.triangles.data(),
                     GL_STATIC_DRAW);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
        indices = GLsizei(3 * m.triangles.size());
    }
    void draw() const {
        glBindVertexArray(vao);
        glDrawElements(GL_TRIANGLES, indices, GL_UNSIGNED_INT, nullptr);
    }
};

void set_matrix(GLint at, const Eigen::Matrix4d& m) {
    const Eigen::Matrix4f f = m.cast<float>();
    glUniformMatrix4fv(at, 1, GL_FALSE, f.data());
}

int run(const char* scene) {
    const World world = load_scene(scene);
    // llvmpipe's threads as visaccess sets them (gl_context.hpp: default_rasterizer_threads),
    // so that the two processes compare methods, not rasterizer settings.
    ::setenv("LP_NUM_THREADS", "0", 0);
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    OSMesaContext context = OSMesaCreateContextAttribs(attribs, nullptr);
    unsigned char pixel[4];
    if (!context || !OSMesaMakeCurrent(context, pixel, GL_UNSIGNED_BYTE, 1, 1) ||
        !gladLoadGL([](const char* name) { return reinterpret_cast<GLADapiproc>(OSMesaGetProcAddress(name)); }))
        throw std::runtime_error("no OSMesa GL 3.3 core context");
    const GLuint p = program();
    const GLint clip_from_model = glGetUniformLocation(p, "clip_from_model"), depth_offset = glGetUniformLocation(p, "depth_offset");
    glUseProgram(p);

    const Object& target = world.target_object();
    const Environment env = object_test_environment(world);
    std::vector<Mesh> environment;
    for (const TriangleMesh* m : env.meshes) environment.emplace_back(*m);
    const Mesh target_world(target.world), target_local(target.local), gripper(world.gripper.mesh);
    GLuint fbo = 0, depth = 0, query = 0;
    glGenFramebuffers(1, &fbo);
    glGenRenderbuffers(1, &depth);
    glGenQueries(1, &query);
    int width = 0, height = 0;

    for (const AccessInstance* access : access_in_priority_order(target)) {
        const View view = access_view(world, *access);
        if (view.width() != width || view.height() != height) {
            width = view.width(), height = view.height();
            glBindRenderbuffer(GL_RENDERBUFFER, depth);
            glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
            glBindFramebuffer(GL_FRAMEBUFFER, fbo);
            glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
            glDrawBuffer(GL_NONE);
            glViewport(0, 0, width, height);
        }
        const Eigen::Matrix4d clip = view.clip_from_world();
        const auto draw_environment = [&](const Mesh& m) {
            set_matrix(clip_from_model, clip);
            glUniform1f(depth_offset, 0.0f);
            glDisable(GL_CULL_FACE);
            glDepthFunc(GL_LESS);
            glDepthMask(GL_TRUE);
            m.draw();
        };
        const auto occluded = [&](const Mesh& body, const Pose& pose) {
            set_matrix(clip_from_model, clip * pose.matrix());
            glUniform1f(depth_offset, float(2.0 * world.settings.contact_tolerance / view.depth_range()));
            glEnable(GL_CULL_FACE);
            glCullFace(GL_FRONT);
            glDepthFunc(GL_GREATER);
            glDepthMask(GL_FALSE);
            glBeginQuery(GL_SAMPLES_PASSED, query);
            body.draw();
            glEndQuery(GL_SAMPLES_PASSED);
            GLuint64 n = 0;
            glGetQueryObjectui64v(query, GL_QUERY_RESULT, &n);
            return static_cast<unsigned long long>(n);
        };
        glEnable(GL_DEPTH_TEST);
        glDepthMask(GL_TRUE);
        glClear(GL_DEPTH_BUFFER_BIT);
        for (const Mesh& m : environment) draw_environment(m);
        const unsigned long long object = occluded(target_local, target.pose);
        std::printf("%s object %llu gripper", access->name.c_str(), object);
        if (object == 0) {
            draw_environment(target_world);
            for (const ContactSample& s : access->samples)
                std::printf(" %llu", occluded(gripper, gripper_pose(s.point, access->direction, s.closing)));
        }
        std::printf("\n");
    }
    if (glGetError() != GL_NO_ERROR) throw std::runtime_error("a GL error");
    OSMesaDestroyContext(context);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: visaccess-bench-minimal-osmesa SCENE\n");
        return 2;
    }
    try {
        return run(argv[1]);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: error: %s\n", argv[1], e.what());
        return 1;
    }
}
