#include "visaccess/compare/result_diff.hpp"

#include <cmath>

#include "visaccess/analysis/result_json.hpp"

namespace visaccess {
namespace {

// A value as a difference line shows it: a golden holding a megabyte string must not print
// a megabyte line.
std::string shown_json(const Json& v) {
    // Replacing bad UTF-8 instead of throwing: a line about a difference must always print.
    std::string text = v.dump(-1, ' ', false, Json::error_handler_t::replace);
    if (text.size() > 200) text = text.substr(0, 200) + "... (" + std::to_string(text.size()) + " characters)";
    return text;
}

// A member that only some results have (a direction's grid, a capture): its JSON, or null
// where the result has none, as the file would show it.
template <class T>
Json present_if(bool present, const T& value) {
    return present ? Json(value) : Json();
}
template <class T>
Json present_if(const std::optional<T>& value) {
    return value ? Json(*value) : Json();
}

// The chosen access of a result, or nulls.
struct Chosen {
    const DirectionResult* direction = nullptr;
    const GripperTrial* trial = nullptr;
    explicit Chosen(const AnalysisResult& r) {
        if (!r.choice) return;
        direction = &r.directions[r.choice->direction];
        trial = &direction->gripper[r.choice->trial];
    }
};

class Differ {
public:
    Differ(const CountTolerance& t, const BisectionTolerance& lengths, const AnalysisResult& expected)
        : tolerance_(t), lengths_(lengths), resolution_(expected.settings.resolution),
          finger_length_(expected.finger_length > 0 ? expected.finger_length : 1) {}
    std::vector<std::string> lines;

    // Values as the result file writes them: equal when the files would say the same.
    void exact(const std::string& where, const Json& e, const Json& a) {
        if (e != a) lines.push_back(where + ": expected " + shown_json(e) + ", got " + shown_json(a));
    }
    void count(const std::string& where, const Json& e, const Json& a) {
        if (!e.is_number_unsigned() || !a.is_number_unsigned()) return exact(where, e, a);
        const auto x = e.get<std::uint64_t>(), y = a.get<std::uint64_t>();
        if ((x == 0) != (y == 0))
            lines.push_back(where + ": expected " + std::to_string(x) + ", got " + std::to_string(y) +
                            " (the verdict differs: zero against non-zero)");
        else if (!tolerance_.accepts(x, y))
            lines.push_back(where + ": expected " + std::to_string(x) + ", got " + std::to_string(y) + " (differs by " +
                            std::to_string(x > y ? x - y : y - x) + ", " + tolerance_.name + " tolerance allows " +
                            std::to_string(tolerance_.allowed(x, y)) + ")");
    }
    // The bisected values of a trial (or of the chosen access; none where there is no such
    // trial), each within one step of its kind.
    void bisected(const std::string& where, const GripperTrial* e, const GripperTrial* a) {
        const auto value = [](const GripperTrial* t, std::optional<double> GripperTrial::*member) {
            return t ? measured_json(t->*member) : Json();
        };
        near(where + ".stand_off", value(e, &GripperTrial::stand_off), value(a, &GripperTrial::stand_off),
             lengths_.length(resolution_));
        near(where + ".overlap", value(e, &GripperTrial::overlap), value(a, &GripperTrial::overlap),
             lengths_.overlap(resolution_, finger_length_));
        near(where + ".clearance", value(e, &GripperTrial::clearance), value(a, &GripperTrial::clearance),
             lengths_.length(resolution_));
    }

private:
    // A bisected value (or null where not measured): equal within `allowed`.
    void near(const std::string& where, const Json& e, const Json& a, double allowed) {
        if (!e.is_number() || !a.is_number()) return exact(where, e, a);
        const double x = e.get<double>(), y = a.get<double>();
        if (std::abs(x - y) > allowed)
            lines.push_back(where + ": expected " + shown_json(e) + ", got " + shown_json(a) + " (differs by " +
                            shown_json(std::abs(x - y)) + ", " + lengths_.name + " tolerance allows " + shown_json(allowed) + ")");
    }

