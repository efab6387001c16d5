#include "visaccess/analysis/expectation.hpp"

namespace visaccess {

static std::string text(const nlohmann::ordered_json& v) { return v.is_null() ? "(absent)" : v.dump(); }

std::vector<ExpectationCheck> check_expectations(const Expectation& x, const nlohmann::ordered_json& result) {
    std::vector<ExpectationCheck> out;
    const auto add = [&](std::string what, const nlohmann::ordered_json& expected, const nlohmann::ordered_json& actual) {
        out.push_back({std::move(what), text(expected), text(actual), expected == actual});
    };
    const auto& chosen = result.at("result");
    const auto field = [](const nlohmann::ordered_json& o, const char* k) {
        return o.is_object() && o.contains(k) ? o.at(k) : nlohmann::ordered_json();
    };
    if (x.accessible) add("result.accessible", *x.accessible, chosen.at("accessible"));
    if (x.direction) add("result.direction", *x.direction, field(chosen, "direction"));
    if (x.sample_index) add("result.sample_index", *x.sample_index, field(chosen, "sample_index"));
    const auto direction = [&](const std::string& name) {
        for (const auto& d : result.at("directions"))
            if (d.at("name") == name) return d;
        return nlohmann::ordered_json();
    };
    // A bisected value lies within the author's range; absent or null is unmet.
    const auto in_range = [&](std::string what, const ValueRange& r, const nlohmann::ordered_json& actual) {
        const nlohmann::ordered_json range = {r.min, r.max};
        const bool met = actual.is_number() && actual.get<double>() >= r.min && actual.get<double>() <= r.max;
        out.push_back({std::move(what), "within " + range.dump(), text(actual), met});
    };
    if (x.overlap) in_range("result.overlap", *x.overlap, field(chosen, "overlap"));
    if (x.clearance) in_range("result.clearance", *x.clearance, field(chosen, "clearance"));
    for (const auto& e : x.direction_overlap) {
        nlohmann::ordered_json best;  // the highest overlap of the direction's trials
        const auto trials = field(direction(e.name), "gripper");
        if (trials.is_array())
            for (const auto& t : trials)
                if (const auto o = field(t, "overlap"); o.is_number() && (best.is_null() || o.get<double>() > best.get<double>()))
                    best = o;
        in_range("direction_overlap[" + e.name + "]", e.range, best);
    }
    for (const auto& e : x.retrievable) {
        const auto d = direction(e.name);
        add("retrievable[" + e.name + "]", e.value, field(field(d, "object"), "retrievable"));
    }
    for (const auto& e : x.direction_accessible) add("accessible[" + e.name + "]", e.value, field(direction(e.name), "accessible"));
    for (const auto& e : x.evaluated) add("evaluated[" + e.name + "]", e.value, field(direction(e.name), "evaluated"));
    return out;
}

}  // namespace visaccess
