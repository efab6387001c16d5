#include "visaccess/exact/query_judge.hpp"

#include <stdexcept>

namespace visaccess {

QueryJudge::QueryJudge(const World& world, SweepMethod method)
    : world_(world), method_(method), bodies_(world), object_env_(exact_object_environment(world)),
      gripper_env_(exact_gripper_environment(world)) {}

const SweepVerdict& QueryJudge::verdict(const QueryId& id) {
    const auto key = std::make_tuple(id.direction, id.body, id.sample, id.stand_off, id.grown);
    if (auto it = verdicts_.find(key); it != verdicts_.end()) return it->second;
    const Object& target = world_.target_object();
    const AccessInstance* access = nullptr;
    for (const auto& a : target.access)
        if (a.name == id.direction) access = &a;
    if (!access) throw std::logic_error("a query of an unknown access direction '" + id.direction + "'");
    const double step = world_.settings.resolution, tolerance = world_.settings.contact_tolerance;
    SweepVerdict v;
    if (id.body == "object") {
        v = object_env_->sweep(bodies_.object(*access), target.pose, access->direction, tolerance, method_, step);
    } else {
        if (!id.sample || *id.sample >= access->samples.size()) throw std::logic_error("a gripper query without its sample");
        const ContactSample& s = access->samples[*id.sample];
        const Pose pose = gripper_pose(s.point - id.stand_off * access->direction, access->direction, s.closing);
        v = gripper_env_->sweep(bodies_.gripper(id.grown), pose, access->direction, tolerance, method_, step);
    }
    return verdicts_.emplace(key, v).first->second;
}

}  // namespace visaccess
