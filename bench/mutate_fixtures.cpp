// visaccess-mutate: a mutation check of the bundled fixtures (issue 27). Each fixture's world
// is copied with one element moved: an obstacle, a plane, an object (the target too) shifted
// by one pixel and by five along each world axis, either way, and turned by one degree about
// each axis through its centre. Each copy is analysed (GL, full counts) and judged as ctest
// judges the fixture: its `expect:` block (visaccess check) and its golden, exactly on the
// renderer that blessed it (golden/renderer.txt) and within the golden tolerance elsewhere.
// A mutation that changes no count or bisected value is fine; one that does and that nothing
// catches is a hole. Point-cloud cells are not moved (their planes are).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "bench_options.hpp"
#include "visaccess/analysis/analysis.hpp"
#include "visaccess/analysis/expectation.hpp"
#include "visaccess/analysis/result_json.hpp"
#include "visaccess/compare/result_diff.hpp"
#include "visaccess/core/error.hpp"
#include "visaccess/core/pose.hpp"
#include "visaccess/io/scene_loader.hpp"
#include "visaccess/oracle/gl/gl_oracle.hpp"

using namespace visaccess;
namespace fs = std::filesystem;

namespace {

const char* description = R"(Moves one element of each fixture at a time (obstacles, planes, objects: +-1 and +-5 pixels
along x, y and z, and 1 degree about each axis) and reports which count-changing mutations
neither the fixture's expect block nor its golden catches. Writes mutations.txt into --out.
Exit 1 when a count-changing 5-pixel mutation is caught by nothing.
)";

// The fixture's world with one rigid motion applied to one element.
struct Element {
    std::string name;
    std::function<void(World&, const Pose&)> move;
    Vec3 centre;
};

void move_object(Object& o, const Pose& t) {
    o.pose = t * o.pose;
    o.world = o.local.transformed(o.pose);
    o.centre = t * o.centre;
    for (AccessInstance& a : o.access) {
        a.direction = t.linear() * a.direction;
        for (ContactSample& s : a.samples) {
            s.point = t * s.point;
            s.closing = t.linear() * s.closing;
        }
    }
}

std::vector<Element> elements_of(const World& w) {
    std::vector<Element> out;
    for (std::size_t i = 0; i < w.obstacles.size(); ++i)
        out.push_back({"obstacles[" + std::to_string(i) + "]",
                       [i](World& m, const Pose& t) { m.obstacles[i] = m.obstacles[i].transformed(t); },
                       w.obstacles[i].bounds().centre()});
    for (std::size_t i = 0; i < w.planes.size(); ++i)
        out.push_back({"planes[" + std::to_string(i) + "]", [i](World& m, const Pose& t) { m.planes[i] = m.planes[i].transformed(t); },
                       w.planes[i].bounds().centre()});
    for (std::size_t i = 0; i < w.objects.size(); ++i)
        out.push_back({(i == w.target ? "target " : "object ") + w.objects[i].id,
                       [i](World& m, const Pose& t) { move_object(m.objects[i], t); }, w.objects[i].centre});
    return out;
}

struct Mutation {
    std::string name;
    Pose motion;  // about the world origin; turned about the element's centre by the caller
    int pixels;   // 1 or 5 for a shift, 0 for a turn
};

std::vector<Mutation> mutations_of(double resolution, const Vec3& centre) {
    std::vector<Mutation> out;
    const char* axes = "xyz";
    for (const int px : {1, 5})
        for (int a = 0; a < 3; ++a)
            for (const int sign : {1, -1}) {
                Pose t = Pose::Identity();
                t.translation()[a] = sign * px * resolution;
                out.push_back({std::string(sign > 0 ? "+" : "-") + std::to_string(px) + "px " + axes[a], t, px});
            }
    for (int a = 0; a < 3; ++a) {
        const Pose turn = Pose(Eigen::Translation3d(centre)) * Pose(Eigen::AngleAxisd(M_PI / 180, Vec3::Unit(a))) *
                          Pose(Eigen::Translation3d(-centre));
        out.push_back({std::string("1deg about ") + axes[a], turn, 0});
    }
    return out;
}

bool all_met(const World& w, const AnalysisResult& r) {
    if (!w.expect) return true;
    for (const ExpectationCheck& c : check_expectations(*w.expect, r))
        if (!c.met) return false;
    return true;
}

