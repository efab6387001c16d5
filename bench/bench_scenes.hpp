#pragma once
// Scenes the benches generate in memory from a fixed seed: clutter points for the octree,
// and boxes placed in or out of the analysis's sweeps. The same scenes on every machine.
#include <cstdint>
#include <vector>

#include "visaccess/core/splitmix64.hpp"
#include "visaccess/world/world.hpp"

namespace visaccess::bench {

// Points on the surfaces of random boxes in a box region: what a range sensor sees of clutter.
std::vector<Vec3> clutter_points(std::size_t n, const Vec3& lo, const Vec3& hi, std::uint64_t seed);

// Three levels by distance from the target: x1 within 0.10 m, x2 within 0.25 m, x4 beyond.
OctreeSettings octree_levels(double resolution);

// `base` with the points as octree cells (its sweeps stay the same).
World with_points(const World& base, const std::vector<Vec3>& points, const OctreeSettings& settings);

enum class Placement {
    in_sweeps,   // each box's footprint meets some access view's region (clear of the target)
    out_of_sweeps,  // no access view's region sees it: nothing the analysis draws
};

// `base` with `count` more box obstacles (1 to 4 cm edges) placed at random in its workspace.
World with_boxes(const World& base, std::size_t count, Placement placement, std::uint64_t seed);

}  // namespace visaccess::bench
