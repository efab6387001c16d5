#pragma once
// The bodies the queries test, made in one place for the analysis, the exact check and the
// FCL peer: the target in its own frame and the gripper in the gripper frame, grown by a
// clearance step, and eroded by the side tolerance across the view (world/side_erosion.hpp).
// With side_tolerance 0 they are the world's own meshes, untouched.
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "visaccess/world/side_erosion.hpp"
#include "visaccess/world/world.hpp"

namespace visaccess {

// analysis.side_tolerance as it applies: the scene's value, else contact_tolerance in
// conservative mode and 0 in plain mode (formats.md).
double side_tolerance(const AnalysisSettings& s);

class QueryBodies {
public:
    explicit QueryBodies(const World& world);
    // The target eroded across `access`'s direction (in the target's frame). The reference
    // stays valid as long as this object.
    const TriangleMesh& object(const AccessInstance& access);
    // The target eroded across any world direction (an accessibility map's): made afresh,
    // sealed, not kept (a map asks a thousand); the axis-free part of the erosion is found
    // once (SideErosion). Without erosion, the target's own mesh (not copied).
    std::shared_ptr<const TriangleMesh> object_along(const Vec3& direction_world);
    bool erodes() const { return side_ > 0; }
    // The gripper grown sideways by `grown` (a clearance step) and eroded across its
    // approach axis (z): Gripper::grown(grown - side tolerance).
    const TriangleMesh& gripper(double grown);

private:
    const World& world_;
    double side_ = 0;
    std::map<const AccessInstance*, TriangleMesh> object_;  // by access (of world_'s target)
    std::map<double, TriangleMesh> gripper_;      // by growth
    std::unique_ptr<SideErosion> erosion_;        // of the target, for object_along
};

// Why the side tolerance cannot erode the world's bodies (the target along one of its access
// directions, or the gripper: s beyond half a part's thickness across the view); nullopt
// when it can. Checked at the boundary (the scene's key, --conservative).
std::optional<std::string> side_erosion_defect(const World& world);

}  // namespace visaccess
