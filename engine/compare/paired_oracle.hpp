#pragma once
// Runs two oracles in lockstep, query by query: the analysis follows the primary (GL);
// each query is also asked of the secondary (the ray caster). On a disagreement both are
// asked again with pictures, so that the caller can show where they differ.
#include <optional>
#include <vector>

#include "visaccess/compare/tolerance.hpp"
#include "visaccess/oracle/oracle.hpp"

namespace visaccess {

struct QueryPair {
    std::uint64_t primary = 0, secondary = 0;
    bool verdicts_agree = true, counts_agree = true;
    std::optional<QueryPicture> primary_picture, secondary_picture;  // on disagreement only
    bool agrees() const { return verdicts_agree && counts_agree; }
};

class PairedOracle final : public Oracle {
public:
    PairedOracle(Oracle& primary, Oracle& secondary, CountTolerance tolerance)
        : primary_(primary), secondary_(secondary), tolerance_(tolerance) {}
    std::string name() const override { return primary_.name() + "+" + secondary_.name(); }
    void set_conservative(bool on) override {
        primary_.set_conservative(on);
        secondary_.set_conservative(on);
    }
    void prepare(const View& view, const Environment& env, double contact_tolerance) override;
    void add_to_environment(const TriangleMesh& mesh_world) override;
    std::uint64_t occluded_samples(const TriangleMesh& body, const Pose& pose, QueryPicture* picture) override;
    // The comparison of the latest query.
    const QueryPair& last() const { return last_; }

private:
    Oracle& primary_;
    Oracle& secondary_;
    CountTolerance tolerance_;
    QueryPair last_;
};

}  // namespace visaccess