std::string read_line(const fs::path& p) {
    std::ifstream in(p);
    std::string line;
    std::getline(in, line);
    return line;
}

int run(int argc, char** argv) {
    std::vector<std::string> names;
    fs::path out = fs::path(VISACCESS_BINARY_DIR) / "mutate";
    CLI::App app(description, bench::program_name(argc, argv));
    app.add_option("FIXTURE", names, "fixture names (scenes/NAME.yaml); default: every fixture");
    app.add_option("--out", out, "where mutations.txt goes (default build/release/mutate)")->type_name("DIR");
    if (!bench::parse_command_line(app, argc, argv)) return 0;
    const fs::path scenes = fs::path(VISACCESS_SOURCE_DIR) / "scenes", golden = fs::path(VISACCESS_SOURCE_DIR) / "golden";
    if (names.empty())
        for (const auto& e : fs::directory_iterator(scenes))
            if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
    std::sort(names.begin(), names.end());
    auto gl = make_gl_oracle(default_gl_backend());
    const bool blessing_renderer = gl->renderer() == read_line(golden / "renderer.txt");
    std::string report = "mutation check of " + std::to_string(names.size()) + " fixture(s) on " + gl->renderer() +
                         (blessing_renderer ? " (the goldens' renderer: golden diffs exact)\n" : " (not the goldens' renderer)\n");
    report += "hole: a count or bisected value moved, and neither expect nor the golden failed\n\n";
    std::size_t total = 0, changed = 0, by_expect = 0, holes = 0, holes_five = 0, tolerated = 0;
    for (const std::string& name : names) {
        const World world = load_scene(scenes / (name + ".yaml"));
        const AnalysisResult base = analyse(world, *gl);
        const AnalysisResult blessed = read_result_file((golden / (name + ".json")).string());
        std::size_t fixture_changed = 0, fixture_holes = 0;
        for (const Element& e : elements_of(world))
            for (const Mutation& m : mutations_of(world.settings.resolution, e.centre)) {
                World w = world;
                e.move(w, m.motion);
                seal_meshes(w);  // a copied world's meshes start unsealed
                AnalysisResult r;
                try {
                    r = analyse(w, *gl);
                } catch (const std::exception& x) {
                    report += name + ": " + e.name + " " + m.name + ": not analysed (" + x.what() + ")\n";
                    continue;
                }
                ++total;
                if (diff_results(base, r, exact_counts, exact_bisection).empty()) continue;
                ++changed, ++fixture_changed;
                const bool expect_fails = !all_met(w, r);
                const bool golden_fails = !diff_results(blessed, r, blessing_renderer ? exact_counts : golden_counts,
                                                        blessing_renderer ? exact_bisection : one_pixel)
                                               .empty();
                // What another renderer's run would catch: the golden within its tolerance.
                const bool tolerance_fails = !diff_results(blessed, r, golden_counts, one_pixel).empty();
                by_expect += expect_fails;
                tolerated += !expect_fails && !tolerance_fails;
                if (!expect_fails && !golden_fails) {
                    ++holes, ++fixture_holes;
                    holes_five += m.pixels == 5;
                    report += "HOLE  " + name + ": " + e.name + " " + m.name + "\n";
                } else if (!expect_fails && !tolerance_fails) {
                    report += "exact only  " + name + ": " + e.name + " " + m.name +
                              " (the golden's tolerance would pass it: pin the count in expect)\n";
                }
            }
        std::printf("%-36s %3zu count-changing mutations, %zu holes\n", name.c_str(), fixture_changed, fixture_holes);
    }
    char line[400];
    std::snprintf(line, sizeof line,
                  "\n%zu mutations analysed, %zu changed a count or a bisected value: %zu caught by expect, %zu holes (%zu "
                  "of five pixels); %zu caught only by the golden's exact counts (another renderer would pass them)\n",
                  total, changed, by_expect, holes, holes_five, tolerated);
    report += line;
    std::printf("%s", line);
    fs::create_directories(out);
    std::ofstream(out / "mutations.txt") << report;
    std::printf("wrote %s\n", (out / "mutations.txt").c_str());
    return holes_five ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (...) {
        return report_current_error("visaccess-mutate");
    }
}
