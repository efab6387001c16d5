#include "visaccess/report/result_json.hpp"

#include <cmath>

namespace visaccess {

// Coordinates rounded to the nanometre: far below any pixel, and the JSON stays the same
// whatever the last bits of a transform.
static double nm(double v) {
    const double r = std::round(v * 1e9) / 1e9;
    return r == 0.0 ? 0.0 : r;  // no "-0.0"
}

static Json vec(const Vec3& v) { return Json::array({nm(v.x()), nm(v.y()), nm(v.z())}); }
// A bisected length or an overlap, null where it was not measured.
static Json measured(const std::optional<double>& v) { return v ? Json(nm(*v)) : Json(nullptr); }

static const char* mode_name(Mode m) { return m == Mode::near ? "near" : "far"; }
static const char* order_name(ContactOrder o) {
    return o == ContactOrder::center ? "center" : o == ContactOrder::top ? "top" : "listed";
}

Json result_to_json(const AnalysisResult& r) {
    Json j;
    j["format"] = "visaccess/result-1";
    j["scene"] = r.scene;
    j["oracle"] = r.oracle;
    if (!r.renderer.empty()) j["renderer"] = r.renderer;
    j["target"] = r.target;
    const AnalysisSettings& s = r.settings;
    Json priorities = Json::object();
    for (const auto& [name, p] : s.priorities) priorities[name] = p;
    j["settings"] = {{"resolution", s.resolution},
                     {"contact_tolerance", s.contact_tolerance},
                     {"locality_radius", s.locality_radius ? Json(*s.locality_radius) : Json(nullptr)},
                     {"mode", mode_name(s.mode)},
                     {"contact_order", order_name(s.contact_order)},
                     {"quality", s.quality},
                     {"min_overlap", s.min_overlap},
                     {"priorities", priorities},
                     {"clearance", s.clearance},
                     {"min_clearance", s.min_clearance},
                     {"conservative", s.conservative}};
    j["gripper"] = {{"id", r.gripper}, {"finger_length", r.finger_length}};
    if (r.capture) {
        const CaptureSummary& c = *r.capture;
        Json planes = Json::array();
        for (const ExtractedPlane& p : c.planes) {
            Json polygon = Json::array();
            for (const Vec3& q : p.polygon) polygon.push_back(vec(q));
            planes.push_back({{"normal", vec(p.normal)}, {"offset", nm(p.offset)}, {"inliers", p.inliers}, {"polygon", polygon}});
        }
        j["capture"] = {{"points", c.points}, {"planes", planes}, {"object_points", c.object_points},
                        {"octree_points", c.octree_points}};
    }
    if (r.octree)
        j["octree"] = {{"points", r.octree->points}, {"leaves", r.octree->leaves}, {"cells", r.octree->cells},
                       {"cells_per_level", r.octree->cells_per_level}};
    Json dirs = Json::array();
    for (const auto& d : r.directions) {
        Json dj;
        dj["name"] = d.name;
        dj["priority"] = d.priority;
        dj["direction"] = vec(d.direction);
        dj["evaluated"] = d.evaluated;
        if (d.evaluated) {
            dj["grid"] = {d.grid_width, d.grid_height};
            dj["object"] = {{"occluded_samples", d.object_occluded_samples}, {"retrievable", d.retrievable}};
            Json g = Json::array();
            for (const auto& t : d.gripper)
                g.push_back({{"index", t.index}, {"point", vec(t.point)}, {"occluded_samples", t.occluded_samples},
                             {"accessible", t.accessible}, {"stand_off", measured(t.stand_off)},
                             {"overlap", measured(t.overlap)}, {"clearance", measured(t.clearance)}});
            dj["gripper"] = g;
        } else {
            dj["gripper"] = Json::array();
        }
        dj["accessible"] = d.accessible;
        dirs.push_back(dj);
    }
    j["directions"] = dirs;
    if (r.choice) {
        const DirectionResult& d = r.directions[r.choice->direction];
        const GripperTrial& t = d.gripper[r.choice->trial];
        j["result"] = {{"accessible", true}, {"direction", d.name}, {"sample_index", t.index},
                       {"contact_point", vec(t.point)}, {"stand_off", measured(t.stand_off)},
                       {"overlap", measured(t.overlap)}, {"clearance", measured(t.clearance)}};
    } else {
        j["result"] = {{"accessible", false}};
    }
    const Timing& t = r.timing;
    Json per_direction = Json::object();
    for (const auto& d : r.directions)
        if (d.evaluated) per_direction[d.name] = d.analysis_ms;
    j["timing_ms"] = {{"load", t.load_ms}, {"octree", t.octree_ms}, {"analysis", t.analysis_ms},
                      {"environment", t.environment_ms}, {"queries", t.query_ms},
                      {"environment_passes", t.environment_passes}, {"query_count", t.queries},
                      {"per_direction", per_direction}};
    if (r.capture) {
        j["timing_ms"]["planes"] = t.planes_ms;
        j["timing_ms"]["objects"] = t.objects_ms;
    }
    return j;
}

Json strip_run_specific(Json result) {
    result.erase("timing_ms");
    result.erase("renderer");
    result.erase("oracle");
    return result;
}

}  // namespace visaccess
