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

std::shared_ptr<const TriangleMesh> QueryBodies::object_along(const Vec3& direction_world) {
    const Object& target = world_.target_object();
    if (side_ == 0) return {std::shared_ptr<const TriangleMesh>(), &target.local};  // the world's, not owned
    if (!erosion_) erosion_ = std::make_unique<SideErosion>(target.local);
    auto m = std::make_shared<TriangleMesh>(erosion_->eroded(target.pose.linear().transpose() * direction_world, side_));
    m->seal();
    return m;
}

const TriangleMesh& QueryBodies::gripper(double grown) {
    const Gripper& g = world_.gripper;
    if (side_ == 0 && grown == 0) return g.mesh;
    auto [it, made] = gripper_.try_emplace(grown);
    if (made) {
        // Eroded across its approach (z) by s is grown sideways by -s: the gripper's own
        // growth rule (Gripper::grown), each part's faces moved by exactly s across z.
        it->second = g.grown(grown - side_);
        it->second.seal();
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
