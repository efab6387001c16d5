#include "compare/result_diff.hpp"

namespace visaccess {
namespace {

using Json = nlohmann::ordered_json;

class Differ {
public:
    Differ(const CountTolerance& t) : tolerance_(t) {}
    std::vector<std::string> lines;

    void exact(const std::string& where, const Json& e, const Json& a) {
        if (e != a) lines.push_back(where + ": expected " + e.dump() + ", got " + a.dump());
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
    static Json at(const Json& j, const char* key) { return j.contains(key) ? j.at(key) : Json(); }

private:
    const CountTolerance& tolerance_;
};

}  // namespace

std::vector<std::string> diff_results(const Json& expected, const Json& actual, const CountTolerance& tolerance) {
    Differ d(tolerance);
    for (const char* key : {"format", "scene", "target", "settings", "result"})
        d.exact(key, Differ::at(expected, key), Differ::at(actual, key));
    const Json ed = Differ::at(expected, "directions"), ad = Differ::at(actual, "directions");
    if (!ed.is_array() || !ad.is_array() || ed.size() != ad.size()) {
        d.exact("directions (count)", ed.is_array() ? Json(ed.size()) : Json(), ad.is_array() ? Json(ad.size()) : Json());
        return d.lines;
    }
    for (std::size_t i = 0; i < ed.size(); ++i) {
        const Json& e = ed[i];
        const Json& a = ad[i];
        const std::string name = "directions[" + Differ::at(e, "name").dump() + "]";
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
            for (const char* key : {"index", "point", "accessible", "overlap"})
                d.exact(trial + "." + key, Differ::at(eg[k], key), Differ::at(ag[k], key));
            d.count(trial + ".occluded_samples", Differ::at(eg[k], "occluded_samples"), Differ::at(ag[k], "occluded_samples"));
        }
    }
    return d.lines;
}

}  // namespace visaccess
