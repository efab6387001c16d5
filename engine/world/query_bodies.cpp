#include "visaccess/world/query_bodies.hpp"

#include "visaccess/world/side_erosion.hpp"

namespace visaccess {

double side_tolerance(const AnalysisSettings& s) {
    return s.side_tolerance.value_or(s.conservative ? s.contact_tolerance : 0.0);
}

QueryBodies::QueryBodies(const World& world) : world_(world), side_(side_tolerance(world.settings)) {}

const TriangleMesh& QueryBodies::object(const AccessInstance& access) {
    const Object& target = world_.target_object();
    if (side_ == 0) return target.local;
    auto [it, made] = object_.try_emplace(&access);
    if (made) {
        it->second = eroded_sideways(target.local, target.pose.linear().transpose() * access.direction, side_);
        it->second.seal();
    }
    return it->second;
}

const TriangleMesh& QueryBodies::gripper(double grown) {
    const Gripper& g = world_.gripper;
    if (side_ == 0 && grown == 0) return g.mesh;
    auto [it, made] = gripper_.try_emplace(grown);
    if (made) {
        TriangleMesh body = grown > 0 ? g.grown(grown) : g.mesh;
        if (side_ > 0) {
            // Offsets of the mesh as loaded: growth moves no face plane's direction.
            if (!gripper_erosion_) gripper_erosion_ = side_erosion_offsets(g.mesh, Vec3::UnitZ());
            const AlignedBox box = body.bounds();  // as eroded_sideways: rounding stays inside
            body = moved_vertices(body, *gripper_erosion_, side_);
            for (Vec3& v : body.vertices) v = v.cwiseMax(box.min).cwiseMin(box.max);
        }
        body.seal();
        it->second = std::move(body);
    }
    return it->second;
}

std::optional<std::string> side_erosion_defect(const World& world) {
    const double s = side_tolerance(world.settings);
    if (s == 0) return std::nullopt;
    const Object& target = world.target_object();
    QueryBodies bodies(world);
    const auto said = [&](const std::string& body, const std::string& defect) {
        char text[64];
        std::snprintf(text, sizeof text, "%g", s);
        return "side_tolerance " + std::string(text) + " m erodes " + body + " inside out (" + defect +
               "): it must stay below half the body's thinnest part across the view";
    };
    for (const AccessInstance& a : target.access)
        if (auto defect = erosion_defect(target.local, bodies.object(a)))
            return said("the target '" + target.id + "' across access '" + a.name + "'", *defect);
    if (auto defect = erosion_defect(world.gripper.mesh, bodies.gripper(0)))
        return said("the gripper '" + world.gripper.id + "'", *defect);
    return std::nullopt;
}

}  // namespace visaccess
