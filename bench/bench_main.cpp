// visaccess-bench: times the analysis of scenes on the GL oracle and the ray caster,
// interleaved run by run so that both see the same machine noise, and reports medians
// and their ratio. Timings are reported, never asserted.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "visaccess/analysis/analysis.hpp"
#include "visaccess/analysis/result_json.hpp"
#include "visaccess/compare/result_diff.hpp"
#include "bench_options.hpp"
#include "visaccess/core/error.hpp"
#include "visaccess/core/timers.hpp"
#include "visaccess/io/scene_loader.hpp"
#include "visaccess/oracle/gl/gl_oracle.hpp"
#include "visaccess/oracle/raycast/raycast_oracle.hpp"

using namespace visaccess;

namespace {

const char* description = R"(Analyses each scene N times (default 15) on the GL oracle and on the Embree ray caster,
alternating, after one warm-up run each (shader compilation, BVH caches). Prints the
median of each timer per oracle and the ray-cast / GL ratio. The two oracles' answers
are compared on every run (oracle-agreement tolerance); any difference exits 1.
)";

double median(std::vector<double> v) { return summarize(std::move(v)).median; }

struct Samples {
    std::vector<double> load, analysis, environment, queries;
    std::vector<std::pair<std::string, std::vector<double>>> directions;  // evaluated ones, in order
    std::size_t passes = 0, query_count = 0;
    void add(const AnalysisResult& r, double load_ms) {
        load.push_back(load_ms);
        analysis.push_back(r.timing.analysis_ms);
        environment.push_back(r.timing.environment_ms);
        queries.push_back(r.timing.query_ms);
        passes = r.timing.environment_passes;
        query_count = r.timing.queries;
        std::size_t k = 0;
        for (const auto& d : r.directions) {
            if (!d.evaluated) continue;
            if (directions.size() <= k) directions.push_back({d.name, {}});
            directions[k++].second.push_back(d.analysis_ms);
        }
    }
    Json to_json() const {
        Json per_direction = Json::object();
        for (const auto& [name, ms] : directions) per_direction[name] = median(ms);
        return {{"load_ms", median(load)},           {"analysis_ms", median(analysis)},
                {"environment_ms", median(environment)}, {"queries_ms", median(queries)},
                {"environment_passes", passes},      {"queries", query_count},
                {"per_direction_ms", per_direction}};
    }
};

}  // namespace

int main(int argc, char** argv) try {
    int repeat = 15;
    GlBackend backend = default_gl_backend();
    std::string json_out;
    std::vector<std::string> scenes;
    CLI::App app(description, bench::program_name(argc, argv));
    bench::add_repeat(app, repeat, 100000);
    bench::add_backend(app, backend);
    app.add_option("--json", json_out, "write the medians as visaccess/bench-1 JSON")->type_name("FILE");
    app.add_option("SCENE", scenes, "scene files");
    if (!bench::parse_command_line(app, argc, argv)) return 0;
    if (scenes.empty()) throw UsageError("no SCENE given (try --help)");
    {
        auto gl = make_gl_oracle(backend);
        auto rc = make_raycast_oracle();
        Json report = {{"format", "visaccess/bench-1"}, {"renderer", gl->renderer()}, {"repeat", repeat},
                       {"scenes", Json::array()}};
        std::printf("GL: %s; ray caster: Embree 3; %d interleaved runs after one warm-up each\n\n",
                    gl->renderer().c_str(), repeat);
        std::printf("%-28s %-8s %9s %9s %9s %9s %6s %5s   (medians, ms)\n", "scene", "oracle", "load", "analysis",
                    "env", "queries", "passes", "qry");
        int disagreeing_scenes = 0;
        for (const std::string& path : scenes) {
            Samples gl_s, rc_s;
            std::string name;  // the scene's own name, from its file
            bool agree = true;
            for (int run = -1; run < repeat && agree; ++run) {
                AnalysisResult answers[2];
                for (Oracle* o : {gl.get(), rc.get()}) {
                    const Stopwatch load;
                    const World world = load_scene(path);
                    const double load_ms = load.elapsed_ms();
                    name = world.name;
                    const AnalysisResult r = analyse(world, *o);
                    if (run >= 0) (o == gl.get() ? gl_s : rc_s).add(r, load_ms);
                    answers[o == gl.get() ? 0 : 1] = r;
                }
                // Timings of wrong answers are worth nothing: the two oracles must agree, every run.
                const auto lines = diff_results(answers[0], answers[1], oracle_agreement);
                if (!lines.empty()) {
                    std::printf("%s: GL and ray-cast answers differ (run %d), no timings reported:\n", path.c_str(), run);
                    for (const auto& l : lines) std::printf("  %s\n", l.c_str());
                    ++disagreeing_scenes;
                    agree = false;
                }
            }
            if (!agree) continue;
            const Json g = gl_s.to_json(), c = rc_s.to_json();
            for (const auto& [oracle, j] : {std::pair{"gl", g}, std::pair{"raycast", c}})
                std::printf("%-28s %-8s %9.2f %9.2f %9.2f %9.2f %6zu %5zu\n", name.c_str(), oracle,
                            j["load_ms"].get<double>(), j["analysis_ms"].get<double>(), j["environment_ms"].get<double>(),
                            j["queries_ms"].get<double>(), j["environment_passes"].get<std::size_t>(),
                            j["queries"].get<std::size_t>());
            const double ratio = c["analysis_ms"].get<double>() / g["analysis_ms"].get<double>();
            std::printf("%-28s   per direction (gl / raycast ms, ratio):", "");
            for (const auto& [dir, ms] : g["per_direction_ms"].items()) {
                const double r = c["per_direction_ms"].value(dir, 0.0);
                std::printf("  %s %.2f / %.2f (%.2f)", dir.c_str(), ms.get<double>(), r, r / ms.get<double>());
            }
            std::printf("\n%-28s   ray-cast / GL analysis time: %.2f\n", "", ratio);
            report["scenes"].push_back({{"scene", name}, {"file", path}, {"gl", g}, {"raycast", c},
                                        {"raycast_over_gl", ratio}});
        }
        if (!json_out.empty()) std::ofstream(json_out) << report.dump(2) << "\n";
        if (disagreeing_scenes) {
            std::printf("%d scene(s) with answers that differ between the oracles\n", disagreeing_scenes);
            return 1;
        }
        return 0;
    }
} catch (...) {
    return report_current_error("visaccess-bench");
}
