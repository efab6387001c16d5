#pragma once
// The exact-geometry model of a test environment (FCL 0.7, its own GJK solver) and the
// one question it answers without pixels: does a body, at a pose, moved toward the camera
// (against the access direction d) by t in [contact_tolerance, T], meet the environment
// inside the clip region? T takes the body wholly past the workspace.
//
// This is the exact counterpart of the oracles' rule: a back-face sample counts when the
// environment lies in front of it, along the view ray, by more than the tolerance, and every
// body point in front of a back face is swept over by that face. An environment point inside
// the swept body is inside the body at some t and outside it at T (the body has left the
// clip region), so it leaves the body through a back face in between: the back faces swept
// over the motion cover every such point.
//
// Clipping: FCL cannot clip, so the environment is cut to the clip region before it is
// built (exact at the workspace's faces, a sliver of `sphere_detail` at the locality
// sphere; see clip_geometry.hpp). Touching: the body is shrunk by `touch_margin` (each
// vertex moved inward so that every face it bounds moves by that much), so that a face
// resting on or sliding along a surface (a box on a table, a finger along a side) is a
// contact, not a collision; intrusions deeper than the margin count.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "visaccess/core/mesh.hpp"
#include "visaccess/world/world.hpp"

namespace visaccess {

enum class SweepMethod {
    // The whole motion at once: each back face swept over the motion is a convex prism,
    // tested solid against the environment's triangles (fcl::collide, GST_INDEP GJK); the
    // least t of a contact found by bisection to 10 um. fcl::continuousCollide was tried first:
    // FCL 0.7's conservative advancement let a cube pass through a 0.1 mm plate (mesh-mesh
    // and mesh-box) and its polynomial solver fails on models built once.
    continuous,
    discrete,  // fcl::collide of the body's surface at poses every `step` metres, and at the end
};

struct SweepVerdict {
    bool collides = false;
    std::string obstacle;  // what it meets first: "planes[i]", "obstacles[i]", an object id, "cell"
    // Continuous: the least depth by which the environment lies in front of a back face
    // (what the oracles compare with the tolerance), to 10 um. Discrete: the first pose, in
    // metres moved toward the camera, at which the body's surface meets the environment.
    double distance = 0;
};

// One named piece of an environment, in world coordinates.
struct NamedMesh {
    std::string name;
    const TriangleMesh* mesh = nullptr;
};

class ExactEnvironment {
public:
    static constexpr double touch_margin = 1e-6;  // metres

    // Builds one FCL model per piece, cut to `clip`; `cells` join as one piece named "cell".
    ExactEnvironment(const std::vector<NamedMesh>& pieces, const CellSet* cells, const Clip& clip,
                     double sphere_detail);
    ~ExactEnvironment();
    ExactEnvironment(const ExactEnvironment&) = delete;
    ExactEnvironment& operator=(const ExactEnvironment&) = delete;

    // `direction` is the access direction (unit); the body moves along -direction.
    SweepVerdict sweep(const TriangleMesh& body, const Pose& pose, const Vec3& direction, double contact_tolerance,
                       SweepMethod method, double step);

private:
    struct Model;
    const Model& body_model(const TriangleMesh& body);
    std::vector<std::string> names_;
    std::vector<std::unique_ptr<Model>> pieces_;
    std::unordered_map<std::uint64_t, std::unique_ptr<Model>> bodies_;  // by fingerprint()
    Clip clip_;
};

// The environments of the analysis's two tests (world.hpp), named: the object test's and
// the gripper test's (with the target).
std::unique_ptr<ExactEnvironment> exact_object_environment(const World& world);
std::unique_ptr<ExactEnvironment> exact_gripper_environment(const World& world);

// The body shrunk by `margin`: each vertex moves so that every face through it moves
// inward by `margin` (exact at a box's corners and on flat faces).
TriangleMesh shrink_body(const TriangleMesh& body, double margin);

}  // namespace visaccess
