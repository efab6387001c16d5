#include "visaccess/compare/paired_oracle.hpp"

namespace visaccess {

void PairedOracle::prepare(const View& view, const Environment& env, double contact_tolerance) {
    primary_.prepare(view, env, contact_tolerance);
    secondary_.prepare(view, env, contact_tolerance);
}

void PairedOracle::add_to_environment(const TriangleMesh& mesh_world) {
    primary_.add_to_environment(mesh_world);
    secondary_.add_to_environment(mesh_world);
}

std::uint64_t PairedOracle::occluded_samples(const TriangleMesh& body, const Pose& pose, QueryPicture* picture) {
    last_ = QueryPair{};
    last_.primary = primary_.occluded_samples(body, pose, picture);
    last_.secondary = secondary_.occluded_samples(body, pose, nullptr);
    last_.verdicts_agree = (last_.primary == 0) == (last_.secondary == 0);
    last_.counts_agree = tolerance_.accepts(last_.primary, last_.secondary);
    if (!last_.agrees()) {
        last_.primary_picture.emplace();
        last_.secondary_picture.emplace();
        primary_.occluded_samples(body, pose, &*last_.primary_picture);
        secondary_.occluded_samples(body, pose, &*last_.secondary_picture);
    }
    return last_.primary;
}

}  // namespace visaccess
