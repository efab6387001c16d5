#include "cli/scene_analysis.hpp"

// The steps the analysis commands share: the overrides applied, the work bound against
// the limits, the oracle made, the analysis run, a query picture's name.

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "visaccess/analysis/work_bound.hpp"
#include "visaccess/core/error.hpp"
#include "visaccess/io/scene_loader.hpp"
#include "visaccess/oracle/gl/gl_oracle.hpp"
#include "visaccess/oracle/raycast/raycast_oracle.hpp"
#include "visaccess/world/query_bodies.hpp"

namespace visaccess {
namespace {

void apply_overrides(const CommandLine& o, World& world) {
    if (o.mode) {
        if (*o.mode == "near") world.settings.mode = Mode::near;
        else if (*o.mode == "far") world.settings.mode = Mode::far;
        else throw UsageError("--mode must be near or far");
    }
    if (o.counts) {
        if (*o.counts == "full") world.settings.counts = Counts::full;
        else if (*o.counts == "fast") world.settings.counts = Counts::fast;
        else throw UsageError("--counts must be full or fast");
    }
    if (o.resolution) {
        char* end = nullptr;
        const double r = std::strtod(o.resolution->c_str(), &end);
        if (*end || !(r > 0) || !std::isfinite(r)) throw UsageError("--resolution must be a number above zero (metres)");
        if (auto defect = grid_defect(world.workspace, r)) throw UsageError("--resolution " + *o.resolution + ": " + *defect);
        world.settings.resolution = r;
    }
    for (const std::string& p : o.priorities) {
        const auto eq = p.rfind('=');  // a name may hold '=', a number not
        const std::string name = p.substr(0, eq == std::string::npos ? 0 : eq);
        const std::string value = eq == std::string::npos ? "" : p.substr(eq + 1);
        char* end = nullptr;
        const double priority = std::strtod(value.c_str(), &end);
        if (eq == std::string::npos || name.empty() || value.empty() || *end || !std::isfinite(priority))
            throw UsageError("--priority " + p + ": expected NAME=P with P a finite number");
        if (!set_priority(world, name, priority))
            throw UsageError("--priority " + p + ": the target '" + world.target_object().id + "' has no access '" + name + "'");
    }
    // The side tolerance's default follows the mode: a scene fine in plain mode may erode a
    // thin body inside out in conservative mode. The loader checked the scene's own value.
    const double side = side_tolerance(world.settings);
    if (o.conservative) world.settings.conservative = true;
    if (side_tolerance(world.settings) != side)
        if (auto defect = side_erosion_defect(world)) throw UsageError(world.source + ": " + *defect);
}

}  // namespace

void load_with_overrides(const CommandLine& o, World& world) {
    world = load_scene(o.scene);
    apply_overrides(o, world);
}

void check_work(const CommandLine& o, const World& world) {
    WorkBound w = query_bound(world);
    const std::uint64_t per_sample = queries_per_sample(world);
    const std::string of = " (" + std::to_string(w.access) + " access instances, " + std::to_string(w.samples) +
                           " contact samples at " + std::to_string(per_sample) + (per_sample == 1 ? " query" : " queries") +
                           " each)";
    if (w.queries > o.limits.max_queries)
        throw UsageError(o.scene + ": the analysis may ask up to " + std::to_string(w.queries) + " occlusion queries" + of +
                         "; the limit is " + std::to_string(o.limits.max_queries) + " (raise it with --max-queries N)");
    w = analysis_work_bound(world);
    if (w.pixels > o.limits.max_pixels)
        throw UsageError(o.scene + ": the analysis may cover up to " + std::to_string(w.pixels) + " pixels" + of +
                         "; the limit is " + std::to_string(o.limits.max_pixels) + " (raise it with --max-pixels N)");
}

std::unique_ptr<Oracle> make_oracle(const CommandLine& o) {
    if (o.oracle == "raycast") return make_raycast_oracle(o.threads);
    return make_gl_oracle(o.backend.value_or(default_gl_backend()));
}

AnalysisResult run_analysis(const CommandLine& o, World& world, std::unique_ptr<Oracle>& oracle,
                            const AnalysisOptions& options) {
    load_with_overrides(o, world);
    check_work(o, world);
    if (!oracle) oracle = make_oracle(o);
    return analyse(world, *oracle, options);
}

std::string sample_suffix(const QueryId& id) {
    std::string suffix = id.sample ? "_s" + std::to_string(*id.sample) : "";
    const auto um = [](double m) { return std::to_string(std::llround(m * 1e6)) + "um"; };
    if (id.stand_off > 0) suffix += "_back" + um(id.stand_off);
    if (id.grown > 0) suffix += "_grown" + um(id.grown);
    if (id.coarse) suffix += "_coarse";
    return suffix;
}

}  // namespace visaccess
