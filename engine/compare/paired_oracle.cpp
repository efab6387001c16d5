#include "visaccess/compare/paired_oracle.hpp"

#include "visaccess/core/error.hpp"

namespace visaccess {

void PairedOracle::reserve(const View& view) {
    if (prepared_since_reserve_) {  // another run (Oracle::reserve): its views are not the last run's
        pairs_.clear();
        prepared_since_reserve_ = false;
    }
    primary_.reserve(view);
    secondary_.reserve(view);
}

void PairedOracle::prepare(const View& view, const Environment& env, double contact_tolerance) {
    view_ = nullptr;  // until both hold it
    prepared_since_reserve_ = true;
    primary_.prepare(view, env, contact_tolerance);
    secondary_.prepare(view, env, contact_tolerance);
    view_ = &view;
}

void PairedOracle::add_to_environment(const TriangleMesh& mesh_world) {
    primary_.add_to_environment(mesh_world);
    secondary_.add_to_environment(mesh_world);
}

PairedOracle::Key PairedOracle::key(const View* view, const BodyQuery& query) const {
    const auto& m = query.pose.matrix();
    return {view, fingerprint(*query.body), std::vector<double>(m.data(), m.data() + m.size())};
}

QueryPair PairedOracle::compare(const BodyQuery& query, std::uint64_t primary, std::uint64_t secondary) {
    QueryPair p;
    p.primary = primary;
    p.secondary = secondary;
    p.verdicts_agree = (primary == 0) == (secondary == 0);
    p.counts_agree = tolerance_.accepts(primary, secondary);
    if (!p.agrees()) {
        p.primary_picture.emplace();
        p.secondary_picture.emplace();
        primary_.occluded_samples(*query.body, query.pose, &*p.primary_picture);
        secondary_.occluded_samples(*query.body, query.pose, &*p.secondary_picture);
    }
    pairs_[key(view_, query)] = p;
    return p;
}

std::uint64_t PairedOracle::occluded_samples(const TriangleMesh& body, const Pose& pose, QueryPicture* picture) {
    const BodyQuery query{&body, pose};
    const std::uint64_t primary = primary_.occluded_samples(body, pose, picture);
    return compare(query, primary, secondary_.occluded_samples(body, pose, nullptr)).primary;
}

std::vector<std::uint64_t> PairedOracle::batch_occluded_samples(std::span<const BodyQuery> queries) {
    std::vector<std::uint64_t> primary = primary_.batch_occluded_samples(queries);
    const std::vector<std::uint64_t> secondary = secondary_.batch_occluded_samples(queries);
    for (std::size_t i = 0; i < queries.size(); ++i) compare(queries[i], primary[i], secondary[i]);
    return primary;
}

const QueryPair& PairedOracle::pair(const View& view, const BodyQuery& query) const { return pair_on(&view, query); }

const QueryPair& PairedOracle::pair_on(const View* view, const BodyQuery& query) const {
    const auto it = pairs_.find(key(view, query));
    if (it == pairs_.end()) throw OracleFailure("no paired answer for this query on this view in this run");
    return it->second;
}

}  // namespace visaccess
