#include "cli/analysis_commands.hpp"

// visaccess compare SCENE: the GL oracle against the ray caster, query by query, with
// pictures of the disagreements; with --exact, both oracles against the exact geometry
// (FCL), which only visaccess-exact links.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli/scene_analysis.hpp"
#include "visaccess/compare/paired_oracle.hpp"
#include "visaccess/compare/result_diff.hpp"
#include "visaccess/compare/tolerance.hpp"
#include "visaccess/core/safe_write.hpp"
#include "visaccess/oracle/raycast/raycast_oracle.hpp"
#include "visaccess/report/png.hpp"
#include "visaccess/report/query_picture.hpp"
#if VISACCESS_WITH_EXACT
#include "visaccess/core/error.hpp"
#include "visaccess/exact/query_judge.hpp"
#include "visaccess/world/query_bodies.hpp"
#else
#include "cli/exact_checker.hpp"
#endif

namespace fs = std::filesystem;

namespace visaccess {
namespace {

#if VISACCESS_WITH_EXACT
// compare --exact: every query of both oracles, in both modes, against the exact geometry.
int cmd_compare_exact(const CommandLine& o, char**) {
    if (o.images) throw UsageError("--images and --exact do not go together");
    World world;
    load_with_overrides(o, world);
    const bool own_mode = world.settings.conservative;
    std::printf("%-8s %-13s %8s %14s %14s\n", "oracle", "mode", "queries", "false accepts", "false rejects");
    std::vector<std::string> findings;
    std::size_t failures = 0;
    for (const bool conservative : {false, true}) {
        World w = world;
        seal_meshes(w);  // a copied world's meshes start unsealed (world.hpp)
        w.settings.conservative = conservative;
        // The mode's own side tolerance (its default follows the mode): the judge erodes the
        // bodies as the oracles of that mode do.
        if (auto defect = side_erosion_defect(w)) throw UsageError(w.source + ": " + (conservative ? "conservative" : "plain") + " mode: " + *defect);
        QueryJudge judge(w, SweepMethod::continuous);
        for (const std::string oracle : {"gl", "raycast"}) {
            CommandLine run = o;
            run.oracle = oracle;
            const std::unique_ptr<Oracle> oracle_of_run = make_oracle(run);
            std::size_t queries = 0, accepts = 0, rejects = 0;
            const std::string mode = conservative ? "conservative" : "plain";
            AnalysisOptions options;
            options.observer = [&](const QueryId& id, const View&, std::uint64_t occluded, const QueryPicture*) {
                const SweepVerdict& exact = judge.verdict(id);
                const ExactAgreement a = judge_query(occluded, exact);
                char line[512];
                const std::string query = id.direction + " " + id.body + (id.sample ? " sample " + std::to_string(*id.sample) : "");
                if (a == ExactAgreement::false_accept) {
                    std::snprintf(line, sizeof line, "FALSE ACCEPT  %s %s q%02zu %s: 0 samples; exact: meets %s %.3g mm in front of a back face",
                                  oracle.c_str(), mode.c_str(), queries, query.c_str(), exact.obstacle.c_str(), 1e3 * exact.distance);
                    findings.push_back(line);
                    ++accepts;
                    failures += conservative == own_mode;
                } else if (a == ExactAgreement::false_reject) {
                    std::snprintf(line, sizeof line, "false reject  %s %s q%02zu %s: %llu samples; exact: free", oracle.c_str(),
                                  mode.c_str(), queries, query.c_str(), static_cast<unsigned long long>(occluded));
                    findings.push_back(line);
                    ++rejects;
                }
                ++queries;
            };
            analyse(w, *oracle_of_run, options);
            std::printf("%-8s %-13s %8zu %14zu %14zu\n", oracle.c_str(), mode.c_str(), queries, accepts, rejects);
        }
    }
    for (const std::string& f : findings) std::printf("%s\n", f.c_str());
    std::printf("%s: %s in its own mode (%s)\n", world.name.c_str(),
                failures ? (std::to_string(failures) + " false accept(s)").c_str() : "no false accept",
                own_mode ? "conservative" : "plain");
    return failures ? 1 : 0;
}

#else
// compare --exact runs in visaccess-exact (exact_checker.hpp).
int cmd_compare_exact(const CommandLine&, char** argv) { run_exact_checker("compare", argv); }
#endif

}  // namespace

int cmd_compare(const CommandLine& o, char** argv) {
    if (o.exact) return cmd_compare_exact(o, argv);
    World world;
    load_with_overrides(o, world);
    check_work(o, world);
    CommandLine gl_options = o;
    gl_options.oracle = "gl";
    const std::unique_ptr<Oracle> gl = make_oracle(gl_options);
    auto raycast = make_raycast_oracle(o.threads);
    PairedOracle paired(*gl, *raycast, oracle_agreement);
    // The scene's name is the user's text: made a safe file name, it cannot climb out.
    const fs::path dir = o.images ? fs::path(*o.images) : fs::path("visaccess-compare") / safe_file_name(world.name);
    std::printf("%-5s %-10s %-8s %6s %10s %10s %8s %9s  %s\n", "query", "direction", "body", "sample", "gl", "raycast",
                "diff", "allowed", "verdict");
    std::size_t queries = 0, disagreements = 0;
    AnalysisOptions options;
    options.cpu_proofs = false;  // fast counts too: every query is asked of both oracles
    options.observer = [&](const QueryId& id, const View& view, std::uint64_t, const QueryPicture*) {
        const QueryPair& q = paired.pair(view, id.query);
        const long long diff = static_cast<long long>(q.secondary) - static_cast<long long>(q.primary);
        std::string verdict = q.agrees() ? "agree" : !q.verdicts_agree ? "VERDICTS DIFFER" : "COUNTS DIFFER";
        if (!q.agrees()) {
            fs::create_directories(dir);
            const fs::path png = dir / query_picture_name(queries, id.direction, id.body, sample_suffix(id) + "_diff");
            write_png(png, render_difference_picture(*q.primary_picture, *q.secondary_picture));
            verdict += " -> " + png.string();
            ++disagreements;
        }
        std::printf("q%02zu   %-10s %-8s %6s %10llu %10llu %+8lld %9llu  %s\n", queries, id.direction.c_str(), id.body.c_str(),
                    id.sample ? std::to_string(*id.sample).c_str() : "-", static_cast<unsigned long long>(q.primary),
                    static_cast<unsigned long long>(q.secondary), diff,
                    static_cast<unsigned long long>(oracle_agreement.allowed(q.primary, q.secondary)), verdict.c_str());
        ++queries;
    };
    const AnalysisResult gl_result = analyse(world, paired, options);
    // Bisections follow GL's answers above; the ray caster's own bisections must end within
    // a step of them (compare/tolerance.hpp), and the verdicts and the choice must be the same.
    if (world.settings.quality || world.settings.clearance) {
        const auto lines = diff_results(gl_result, analyse(world, *raycast), oracle_agreement, one_pixel);
        for (const auto& l : lines) std::printf("bisected  %s\n", l.c_str());
        std::printf("%s: stand-offs, overlaps and clearances of GL and the ray caster's own bisections: %s (tolerance %s)\n",
                    world.name.c_str(), lines.empty() ? "agree" : (std::to_string(lines.size()) + " differ").c_str(), one_pixel.name);
        disagreements += lines.size();
    }
    std::printf("%s: %zu queries, %s (gl: %s; tolerance %s: %llu samples + %.1f %%)\n", world.name.c_str(), queries,
                disagreements ? (std::to_string(disagreements) + " disagree").c_str() : "all agree", gl->renderer().c_str(),
                oracle_agreement.name, static_cast<unsigned long long>(oracle_agreement.absolute), 100 * oracle_agreement.relative);
    return disagreements ? 1 : 0;
}

}  // namespace visaccess
