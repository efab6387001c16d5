#include "visaccess/analysis/result_json.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <utility>
#include <vector>

#include "visaccess/core/error.hpp"
#include "visaccess/world/query_bodies.hpp"

namespace visaccess {

ResultFormatError::ResultFormatError(std::string path, std::string problem, bool missing)
    : std::runtime_error(path.empty() ? "it " + problem : "its '" + path + "' " + problem),
      path_(std::move(path)), problem_(std::move(problem)), missing_(missing) {}

ResultFormatError ResultFormatError::within(const std::string& member) const {
    const std::string sep = path_.empty() || path_[0] == '[' ? "" : ".";
    return {member + sep + path_, problem_, missing_};
}

namespace {

// --- Reading: every value checked for its kind, every object for its members ---------------

std::string kind_of(const Json& v) {
    if (v.is_null()) return "null";
    if (v.is_boolean()) return "a boolean";
    if (v.is_string()) return "a string";
    if (v.is_number()) return "a number";
    if (v.is_object()) return "an object";
    return "an array";
}

[[noreturn]] void wrong_kind(const Json& v, const std::string& expected) {
    throw ResultFormatError("", "is " + kind_of(v) + ", expected " + expected, false);
}

double number(const Json& v) {
    if (!v.is_number()) wrong_kind(v, "a number");
    return v.get<double>();
}

std::uint64_t count(const Json& v) {
    if (!v.is_number_integer() || (!v.is_number_unsigned() && v.get<std::int64_t>() < 0))
        wrong_kind(v, "a whole number of at least 0");
    return v.get<std::uint64_t>();
}

bool boolean(const Json& v) {
    if (!v.is_boolean()) wrong_kind(v, "true or false");
    return v.get<bool>();
}

std::string text(const Json& v) {
    if (!v.is_string()) wrong_kind(v, "a string");
    return v.get<std::string>();
}

// Each element of an array read by `read`, an element's defect placed at its index.
template <class Read>
auto list(const Json& v, Read read) {
    if (!v.is_array()) wrong_kind(v, "an array");
    std::vector<decltype(read(v))> out;
    for (std::size_t i = 0; i < v.size(); ++i) {
        try {
            out.push_back(read(v[i]));
        } catch (const ResultFormatError& e) {
            throw e.within("[" + std::to_string(i) + "]");
        }
    }
    return out;
}

Vec3 point(const Json& v) {
    if (!v.is_array() || v.size() != 3) wrong_kind(v, "[x, y, z]");
    const std::vector<double> xyz = list(v, number);
    return {xyz[0], xyz[1], xyz[2]};
}

std::optional<double> measured(const Json& v) {
    if (v.is_null()) return std::nullopt;
    if (!v.is_number()) wrong_kind(v, "a number or null");
    return v.get<double>();
}

template <class T>
T part(const Json& v) {
    return v.get<T>();  // its from_json
}

// One object of a result: its members read by name, a defect placed under the member's
// name; a member the format does not have is a defect too (a golden edited by hand with a
// misspelt key must not pass as one without it).
class Members {
public:
    Members(const Json& j, std::initializer_list<const char*> known) : j_(j) {
        if (!j.is_object()) wrong_kind(j, "an object");
        // (No structured binding here: clang 14, the fuzz builds' compiler, cannot capture one.)
        for (const auto& member : j.items()) {
            const std::string& key = member.key();
            if (std::none_of(known.begin(), known.end(), [&](const char* k) { return key == k; }))
                throw ResultFormatError(key, "is not a member of a visaccess/result-1 result", false);
        }
    }
    bool has(const char* key) const { return j_.contains(key); }
    template <class Read>
    auto operator()(const char* key, Read read) const {
        if (!has(key)) throw ResultFormatError("", std::string("has no '") + key + "'", true);
        try {
            return read(j_.at(key));
        } catch (const ResultFormatError& e) {
            throw e.within(key);
        }
    }

private:
    const Json& j_;
};

// Names of the settings' enumerations, one table each way.
template <class E>
using Names = std::initializer_list<std::pair<E, const char*>>;
const Names<Mode> mode_names = {{Mode::near, "near"}, {Mode::far, "far"}};
const Names<ContactOrder> order_names = {
    {ContactOrder::center, "center"}, {ContactOrder::top, "top"}, {ContactOrder::listed, "listed"}};
const Names<Counts> counts_names = {{Counts::full, "full"}, {Counts::fast, "fast"}};

template <class E>
const char* name_of(E e, Names<E> names) {
    for (const auto& [value, name] : names)
        if (value == e) return name;
    return "";  // every enumerator is in its table
}

template <class E>
E named(const Json& v, Names<E> names) {
    const std::string t = text(v);
    std::string choices;
    for (const auto& [value, name] : names) {
        if (t == name) return value;
        choices += (choices.empty() ? "" : ", ") + std::string(name);
    }
    throw ResultFormatError("", "is " + Json(t).dump() + ", expected one of " + choices, false);
}

int grid_edge(const Json& v) {
    const std::uint64_t n = count(v);
    if (n > static_cast<std::uint64_t>(std::numeric_limits<int>::max())) wrong_kind(v, "a grid edge in pixels");
    return static_cast<int>(n);
}

// --- Writing -----------------------------------------------------------------------------

double nm(double v) {
    const double r = std::round(v * 1e9) / 1e9;
    return r == 0.0 ? 0.0 : r;  // no "-0.0"
}

const char* const result_format = "visaccess/result-1";

}  // namespace

Json point_json(const Vec3& v) { return Json::array({nm(v.x()), nm(v.y()), nm(v.z())}); }
Json measured_json(const std::optional<double>& v) { return v ? Json(nm(*v)) : Json(nullptr); }
Json gripper_json(const AnalysisResult& r) { return {{"id", r.gripper}, {"finger_length", r.finger_length}}; }

void to_json(Json& j, const AnalysisSettings& s) {
    Json priorities = Json::object();
    for (const auto& [name, p] : s.priorities) priorities[name] = p;
    j = {{"resolution", s.resolution},
         {"contact_tolerance", s.contact_tolerance},
         {"locality_radius", s.locality_radius ? Json(*s.locality_radius) : Json(nullptr)},
         {"mode", name_of(s.mode, mode_names)},
         {"contact_order", name_of(s.contact_order, order_names)},
         {"quality", s.quality},
         {"min_overlap", s.min_overlap},
         {"priorities", priorities},
         {"clearance", s.clearance},
         {"min_clearance", s.min_clearance},
         {"conservative", s.conservative}};
    // Written only where it is not the default, so results of full counts read as before.
    if (s.counts != Counts::full) j["counts"] = name_of(s.counts, counts_names);
    // The side tolerance in force (its default follows the mode), written where it erodes:
    // results of the paper's test read as before.
    if (const double side = side_tolerance(s); side > 0) j["side_tolerance"] = side;
}

void from_json(const Json& j, AnalysisSettings& s) {
    const Members m(j, {"resolution", "contact_tolerance", "locality_radius", "mode", "contact_order", "quality",
                        "min_overlap", "priorities", "clearance", "min_clearance", "conservative", "counts",
                        "side_tolerance"});
    s.resolution = m("resolution", number);
    s.contact_tolerance = m("contact_tolerance", number);
    s.locality_radius = m("locality_radius", measured);
    s.mode = m("mode", [](const Json& v) { return named(v, mode_names); });
    s.contact_order = m("contact_order", [](const Json& v) { return named(v, order_names); });
    s.quality = m("quality", boolean);
    s.min_overlap = m("min_overlap", number);
    s.priorities = m("priorities", [](const Json& v) {
        if (!v.is_object()) wrong_kind(v, "an object of access names and priorities");
        std::vector<std::pair<std::string, double>> out;
        for (const auto& [name, p] : v.items()) {
            try {
                out.emplace_back(name, number(p));
            } catch (const ResultFormatError& e) {
                throw e.within(name);
            }
        }
        return out;
    });
    s.clearance = m("clearance", boolean);
    s.min_clearance = m("min_clearance", number);
    s.conservative = m("conservative", boolean);
    if (m.has("counts")) s.counts = m("counts", [](const Json& v) { return named(v, counts_names); });
    if (m.has("side_tolerance")) {
        s.side_tolerance = m("side_tolerance", number);
        if (!(*s.side_tolerance > 0)) throw ResultFormatError("side_tolerance", "is not above 0 (it is written only where it erodes)", false);
    }
}

void to_json(Json& j, const CaptureSummary& c) {
    Json planes = Json::array();
    for (const ExtractedPlane& p : c.planes) {
        Json polygon = Json::array();
        for (const Vec3& q : p.polygon) polygon.push_back(point_json(q));
        planes.push_back({{"normal", point_json(p.normal)}, {"offset", nm(p.offset)}, {"inliers", p.inliers}, {"polygon", polygon}});
    }
    j = {{"points", c.points}, {"planes", planes}, {"object_points", c.object_points}, {"octree_points", c.octree_points}};
}

void from_json(const Json& j, CaptureSummary& c) {
    const Members m(j, {"points", "planes", "object_points", "octree_points"});
    c.points = m("points", count);
    c.planes = m("planes", [](const Json& v) {
        return list(v, [](const Json& p) {
            const Members plane(p, {"normal", "offset", "inliers", "polygon"});
            ExtractedPlane e;
            e.normal = plane("normal", point);
            e.offset = plane("offset", number);
            e.inliers = plane("inliers", count);
            e.polygon = plane("polygon", [](const Json& q) { return list(q, point); });
            return e;
        });
    });
    c.object_points = m("object_points", count);
    c.octree_points = m("octree_points", count);
}

void to_json(Json& j, const OctreeSummary& o) {
    j = {{"points", o.points}, {"leaves", o.leaves}, {"cells", o.cells}, {"cells_per_level", o.cells_per_level}};
}

void from_json(const Json& j, OctreeSummary& o) {
    const Members m(j, {"points", "leaves", "cells", "cells_per_level"});
    o.points = m("points", count);
    o.leaves = m("leaves", count);
    o.cells = m("cells", count);
    for (const std::uint64_t n : m("cells_per_level", [](const Json& v) { return list(v, count); }))
        o.cells_per_level.push_back(n);
}

void to_json(Json& j, const GripperTrial& t) {
    j = {{"index", t.index}, {"point", point_json(t.point)}, {"occluded_samples", t.occluded_samples}};
    if (t.coarse) j["coarse"] = true;
    j.update({{"accessible", t.accessible}, {"stand_off", measured_json(t.stand_off)},
              {"overlap", measured_json(t.overlap)}, {"clearance", measured_json(t.clearance)}});
}

// `coarse: true` marks a count of the coarse grid (analysis.counts: fast); it is never written false.
static bool coarse_mark(const Json& v) {
    if (!boolean(v)) throw ResultFormatError("", "is false; a count of the fine grid has no 'coarse'", false);
    return true;
}
// `proved: true` marks an object's blocked count proved on the CPU (analysis.counts: fast).
static bool proved_mark(const Json& v) {
    if (!boolean(v)) throw ResultFormatError("", "is false; a count the oracle gave has no 'proved'", false);
    return true;
}

void from_json(const Json& j, GripperTrial& t) {
    const Members m(j, {"index", "point", "occluded_samples", "coarse", "accessible", "stand_off", "overlap", "clearance"});
    t.index = m("index", count);
    t.point = m("point", point);
    t.occluded_samples = m("occluded_samples", count);
    if (m.has("coarse")) t.coarse = m("coarse", coarse_mark);
    t.accessible = m("accessible", boolean);
    t.stand_off = m("stand_off", measured);
    t.overlap = m("overlap", measured);
    t.clearance = m("clearance", measured);
}

void to_json(Json& j, const DirectionResult& d) {
    j = {{"name", d.name}, {"priority", d.priority}, {"direction", point_json(d.direction)}, {"evaluated", d.evaluated}};
    if (d.evaluated) {
        j["grid"] = {d.grid_width, d.grid_height};
        Json& object = j["object"] = {{"occluded_samples", d.object_occluded_samples}};
        if (d.object_coarse) object["coarse"] = true;
        if (d.object_proved) object["proved"] = true;
        object["retrievable"] = d.retrievable;
    }
    j["gripper"] = Json::array();
    for (const GripperTrial& t : d.gripper) j["gripper"].push_back(Json(t));
    j["accessible"] = d.accessible;
}

void from_json(const Json& j, DirectionResult& d) {
    const Members m(j, {"name", "priority", "direction", "evaluated", "grid", "object", "gripper", "accessible"});
    d.name = m("name", text);
    d.priority = m("priority", number);
    d.direction = m("direction", point);
    d.evaluated = m("evaluated", boolean);
    if (d.evaluated) {
        const auto grid = m("grid", [](const Json& v) {
            if (!v.is_array() || v.size() != 2) wrong_kind(v, "[width, height]");
            return list(v, grid_edge);
        });
        d.grid_width = grid[0];
        d.grid_height = grid[1];
        m("object", [&](const Json& v) {
            const Members object(v, {"occluded_samples", "coarse", "proved", "retrievable"});
            d.object_occluded_samples = object("occluded_samples", count);
            if (object.has("coarse")) d.object_coarse = object("coarse", coarse_mark);
            if (object.has("proved")) d.object_proved = object("proved", proved_mark);
            if (d.object_coarse && d.object_proved)
                throw ResultFormatError("proved", "is there beside 'coarse'; a count is one or the other", false);
            if (d.object_proved && d.object_occluded_samples == 0)
                throw ResultFormatError("proved", "marks a count of 0; a proved count is of occluded samples", false);
            d.retrievable = object("retrievable", boolean);
        });
    } else {
        // Far mode left it out: nothing was measured along it.
        for (const char* key : {"grid", "object"})
            if (m.has(key)) throw ResultFormatError(key, "is there, but the direction was not evaluated", false);
    }
    d.gripper = m("gripper", [](const Json& v) { return list(v, part<GripperTrial>); });
    if (!d.evaluated && !d.gripper.empty())
        throw ResultFormatError("gripper", "lists samples, but the direction was not evaluated", false);
    d.accessible = m("accessible", boolean);
}

void to_json(Json& j, const AnalysisResult& r) {
    j = Json::object();
    j["format"] = result_format;
    j["scene"] = r.scene;
    j["oracle"] = r.oracle;
    if (!r.renderer.empty()) j["renderer"] = r.renderer;
    j["target"] = r.target;
    j["settings"] = r.settings;
    j["gripper"] = gripper_json(r);
    if (r.capture) j["capture"] = *r.capture;
    if (r.octree) j["octree"] = *r.octree;
    j["directions"] = Json::array();
    for (const DirectionResult& d : r.directions) j["directions"].push_back(Json(d));
    if (r.choice) {
        const DirectionResult& d = r.directions[r.choice->direction];
        const GripperTrial& t = d.gripper[r.choice->trial];
        j["result"] = {{"accessible", true}, {"direction", d.name}, {"sample_index", t.index},
                       {"contact_point", point_json(t.point)}, {"stand_off", measured_json(t.stand_off)},
                       {"overlap", measured_json(t.overlap)}, {"clearance", measured_json(t.clearance)}};
    } else {
        j["result"] = {{"accessible", false}};
    }
    const Timing& t = r.timing;
    Json per_direction = Json::object();
    for (const DirectionResult& d : r.directions)
        if (d.evaluated) per_direction[d.name] = d.analysis_ms;
    j["timing_ms"] = {{"load", t.load_ms}, {"octree", t.octree_ms}, {"analysis", t.analysis_ms},
                      {"environment", t.environment_ms}, {"queries", t.query_ms},
                      {"environment_passes", t.environment_passes}, {"query_count", t.queries},
                      {"per_direction", per_direction}};
    if (r.capture) {
        j["timing_ms"]["planes"] = t.planes_ms;
        j["timing_ms"]["objects"] = t.objects_ms;
    }
}

namespace {

// `result`: the chosen access, which must be one of the samples tried, as they say it.
std::optional<Choice> read_choice(const Json& j, const std::vector<DirectionResult>& directions) {
    const Members m(j, {"accessible", "direction", "sample_index", "contact_point", "stand_off", "overlap", "clearance"});
    if (!m("accessible", boolean)) {
        for (const char* key : {"direction", "sample_index", "contact_point", "stand_off", "overlap", "clearance"})
            if (m.has(key)) throw ResultFormatError(key, "is there, but nothing is accessible", false);
        return std::nullopt;
    }
    const std::string name = m("direction", text);
    const auto d = std::find_if(directions.begin(), directions.end(), [&](const DirectionResult& x) { return x.name == name; });
    if (d == directions.end()) throw ResultFormatError("direction", "names no direction of 'directions'", false);
    const std::uint64_t index = m("sample_index", count);
    const auto t = std::find_if(d->gripper.begin(), d->gripper.end(), [&](const GripperTrial& x) { return x.index == index; });
    if (t == d->gripper.end())
        throw ResultFormatError("sample_index", "names no sample tried along " + Json(name).dump(), false);
    // The chosen sample's own values: a result whose `result` says otherwise contradicts itself.
    const std::pair<const char*, Json> own[] = {{"contact_point", point_json(t->point)},
                                                {"stand_off", measured_json(t->stand_off)},
                                                {"overlap", measured_json(t->overlap)},
                                                {"clearance", measured_json(t->clearance)}};
    for (const auto& [key, value] : own)
        if (m(key, [](const Json& v) { return v; }) != value)
            throw ResultFormatError(key, "is not that of sample " + std::to_string(index) + " along " + Json(name).dump() +
                                             " (" + value.dump() + ")", false);
    return Choice{static_cast<std::size_t>(d - directions.begin()), static_cast<std::size_t>(t - d->gripper.begin())};
}

// `timing_ms`, with each evaluated direction's share into it.
void read_timing(const Json& j, AnalysisResult& r) {
    const Members m(j, {"load", "octree", "analysis", "environment", "queries", "environment_passes", "query_count",
                        "per_direction", "planes", "objects"});
    Timing& t = r.timing;
    t.load_ms = m("load", number);
    t.octree_ms = m("octree", number);
    t.analysis_ms = m("analysis", number);
    t.environment_ms = m("environment", number);
    t.query_ms = m("queries", number);
    t.environment_passes = m("environment_passes", count);
    t.queries = m("query_count", count);
    // The capture's parts of loading come with a capture only.
    if (r.capture) {
        t.planes_ms = m("planes", number);
        t.objects_ms = m("objects", number);
    } else {
        for (const char* key : {"planes", "objects"})
            if (m.has(key)) throw ResultFormatError(key, "is there, but the result has no 'capture'", false);
    }
    m("per_direction", [&](const Json& v) {
        if (!v.is_object()) wrong_kind(v, "an object of direction names and milliseconds");
        for (const auto& member : v.items()) {
            const std::string& name = member.key();
            if (std::none_of(r.directions.begin(), r.directions.end(),
                             [&](const DirectionResult& d) { return d.evaluated && d.name == name; }))
                throw ResultFormatError(name, "is not an evaluated direction", false);
        }
        for (DirectionResult& d : r.directions) {
            if (!d.evaluated) continue;
            if (!v.contains(d.name)) throw ResultFormatError("", "has no '" + d.name + "'", true);
            try {
                d.analysis_ms = number(v.at(d.name));
            } catch (const ResultFormatError& e) {
                throw e.within(d.name);
            }
        }
    });
}

}  // namespace

void from_json(const Json& j, AnalysisResult& r) {
    const Members m(j, {"format", "scene", "oracle", "renderer", "target", "settings", "gripper", "capture", "octree",
                        "directions", "result", "timing_ms"});
    const std::string format = m("format", text);
    if (format != result_format)
        throw ResultFormatError("format", "is " + Json(format).dump() + ", expected \"" + result_format + "\"", false);
    r.scene = m("scene", text);
    if (m.has("oracle")) r.oracle = m("oracle", text);
    if (m.has("renderer")) r.renderer = m("renderer", text);
    r.target = m("target", text);
    r.settings = m("settings", part<AnalysisSettings>);
    m("gripper", [&](const Json& v) {
        const Members gripper(v, {"id", "finger_length"});
        r.gripper = gripper("id", text);
        r.finger_length = gripper("finger_length", number);
    });
    if (m.has("capture")) r.capture = m("capture", part<CaptureSummary>);
    if (m.has("octree")) r.octree = m("octree", part<OctreeSummary>);
    r.directions = m("directions", [](const Json& v) { return list(v, part<DirectionResult>); });
    if (r.settings.counts == Counts::full)
        for (const DirectionResult& d : r.directions) {
            if (d.object_coarse || std::any_of(d.gripper.begin(), d.gripper.end(), [](const GripperTrial& t) { return t.coarse; }))
                throw ResultFormatError("directions", "hold a count of the coarse grid, but settings.counts is not \"fast\"", false);
            else if (d.object_proved)
                throw ResultFormatError("directions", "hold a count proved on the CPU, but settings.counts is not \"fast\"", false);
        }
    r.choice = m("result", [&](const Json& v) { return read_choice(v, r.directions); });
    if (m.has("timing_ms")) m("timing_ms", [&](const Json& v) { read_timing(v, r); });
}

Json stripped_result_json(const AnalysisResult& r) {
    Json j = r;
    j.erase("timing_ms");
    j.erase("renderer");
    j.erase("oracle");
    return j;
}

namespace {
struct TooDeep {};
}  // namespace

AnalysisResult read_result_file(const std::string& path) {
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
    Json j;
    try {
        j = Json::parse(in, depth_guard);
    } catch (const TooDeep&) {
        throw UsageError("'" + path + "' nests deeper than " + std::to_string(max_result_depth) +
                         " levels; a visaccess/result-1 document is 5 deep");
    } catch (const Json::exception& e) {
        throw UsageError("'" + path + "' is not JSON: " + std::string(e.what()));
    }
    try {
        return j.get<AnalysisResult>();
    } catch (const ResultFormatError& e) {
        // A key is the file's text: a megabyte key must not make a megabyte message.
        std::string what = e.what();
        if (what.size() > 300) what = what.substr(0, 300) + "... (" + std::to_string(what.size()) + " characters)";
        throw UsageError("'" + path + "' is not a " + std::string(e.missing() ? "complete " : "") +
                         "visaccess/result-1 result: " + what);
    }
}

}  // namespace visaccess
