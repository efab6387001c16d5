#include "visaccess/analysis/expectation.hpp"

#include <algorithm>

#include "visaccess/analysis/result_json.hpp"
#include "visaccess/world/query_bodies.hpp"

#include <cstdio>

namespace visaccess {

namespace {

std::string text(const Json& v) { return v.is_null() ? "(absent)" : v.dump(); }

// The first direction of that name, or none.
const DirectionResult* find_direction(const AnalysisResult& r, const std::string& name) {
    const auto d = std::find_if(r.directions.begin(), r.directions.end(), [&](const DirectionResult& x) { return x.name == name; });
    return d == r.directions.end() ? nullptr : &*d;
}

}  // namespace

std::vector<ExpectationCheck> check_expectations(const Expectation& x, const AnalysisResult& result) {
    std::vector<ExpectationCheck> out;
    const auto add = [&](std::string what, const Json& expected, const Json& actual) {
        out.push_back({std::move(what), text(expected), text(actual), expected == actual});
    };
    const DirectionResult* chosen = result.choice ? &result.directions[result.choice->direction] : nullptr;
    const GripperTrial* trial = chosen ? &chosen->gripper[result.choice->trial] : nullptr;
    if (x.accessible) add("result.accessible", *x.accessible, chosen != nullptr);
    if (x.direction) add("result.direction", *x.direction, chosen ? Json(chosen->name) : Json());
    if (x.sample_index) add("result.sample_index", *x.sample_index, trial ? Json(trial->index) : Json());
    // A bisected value, as the result writes it, lies within the author's range; absent or
    // not measured is unmet.
    const auto in_range = [&](std::string what, const ValueRange& r, const std::optional<double>& value) {
        const Json actual = measured_json(value);
        const bool met = actual.is_number() && actual.get<double>() >= r.min && actual.get<double>() <= r.max;
        out.push_back({std::move(what), "within " + Json{r.min, r.max}.dump(), text(actual), met});
    };
    const auto of_trial = [&](std::optional<double> GripperTrial::*member) {
        return trial ? trial->*member : std::nullopt;
    };
    if (x.overlap) in_range("result.overlap", *x.overlap, of_trial(&GripperTrial::overlap));
    if (x.clearance) in_range("result.clearance", *x.clearance, of_trial(&GripperTrial::clearance));
    for (const auto& e : x.direction_overlap) {
        std::optional<double> best;  // the highest overlap of the direction's trials
        if (const DirectionResult* d = find_direction(result, e.name))
            for (const GripperTrial& t : d->gripper)
                if (t.overlap && (!best || *t.overlap > *best)) best = t.overlap;
        in_range("direction_overlap[" + e.name + "]", e.range, best);
    }
    // Only an evaluated direction has an object test to be retrievable by.
    for (const auto& e : x.retrievable) {
        const DirectionResult* d = find_direction(result, e.name);
        add("retrievable[" + e.name + "]", e.value, d && d->evaluated ? Json(d->retrievable) : Json());
    }
    for (const auto& e : x.direction_accessible) {
        const DirectionResult* d = find_direction(result, e.name);
        add("accessible[" + e.name + "]", e.value, d ? Json(d->accessible) : Json());
    }
    for (const auto& e : x.evaluated) {
        const DirectionResult* d = find_direction(result, e.name);
        add("evaluated[" + e.name + "]", e.value, d ? Json(d->evaluated) : Json());
    }
    // Counts worked out by hand, within occluded_tolerance samples either way. A count of the
    // coarse grid (fast counts) or of a query not asked is unmet: there is nothing to compare.
    const bool same_rule = result.settings.resolution == x.counted_resolution &&
                           result.settings.conservative == x.counted_conservative &&
                           side_tolerance(result.settings) == x.counted_side_tolerance;
    for (const auto& e : x.occluded) {
        const std::string what = "occluded_samples[" + e.name + (e.sample ? " sample " + std::to_string(*e.sample) : "") + "]";
        if (!same_rule) {
            char why[160];
            std::snprintf(why, sizeof why, "(not compared: worked out at %g m, %s, side_tolerance %g m)", x.counted_resolution,
                          x.counted_conservative ? "conservative" : "plain", x.counted_side_tolerance);
            out.push_back({what, std::to_string(e.samples), why, true});
            continue;
        }
        const DirectionResult* d = find_direction(result, e.name);
        std::optional<std::uint64_t> count;
        bool coarse = false, proved = false;
        if (d && d->evaluated && !e.sample)
            count = d->object_occluded_samples, coarse = d->object_coarse, proved = d->object_proved;
        if (d && e.sample)
            for (const GripperTrial& t : d->gripper)
                if (t.index == *e.sample) count = t.occluded_samples, coarse = t.coarse;
        const std::uint64_t tol = x.occluded_tolerance;
        const bool met = count && !coarse && !proved && *count + tol >= e.samples && *count <= e.samples + tol;
        const char* partial = coarse ? " (coarse grid)" : proved ? " (proved on the CPU)" : "";
        out.push_back({what, std::to_string(e.samples) + (tol ? " +- " + std::to_string(tol) : ""),
                       count ? std::to_string(*count) + partial : "(absent)", met});
    }
    return out;
}

}  // namespace visaccess
