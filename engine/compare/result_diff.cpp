#include "visaccess/compare/result_diff.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <utility>

#include "visaccess/core/error.hpp"

namespace visaccess {
namespace {

using Json = nlohmann::ordered_json;

// A value as a difference line shows it: a golden holding a megabyte string must not print
// a megabyte line.
std::string shown_json(const Json& v) {
    // Replacing bad UTF-8 instead of throwing: a line about a difference must always print.
    std::string text = v.dump(-1, ' ', false, Json::error_handler_t::replace);
    if (text.size() > 200) text = text.substr(0, 200) + "... (" + std::to_string(text.size()) + " characters)";
    return text;
}

struct TooDeep {};

class Differ {
public:
    Differ(const CountTolerance& t, const BisectionTolerance& lengths) : tolerance_(t), lengths_(lengths) {}
    std::vector<std::string> lines;

    void exact(const std::string& where, const Json& e, const Json& a) {
        if (!same_json(e, a)) lines.push_back(where + ": expected " + shown_json(e) + ", got " + shown_json(a));
    }
    void count(const std::string& where, const Json& e, const Json& a) {
        const auto is_count = [](const Json& v) { return v.is_number_integer() && v.get<long long>() >= 0; };
        if (!is_count(e) || !is_count(a)) return exact(where, e, a);
        const auto x = e.get<std::uint64_t>(), y = a.get<std::uint64_t>();
        if ((x == 0) != (y == 0))
            lines.push_back(where + ": expected " + std::to_string(x) + ", got " + std::to_string(y) +
                            " (the verdict differs: zero against non-zero)");
        else if (!tolerance_.accepts(x, y))
            lines.push_back(where + ": expected " + std::to_string(x) + ", got " + std::to_string(y) + " (differs by " +
                            std::to_string(x > y ? x - y : y - x) + ", " + tolerance_.name + " tolerance allows " +
                            std::to_string(tolerance_.allowed(x, y)) + ")");
    }
    // A bisected value (or null where not measured): equal within `allowed`.
    void near(const std::string& where, const Json& e, const Json& a, double allowed) {
        if (!e.is_number() || !a.is_number()) return exact(where, e, a);
        const double x = e.get<double>(), y = a.get<double>();
        if (std::abs(x - y) > allowed)
            lines.push_back(where + ": expected " + shown_json(e) + ", got " + shown_json(a) + " (differs by " +
                            shown_json(std::abs(x - y)) + ", " + lengths_.name + " tolerance allows " + shown_json(allowed) + ")");
    }
    // The bisected members of a trial or of the result, each within one step of its kind.
    void bisected(const std::string& where, const Json& e, const Json& a) {
        near(where + ".stand_off", at(e, "stand_off"), at(a, "stand_off"), lengths_.length(resolution));
        near(where + ".overlap", at(e, "overlap"), at(a, "overlap"), lengths_.overlap(resolution, finger_length));
        near(where + ".clearance", at(e, "clearance"), at(a, "clearance"), lengths_.length(resolution));
    }
    static Json at(const Json& j, const char* key) { return j.contains(key) ? j.at(key) : Json(); }
    double resolution = 0, finger_length = 1;  // of the expected document

private:
    const CountTolerance& tolerance_;
    const BisectionTolerance& lengths_;
};

}  // namespace

Json read_result_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw UsageError("cannot read '" + path + "'");
    // nlohmann's parser keeps its own stack (no recursion); the callback stops it at the
    // first value nested too deep, before such a tree exists.
    const Json::parser_callback_t depth_guard = [](int depth, Json::parse_event_t event, Json&) {
        if ((event == Json::parse_event_t::object_start || event == Json::parse_event_t::array_start) &&
            static_cast<std::size_t>(depth) >= max_result_depth)
            throw TooDeep{};
        return true;
    };
    try {
        return Json::parse(in, depth_guard);
    } catch (const TooDeep&) {
        throw UsageError("'" + path + "' nests deeper than " + std::to_string(max_result_depth) +
                         " levels; a visaccess/result-1 document is 5 deep");
    } catch (const Json::exception& e) {
        throw UsageError("'" + path + "' is not JSON: " + std::string(e.what()));
    }
}

bool same_json(const Json& a, const Json& b) {
    if (a == b) return true;  // the common case, and cheap
    if (!a.is_structured() || !b.is_structured()) return false;
    // nlohmann::json keeps objects in a std::map: equal whatever the order of the keys.
    const auto unordered = [](const Json& j) {
        return nlohmann::json::parse(j.dump(-1, ' ', false, Json::error_handler_t::replace));
    };
    return unordered(a) == unordered(b);
}

