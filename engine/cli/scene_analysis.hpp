#pragma once
// What the commands that analyse a scene (analyze, check, compare, render) share: the
// scene loaded with the command line's overrides, its work checked against the limits
// before any rendering, the oracle asked for, and the analysis run on them.
#include <memory>
#include <string>

#include "cli/command_line.hpp"
#include "visaccess/analysis/analysis.hpp"
#include "visaccess/oracle/oracle.hpp"
#include "visaccess/world/world.hpp"

namespace visaccess {

// The scene o.scene, with --mode, --counts, --resolution, --priority and --conservative
// over its own settings.
void load_with_overrides(const CommandLine& o, World& world);

// Refused before any rendering (and before a GL context is made): a scene that asks for
// more work than the limits allow, with the count, the limit and the option that raises it.
void check_work(const CommandLine& o, const World& world);

// The oracle --oracle names: GL on --backend (or the default context), or the ray caster.
std::unique_ptr<Oracle> make_oracle(const CommandLine& o);

// Loads the scene, checks its work, analyses it. `oracle` is made on first use and kept: a
// batch of scenes shares one oracle (one GL context).
AnalysisResult run_analysis(const CommandLine& o, World& world, std::unique_ptr<Oracle>& oracle,
                            const AnalysisOptions& options = {});

// A picture's name says the query: the sample, and a stand-off or growth step in micrometres.
std::string sample_suffix(const QueryId& id);

}  // namespace visaccess
