#pragma once
// Decides the analysis's queries on the exact geometry (exact_sweep.hpp): the query's body,
// pose and environment rebuilt from its QueryId as the analysis made them (the gripper
// grown by its clearance step and backed off by its stand-off; both bodies eroded by the side
// tolerance, as world/query_bodies.hpp makes them for the oracles). Verdicts are
// kept by query, so any number of oracles and modes ask for each once.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>

#include "visaccess/analysis/analysis.hpp"
#include "visaccess/world/query_bodies.hpp"
#include "visaccess/exact/exact_sweep.hpp"

namespace visaccess {

class QueryJudge {
public:
    QueryJudge(const World& world, SweepMethod method);
    const SweepVerdict& verdict(const QueryId& id);

private:
    const World& world_;
    SweepMethod method_;
    QueryBodies bodies_;
    std::unique_ptr<ExactEnvironment> object_env_, gripper_env_;
    std::map<std::tuple<std::string, std::string, std::optional<std::size_t>, double, double>, SweepVerdict> verdicts_;
};

// What an oracle's answer is against the exact one.
enum class ExactAgreement { agree, false_accept, false_reject };
inline ExactAgreement judge_query(std::uint64_t occluded, const SweepVerdict& exact) {
    if (occluded == 0 && exact.collides) return ExactAgreement::false_accept;
    if (occluded > 0 && !exact.collides) return ExactAgreement::false_reject;
    return ExactAgreement::agree;
}

}  // namespace visaccess
