#include "world/world.hpp"

namespace visaccess {

Clip world_clip(const World& world) {
    Clip clip;
    clip.workspace = world.workspace;
    if (world.settings.locality_radius) {
        clip.sphere_centre = world.target_object().centre;
        clip.sphere_radius = *world.settings.locality_radius;
    }
    return clip;
}

static Environment environment(const World& world, bool with_target) {
    Environment env;
    env.clip = world_clip(world);
    for (const auto& p : world.planes) env.meshes.push_back(&p);
    for (const auto& o : world.obstacles) env.meshes.push_back(&o);
    if (world.cells && !world.cells->empty()) env.cells = &*world.cells;
    for (std::size_t i = 0; i < world.objects.size(); ++i)
        if (i != world.target || with_target) env.meshes.push_back(&world.objects[i].world);
    return env;
}

Environment object_test_environment(const World& world) { return environment(world, false); }
Environment gripper_test_environment(const World& world) { return environment(world, true); }

Pose gripper_pose(const Vec3& contact, const Vec3& approach, const Vec3& closing) {
    const Vec3 z = approach.normalized();
    const Vec3 x = (closing - closing.dot(z) * z).normalized();
    const Vec3 y = z.cross(x);
    Pose pose = Pose::Identity();
    pose.linear().col(0) = x;
    pose.linear().col(1) = y;
    pose.linear().col(2) = z;
    pose.translation() = contact;
    return pose;
}

}  // namespace visaccess
