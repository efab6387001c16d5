#pragma once
// The world model: everything an analysis needs, in world coordinates, built once by the
// scene loader and read-only afterwards.
#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/mesh.hpp"
#include "world/capture.hpp"
#include "world/octree.hpp"

namespace visaccess {

enum class Mode { near, far };
enum class ContactOrder { center, top, listed };

struct AnalysisSettings {
    double resolution = 0.0005;           // pixel edge, metres
    double contact_tolerance = 0.0005;    // metres
    std::optional<double> locality_radius;  // nullopt: global
    Mode mode = Mode::near;
    ContactOrder contact_order = ContactOrder::center;
    bool quality = false;
    double min_overlap = 0.0;
    bool conservative = false;  // the conservative pixel rule (oracle/conservative_rule.hpp)
};

// One sample of a contact curve, in world coordinates.
struct ContactSample {
    Vec3 point;
    Vec3 closing;  // unit; gripper_pose() makes it orthogonal to the access direction
};

// One access instance (paper IV): direction + sampled contact curve, in world coordinates.
struct AccessInstance {
    std::string name;
    Vec3 direction;  // unit: the way the gripper travels toward the object
    double priority = 0.0;
    std::vector<ContactSample> samples;  // in curve order (index = sample index)
};

struct Object {
    std::string id;
    TriangleMesh local;   // object frame, closed and outward-wound
    Pose pose = Pose::Identity();
    TriangleMesh world;   // local placed by pose
    std::vector<AccessInstance> access;  // world frame
    Vec3 centre = Vec3::Zero();          // centre of the local bounding box, placed by the pose
};

struct Gripper {
    std::string id;
    TriangleMesh mesh;  // gripper frame: z approach, x closing, origin at the palm's inner face
    double finger_length = 0.0;
};

// An expectation about one access direction, where the fixture's author wrote it.
struct NamedExpectation {
    std::string name;
    bool value = false;
    SourceLocation where;
};

// An expectation written by a fixture's author (the scene's `expect:` block).
struct Expectation {
    std::optional<bool> accessible;
    std::optional<std::string> direction;
    std::optional<int> sample_index;
    std::vector<NamedExpectation> retrievable;
    std::vector<NamedExpectation> direction_accessible;
    std::vector<NamedExpectation> evaluated;
    SourceLocation where;            // of the `expect:` key
    SourceLocation direction_where;  // of its `direction:` key
};

// What the capture pipeline (paper III) made of a scene's raw range data.
struct CaptureSummary {
    std::size_t points = 0;               // in the cloud
    std::vector<ExtractedPlane> planes;   // world frame, in the order found (largest first)
    std::size_t object_points = 0;        // removed as points of recognised objects
    std::size_t octree_points = 0;        // left for the octree
};

// Time spent building the world from range data (parts of loading).
struct WorldBuildTiming {
    double planes_ms = 0, objects_ms = 0, octree_ms = 0;
};

struct World {
    std::string name;
    std::string source;  // the scene file
    AlignedBox workspace;
    AnalysisSettings settings;
    std::vector<TriangleMesh> planes;     // triangulated, two-sided
    std::vector<TriangleMesh> obstacles;  // boxes and meshes, world frame
    std::optional<OctreeSettings> octree; // the scene's `octree` block
    std::optional<CellSet> cells;         // the emitted octree cells, when the scene has point clouds
    std::optional<CaptureSummary> capture;
    WorldBuildTiming build_timing;
    std::vector<Object> objects;
    std::size_t target = 0;  // index into objects
    Gripper gripper;
    std::optional<Expectation> expect;

    const Object& target_object() const { return objects[target]; }
};

// The meshes of a test's environment and the region they are clipped to.
// Points within `slack` of the boundary count as inside, so that geometry lying exactly on
// a workspace face is kept by both oracles despite float rounding (GL interpolates
// positions in float; the ray caster recomputes them from t).
struct Clip {
    static constexpr double slack = 1e-6;  // metres
    AlignedBox workspace;
    std::optional<Vec3> sphere_centre;
    double sphere_radius = 0.0;
    bool contains(const Vec3& p) const {
        if ((p.array() < workspace.min.array() - slack).any() || (p.array() > workspace.max.array() + slack).any())
            return false;
        return !sphere_centre || (p - *sphere_centre).norm() <= sphere_radius + slack;
    }
};

struct Environment {
    std::vector<const TriangleMesh*> meshes;
    const CellSet* cells = nullptr;  // octree cells (solid cubes), or none
    Clip clip;
};

// Everything but the target: the environment of the object visibility test (paper V).
Environment object_test_environment(const World& world);
// The gripper's environment also holds the target (paper VI): a gripper must not pass through it.
Environment gripper_test_environment(const World& world);
Clip world_clip(const World& world);

// The gripper's final pose at a contact sample (formats.md, gripper frame).
Pose gripper_pose(const Vec3& contact, const Vec3& approach, const Vec3& closing);

}  // namespace visaccess