    const CountTolerance& tolerance_;
    const BisectionTolerance& lengths_;
    double resolution_, finger_length_;  // of the expected result: what a bisection step is worth
};

}  // namespace

std::vector<std::string> diff_results(const AnalysisResult& expected, const AnalysisResult& actual,
                                      const CountTolerance& tolerance, const BisectionTolerance& lengths) {
    Differ d(tolerance, lengths, expected);
    d.exact("scene", expected.scene, actual.scene);
    d.exact("target", expected.target, actual.target);
    if (tolerance.verdicts_only) {
        AnalysisSettings e = expected.settings, a = actual.settings;
        e.counts = a.counts = Counts::full;
        d.exact("settings", e, a);
    } else {
        d.exact("settings", expected.settings, actual.settings);
    }
    d.exact("gripper", gripper_json(expected), gripper_json(actual));
    d.exact("capture", present_if(expected.capture), present_if(actual.capture));
    d.exact("octree", present_if(expected.octree), present_if(actual.octree));

    const Chosen ec(expected), ac(actual);
    d.exact("result.accessible", expected.choice.has_value(), actual.choice.has_value());
    d.exact("result.direction", ec.direction ? Json(ec.direction->name) : Json(),
            ac.direction ? Json(ac.direction->name) : Json());
    d.exact("result.sample_index", ec.trial ? Json(ec.trial->index) : Json(), ac.trial ? Json(ac.trial->index) : Json());
    d.exact("result.contact_point", ec.trial ? point_json(ec.trial->point) : Json(),
            ac.trial ? point_json(ac.trial->point) : Json());
    d.bisected("result", ec.trial, ac.trial);

    if (expected.directions.size() != actual.directions.size()) {
        d.exact("directions (count)", expected.directions.size(), actual.directions.size());
        return d.lines;
    }
    for (std::size_t i = 0; i < expected.directions.size(); ++i) {
        const DirectionResult& e = expected.directions[i];
        const DirectionResult& a = actual.directions[i];
        const std::string name = "directions[" + shown_json(e.name) + "]";
        const auto grid = [](const DirectionResult& x) { return present_if(x.evaluated, Json{x.grid_width, x.grid_height}); };
        d.exact(name + ".name", e.name, a.name);
        d.exact(name + ".priority", e.priority, a.priority);
        d.exact(name + ".direction", point_json(e.direction), point_json(a.direction));
        d.exact(name + ".evaluated", e.evaluated, a.evaluated);
        d.exact(name + ".grid", grid(e), grid(a));
        d.exact(name + ".accessible", e.accessible, a.accessible);
        d.count(name + ".object.occluded_samples", present_if(e.evaluated, e.object_occluded_samples),
                present_if(a.evaluated, a.object_occluded_samples));
        d.exact(name + ".object.retrievable", present_if(e.evaluated, e.retrievable), present_if(a.evaluated, a.retrievable));
        if (e.gripper.size() != a.gripper.size()) {
            d.exact(name + ".gripper (samples tried)", e.gripper.size(), a.gripper.size());
            continue;
        }
        for (std::size_t k = 0; k < e.gripper.size(); ++k) {
            const GripperTrial& et = e.gripper[k];
            const GripperTrial& at = a.gripper[k];
            const std::string trial = name + ".gripper[" + std::to_string(k) + "]";
            d.exact(trial + ".index", et.index, at.index);
            d.exact(trial + ".point", point_json(et.point), point_json(at.point));
            d.exact(trial + ".accessible", et.accessible, at.accessible);
            d.bisected(trial, &et, &at);
            d.count(trial + ".occluded_samples", et.occluded_samples, at.occluded_samples);
        }
    }
    return d.lines;
}

}  // namespace visaccess
