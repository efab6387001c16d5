#include "visaccess/analysis/map_json.hpp"

#include <cmath>

namespace visaccess {
namespace {

const char* counted_name(MapCount c) {
    switch (c) {
        case MapCount::coarse: return "coarse";
        case MapCount::proved_free: return "proved_free";
        case MapCount::proved_blocked: return "proved_blocked";
        default: return "fine";
    }
}

// Rounded to 1 / per_unit, divided last: 95238 / 1e6 prints as 0.095238, where 95238 * 1e-6
// prints as 0.09523799999999999.
double rounded(double v, double per_unit) { return std::round(v * per_unit) / per_unit; }

}  // namespace

Json map_json(const AccessMap& map, const std::vector<StoredAccessVerdict>& access, bool strip) {
    Json j;
    j["format"] = "visaccess/map-1";
    j["scene"] = map.scene;
    j["target"] = map.target;
    j["frame"] = "world";
    if (!strip) {
        j["oracle"] = map.oracle;
        j["renderer"] = map.renderer;
    }
    j["settings"] = map.settings;
    Json dirs = Json::array();
    for (const MapDirection& d : map.directions) {
        Json e = {{"direction", point_json(d.direction)}, {"retrievable", d.retrievable},
                  {"occluded_samples", d.occluded_samples}};
        // Fast counts: how the count was reached (a coarse count is of some fine samples).
        if (map.settings.counts == Counts::fast) e["counted"] = counted_name(d.counted);
        dirs.push_back(std::move(e));
    }
    j["directions"] = std::move(dirs);
    j["free_fraction"] = rounded(map.free_fraction(), 1e6);
    Json stored = Json::array();
    for (const StoredAccessVerdict& a : access)
        stored.push_back({{"name", a.name}, {"direction", point_json(a.direction)}, {"retrievable", a.retrievable},
                          {"occluded_samples", a.occluded_samples}, {"nearest", a.nearest},
                          {"nearest_angle_deg", rounded(a.angle_deg, 1e3)}, {"agrees", a.agrees}});
    j["access"] = std::move(stored);
    if (!strip) {
        const MapTiming& t = map.timing;
        j["timing_ms"] = {{"total", t.total_ms},          {"bodies", t.bodies_ms},
                          {"views", t.views_ms},          {"proofs", t.proofs_ms},
                          {"oracle", t.oracle_ms},        {"environment_passes", t.environment_passes},
                          {"oracle_queries", t.oracle_queries}, {"proved_free", t.proved_free}, {"proved_blocked", t.proved_blocked},
                          {"coarse_decided", t.coarse_decided}};
    }
    return j;
}

}  // namespace visaccess
