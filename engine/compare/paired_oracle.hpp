#pragma once
// Runs two oracles in lockstep, batch by batch: the analysis follows the primary (GL);
// each query is also asked of the secondary (the ray caster). On a disagreement both are
// asked again with pictures, so that the caller can show where they differ.
#include <map>
#include <optional>
#include <span>
#include <tuple>
#include <utility>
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
    std::string renderer() const override { return primary_.renderer() + " + " + secondary_.renderer(); }
    void set_conservative(bool on) override {
        primary_.set_conservative(on);
        secondary_.set_conservative(on);
    }
    void reserve(const View& view) override;
    void prepare(const View& view, const Environment& env, double contact_tolerance) override;
    void add_to_environment(const TriangleMesh& mesh_world) override;
    std::uint64_t occluded_samples(const TriangleMesh& body, const Pose& pose, QueryPicture* picture) override;
    std::vector<std::uint64_t> batch_occluded_samples(std::span<const BodyQuery> queries) override;
    // The comparison of a query asked on `view` (the analysis may use a query after others
    // asked later, on other views: QueryId::query and the observer's view name it), the
    // latest asked there in this run; or on the view prepared last.
    const QueryPair& pair(const View& view, const BodyQuery& query) const;
    const QueryPair& pair(const BodyQuery& query) const { return pair_on(view_, query); }

private:
    // The view's address, the body's fingerprint, the pose: the analysis keeps its views in
    // place for a run, and asks each query of a view against one environment.
    using Key = std::tuple<const View*, std::uint64_t, std::vector<double>>;
    Key key(const View* view, const BodyQuery& query) const;
    const QueryPair& pair_on(const View* view, const BodyQuery& query) const;
    QueryPair compare(const BodyQuery& query, std::uint64_t primary, std::uint64_t secondary);
    Oracle& primary_;
    Oracle& secondary_;
    CountTolerance tolerance_;
    std::map<Key, QueryPair> pairs_;  // of this run
    const View* view_ = nullptr;      // prepared last
    bool prepared_since_reserve_ = false;  // the next reserve() starts another run
};

}  // namespace visaccess
