#pragma once
// The world model: everything an analysis needs, in world coordinates, built once by the
// scene loader and read-only afterwards.
#include <optional>
#include <string>
#include <span>
#include <utility>
#include <vector>

#include "visaccess/core/error.hpp"
#include "visaccess/core/mesh.hpp"
#include "visaccess/world/capture.hpp"
#include "visaccess/world/octree.hpp"

namespace visaccess {

enum class Mode { near, far };
enum class ContactOrder { center, top, listed };
// full: every count at the analysis resolution. fast: the same verdicts, the object and
// contact queries first asked on a 3x coarser grid that decides them where it can
// (analysis/analysis.hpp, coarse_access_view).
enum class Counts { full, fast };

struct AnalysisSettings {
    double resolution = 0.0005;           // pixel edge, metres
    double contact_tolerance = 0.0005;    // metres
    // Bodies eroded by this much across the view (formats.md); nullopt: the default, which
    // depends on the mode (world/query_bodies.hpp, side_tolerance()).
    std::optional<double> side_tolerance;
    std::optional<double> locality_radius;  // nullopt: global
    Mode mode = Mode::near;
    ContactOrder contact_order = ContactOrder::center;
    bool quality = false;
    double min_overlap = 0.0;
    // Priorities replaced on the fly (paper IV), by access name, in the order given; the
    // target's access instances already carry them.
    std::vector<std::pair<std::string, double>> priorities;
    bool clearance = false;
    double min_clearance = 0.0;  // metres
    bool conservative = false;  // the conservative pixel rule (oracle/conservative_rule.hpp)
    Counts counts = Counts::full;
};

// The sideways clearance is bisected in [0, max_clearance] (formats.md).
inline constexpr double max_clearance = 0.05;  // metres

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
    // Per vertex of `mesh`: how it moves, per metre of clearance, when the gripper is grown
    // sideways (x and y only; see sideways_offsets()).
    std::vector<Vec3> sideways;
    // A gripper read from its URDF (formats.md, `urdf:`): its root link, and that link's frame
    // in the gripper frame (a Grasp poses the gripper frame; MoveIt moves the root link).
    std::string urdf_root;
    Pose urdf_root_pose = Pose::Identity();
    // The gripper grown by `c` metres along its x and y axes.
    TriangleMesh grown(double c) const;
};

// Each vertex's sideways offset per metre of growth: the vector o in the gripper's x-y plane
// with o . u = 1 for the unit x-y direction u of every face around the vertex (least squares
// where they disagree). A box's corner gets (+-1, +-1, 0), so every box part grows by exactly
// c on each side; a prism's side vertex moves out so that its faces move by c; a vertex with
// only horizontal faces around it stays.
std::vector<Vec3> sideways_offsets(const TriangleMesh& mesh);

// An expectation about one access direction, where the fixture's author wrote it.
struct NamedExpectation {
    std::string name;
    bool value = false;
    SourceLocation where;
};

// A number expected within [min, max] (an overlap or a clearance: bisected, so a range).
struct ValueRange {
    double min = 0, max = 0;
};
struct NamedRange {
    std::string name;
    ValueRange range;
    SourceLocation where;
};

// A count the fixture's author worked out: an access's object query, or (with `sample`) the
// gripper's query at that sample's contact point.
struct ExpectedCount {
    std::string name;
    std::optional<std::size_t> sample;
    std::uint64_t samples = 0;
    SourceLocation where;
};