std::size_t json_depth(const Json& j) {
    std::size_t deepest = 0;
    std::vector<std::pair<const Json*, std::size_t>> todo{{&j, 0}};
    while (!todo.empty()) {
        const auto [v, depth] = todo.back();
        todo.pop_back();
        if (!v->is_structured()) continue;
        deepest = std::max(deepest, depth + 1);
        for (const auto& child : *v) todo.push_back({&child, depth + 1});
    }
    return deepest;
}

std::optional<std::string> result_document_defect(const Json& j) {
    if (!j.is_object()) return "it is not a JSON object";
    if (!j.contains("result")) return "it has no 'result'";
    const Json& r = j.at("result");
    if (!r.is_object()) return "its 'result' is not an object";
    if (!r.contains("accessible") || !r.at("accessible").is_boolean()) return "its 'result' has no boolean 'accessible'";
    if (!j.contains("directions") || !j.at("directions").is_array()) return "it has no 'directions' list";
    std::size_t i = 0;
    for (const Json& d : j.at("directions")) {
        if (!d.is_object() || !d.contains("name") || !d.at("name").is_string())
            return "its directions[" + std::to_string(i) + "] is not an object with a string 'name'";
        ++i;
    }
    return std::nullopt;
}

std::vector<std::string> diff_results(const Json& expected, const Json& actual, const CountTolerance& tolerance,
                                      const BisectionTolerance& lengths) {
    // Bounded depth keeps the recursive comparisons and dumps below within a small stack.
    for (const Json* doc : {&expected, &actual})
        if (json_depth(*doc) > max_result_depth)
            throw std::invalid_argument("diff_results: a document nests deeper than " + std::to_string(max_result_depth) + " levels");
    Differ d(tolerance, lengths);
    for (const char* key : {"format", "scene", "target", "settings", "gripper", "capture", "octree"})
        d.exact(key, Differ::at(expected, key), Differ::at(actual, key));
    // The pixel and the finger length that a bisection step is worth (a document of another
    // scene differs in its settings or gripper already, above).
    const Json resolution = Differ::at(Differ::at(expected, "settings"), "resolution");
    const Json length = Differ::at(Differ::at(expected, "gripper"), "finger_length");
    if (resolution.is_number()) d.resolution = resolution.get<double>();
    if (length.is_number() && length.get<double>() > 0) d.finger_length = length.get<double>();
    const Json er = Differ::at(expected, "result"), ar = Differ::at(actual, "result");
    if (er.is_object() && ar.is_object()) {
        for (const auto& [key, value] : er.items())
            if (key != "stand_off" && key != "overlap" && key != "clearance") d.exact("result." + key, value, Differ::at(ar, key.c_str()));
        for (const auto& [key, value] : ar.items())
            if (!er.contains(key)) d.exact("result." + key, Json(), value);
        d.bisected("result", er, ar);
    } else {
        d.exact("result", er, ar);
    }
    const Json ed = Differ::at(expected, "directions"), ad = Differ::at(actual, "directions");
    if (!ed.is_array() || !ad.is_array() || ed.size() != ad.size()) {
        d.exact("directions (count)", ed.is_array() ? Json(ed.size()) : Json(), ad.is_array() ? Json(ad.size()) : Json());
        return d.lines;
    }
    for (std::size_t i = 0; i < ed.size(); ++i) {
        const Json& e = ed[i];
        const Json& a = ad[i];
        const std::string name = "directions[" + shown_json(Differ::at(e, "name")) + "]";
        for (const char* key : {"name", "priority", "direction", "evaluated", "grid", "accessible"})
            d.exact(name + "." + key, Differ::at(e, key), Differ::at(a, key));
        const Json eo = Differ::at(e, "object"), ao = Differ::at(a, "object");
        d.count(name + ".object.occluded_samples", Differ::at(eo, "occluded_samples"), Differ::at(ao, "occluded_samples"));
        d.exact(name + ".object.retrievable", Differ::at(eo, "retrievable"), Differ::at(ao, "retrievable"));
        const Json eg = Differ::at(e, "gripper"), ag = Differ::at(a, "gripper");
        if (!eg.is_array() || !ag.is_array() || eg.size() != ag.size()) {
            d.exact(name + ".gripper (samples tried)", eg.is_array() ? Json(eg.size()) : Json(),
                    ag.is_array() ? Json(ag.size()) : Json());
            continue;
        }
        for (std::size_t k = 0; k < eg.size(); ++k) {
            const std::string trial = name + ".gripper[" + std::to_string(k) + "]";
            for (const char* key : {"index", "point", "accessible"})
                d.exact(trial + "." + key, Differ::at(eg[k], key), Differ::at(ag[k], key));
            d.bisected(trial, eg[k], ag[k]);
            d.count(trial + ".occluded_samples", Differ::at(eg[k], "occluded_samples"), Differ::at(ag[k], "occluded_samples"));
        }
    }
    return d.lines;
}

}  // namespace visaccess
