#pragma once
// MoveIt planning-scene text files (`.scene`, as RViz's "Scene Objects" panel and
// PlanningScene::saveGeometryToStream write them), read as PlanningScene::loadGeometryFromStream
// and geometric_shapes' constructShapeFromText read them, but strictly: what MoveIt would
// load wrongly or half (a non-finite number, a negative size, a triangle naming a vertex that
// is not there, a count larger than what follows, an unknown shape, a file without its closing
// `.`) is an error at FILE:LINE:COL. README, "Worlds from MoveIt .scene files", lists what is
// accepted and what is refused.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "visaccess/core/error.hpp"
#include "visaccess/core/mesh.hpp"
#include "visaccess/io/yaml_doc.hpp"
#include "visaccess/world/world.hpp"

namespace visaccess {

// Round shapes become meshes of this many sides around their axis (a sphere: this many
// meridians and half as many bands), circumscribed: the true shape lies inside the mesh,
// which reaches at most r * (1 / cos(pi / 48) - 1) = 0.0021 r past it (a sphere's poles
// 0.0043 r), so a sweep the MoveIt shape
// blocks is never reported free because of the tessellation.
inline constexpr int moveit_round_segments = 48;

struct MoveItShape {
    std::string type;      // box | cylinder | sphere | cone | mesh
    SourceLocation where;  // its type token
    TriangleMesh mesh;     // in the .scene's frame (object pose * shape pose applied)
};

struct MoveItObject {
    std::string id;
    SourceLocation where;  // its `* ID` line
    Pose pose = Pose::Identity();  // the object pose (newer format; identity in the older)
    std::vector<MoveItShape> shapes;
    std::vector<std::string> subframes;  // names only: they add no geometry
};

struct MoveItScene {
    std::string name;        // the first line
    bool newer_format = false;  // object pose line and subframes present
    std::vector<MoveItObject> objects;
};

// Parses `text` as the content of `file` (named in error messages). Throws InputError.
MoveItScene parse_moveit_scene(std::string_view text, const std::string& file);

// Reads and parses a file (at most mesh_limits().max_bytes; an unreadable or missing file is
// an error at `named_at`, the key naming it).
MoveItScene read_moveit_scene(const std::filesystem::path& path, const SourceLocation& named_at);

// A scene's `moveit_scene:` obstacle (formats.md): every shape of every object of the file,
// but those of the objects named in `exclude`, placed by `pose` (the .scene's frame in the
// world), into world.obstacles as the obstacle `ID/k` (shape k of object ID). An exclude id
// that is not in the file is an error at it; `id` is refused (the file gives the ids).
void add_moveit_scene_obstacles(const MapReader& entry, const Pose& pose, World& world);

// The world as a MoveIt scene in the newer format (README, "Worlds from MoveIt .scene
// files"): every object (the target too) as its id, its pose and its mesh in its own frame;
// every plane and obstacle as an object of one mesh, world frame; the octree cells as one
// object `octree_cells` of one box per cell. Numbers as the shortest decimals that read back
// to the same doubles.
std::string moveit_scene_text(const World& world);

// Mesh of a MoveIt round shape, circumscribed, in the shape's own frame (the axis z, centred
// as geometric_shapes centres it: a cone's tip at +length/2, its base at -length/2).
TriangleMesh moveit_cylinder_mesh(double radius, double length);
TriangleMesh moveit_cone_mesh(double radius, double length);
TriangleMesh moveit_sphere_mesh(double radius);

}  // namespace visaccess