// An expectation written by a fixture's author (the scene's `expect:` block).
struct Expectation {
    std::optional<bool> accessible;
    std::optional<std::string> direction;
    std::optional<int> sample_index;
    std::optional<ValueRange> overlap, clearance;  // of the chosen access
    std::vector<NamedRange> direction_overlap;      // the highest overlap of a direction's trials
    std::vector<NamedExpectation> retrievable;
    std::vector<NamedExpectation> direction_accessible;
    std::vector<NamedExpectation> evaluated;
    std::vector<ExpectedCount> occluded;  // occluded_samples and gripper_occluded_samples
    std::uint64_t occluded_tolerance = 0;  // samples (pixels) either way
    // The scene's own grid and rule, which the counts were worked out for: a result of
    // another resolution, mode or side tolerance (--resolution, --conservative) has other counts.
    double counted_resolution = 0, counted_side_tolerance = 0;
    bool counted_conservative = false;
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

// A captured scene's cloud as the pipeline sorted it, for pictures (report/scene_picture.hpp):
// every point in the world frame, with what it became.
enum class CapturedPointRole : std::uint8_t { plane, object, obstacle };
struct CapturedCloud {
    Pose sensor = Pose::Identity();  // the capture's pose: the cloud's frame in the world
    std::vector<Vec3> points;        // world frame, in the cloud's order
    std::vector<CapturedPointRole> roles;  // one per point
};

// Time spent loading the scene, and the parts of it that built the world from range data.
struct WorldBuildTiming {
    double load_ms = 0;  // the whole load_scene(), the parts below included
    double planes_ms = 0, objects_ms = 0, octree_ms = 0;
};

struct World {
    std::string name;
    std::string source;  // the scene file
    AlignedBox workspace;
    AnalysisSettings settings;
    std::vector<TriangleMesh> planes;     // triangulated, two-sided
    std::vector<TriangleMesh> obstacles;  // boxes and meshes, world frame
    // The scene's ids of planes[i] and obstacles[i] ("" where it gives none; a moveit_scene's
    // shapes are ID/k); shorter than the meshes where the rest have none (captured planes).
    std::vector<std::string> plane_ids, obstacle_ids;
    std::optional<OctreeSettings> octree; // the scene's `octree` block
    std::optional<CellSet> cells;         // the emitted octree cells, when the scene has point clouds
    std::optional<CaptureSummary> capture;
    std::optional<CapturedCloud> captured_cloud;  // with `capture`
    WorldBuildTiming build_timing;
    std::vector<Object> objects;
    std::size_t target = 0;  // index into objects
    Gripper gripper;
    std::optional<Expectation> expect;

    const Object& target_object() const { return objects[target]; }
};

// Seals every mesh of the world (TriangleMesh::seal): the loader does, after which the
// world is read-only; a copied world calls it again.
void seal_meshes(World& world);
// The grid a world may ask of an oracle: the largest grid edge accepted, in pixels (at
// 8192^2 the GL oracle's float depth and R32F picture buffers take 512 MiB, and GL
// renderbuffers are limited; llvmpipe: 16384). A property of the world's workspace and
// resolution, checked where a scene or an override sets them.
inline constexpr int max_grid_pixels = 8192;
// Pixels needed to cover `extent` metres at `resolution` (at least one), in double.
double grid_cells(double extent, double resolution);
// Grid edge in pixels of a workspace seen along any direction is at most this
// (the projection of a box is bounded by its diagonal). In double: it may be huge.
double max_grid_edge(const AlignedBox& workspace, double resolution);
// Why `resolution` cannot grid `workspace`, or nothing: a pixel larger than the workspace's
// smallest edge (the grid could not tell its sides apart), or a grid beyond max_grid_pixels.
// Checked at the boundary (the `resolution` key, --resolution); the text names the limit.
std::optional<std::string> grid_defect(const AlignedBox& workspace, double resolution);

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
// What an environment is made of, as one digest: its meshes' fingerprints in order, its
// cells' and its clip region. The oracles key what they build per environment by it.
std::uint64_t environment_fingerprint(std::span<const TriangleMesh* const> meshes, const CellSet* cells, const Clip& clip);
inline std::uint64_t environment_fingerprint(const Environment& env) {
    return environment_fingerprint(env.meshes, env.cells, env.clip);
}

// The gripper's final pose at a contact sample (formats.md, gripper frame).
Pose gripper_pose(const Vec3& contact, const Vec3& approach, const Vec3& closing);

// Replaces the priority of the target's access `name` (paper IV, on the fly) and records it in
// the settings; false when the target has no such access.
bool set_priority(World& world, const std::string& name, double priority);

}  // namespace visaccess
