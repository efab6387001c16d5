#pragma once
// A gripper from its robot description (formats.md, Gripper: the `urdf:` block): every
// <collision> (or <visual>) of the links under `root`, placed by the joint positions, as one
// closed mesh in the gripper frame that `frame` gives in the root link's frame.
//
// The URDF is read twice, from the same text: by Debian's liburdfdom (urdf::parseURDF, the
// parser ROS and MoveIt use) for its meaning, and by TinyXML (the XML library urdfdom itself
// parses with) for where each element stands, since urdfdom reports no line numbers. So an
// error is FILE:LINE:COL of the URDF element it concerns (the XML error's own position; the
// link or joint an urdfdom message names; the geometry element of a mesh that cannot be
// read), or of the gripper file's key (an unknown root, a joint position out of its limits).
#include <filesystem>
#include <string>

#include "visaccess/core/mesh.hpp"
#include "visaccess/io/yaml_doc.hpp"

namespace visaccess {

// What the `urdf:` block gives the Gripper (world/world.hpp).
struct UrdfGripper {
    TriangleMesh mesh;           // gripper frame, closed and outward-wound (one closed part per geometry)
    double finger_length = 0;    // the block's finger_length
    std::string root;            // the root link
    Pose root_in_gripper = Pose::Identity();  // the root link's frame, in the gripper frame
    std::size_t parts = 0;       // geometries placed
};

// Reads the `urdf:` block `f` of a visaccess/gripper-1 mapping. Throws InputError for any bad
// input (the block's keys, the URDF, its meshes), as formats.md says.
UrdfGripper read_urdf_gripper(const Field& f);

// The largest URDF file read (a robot's description is kilobytes; its meshes are separate files).
inline constexpr std::uintmax_t max_urdf_bytes = 64ull << 20;
// The deepest nesting of XML elements accepted (a URDF nests 4 deep): TinyXML parses and
// frees element trees recursively, so a file nested 100000 deep would overflow the stack.
inline constexpr std::size_t max_urdf_depth = 64;
// The segments of a URDF cylinder and the slices of a sphere (stacks: half as many). Both
// are polyhedra circumscribed about the true shape (every face touches it or lies outside):
// a gripper never tested smaller than its description, at most 1/cos(pi/48) - 1 = 0.21 %
// larger (the cylinder) or 1/cos(pi/32)^2 - 1 = 1 % (the sphere).
inline constexpr int urdf_cylinder_segments = 48;
inline constexpr int urdf_sphere_slices = 32;

}  // namespace visaccess
