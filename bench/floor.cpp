#include "floor.hpp"

#include "visaccess/analysis/analysis.hpp"

namespace visaccess::bench {

std::uint64_t run_floor(const World& world, Oracle& oracle) {
    const Object& target = world.target_object();
    const Environment env = object_test_environment(world);
    std::uint64_t total = 0;
    for (const AccessInstance& access : target.access) {
        oracle.prepare(access_view(world, access), env, world.settings.contact_tolerance);
        total += oracle.occluded_samples(target.local, target.pose);
    }
    return total;
}

}  // namespace visaccess::bench
