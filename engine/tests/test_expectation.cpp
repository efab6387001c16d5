// The `expect:` block's counts (occluded_samples, gripper_occluded_samples,
// occluded_tolerance): met, missed, compared only on the grid and rule they were worked out
// for, never against a coarse count.
#include "check.hpp"
#include "source_dir.hpp"
#include "visaccess/analysis/analysis.hpp"
#include "visaccess/analysis/expectation.hpp"
#include "visaccess/io/scene_loader.hpp"
#include "visaccess/oracle/raycast/raycast_oracle.hpp"

using namespace visaccess;
using visaccess::test::source_dir;

namespace {

// The checks of `x` whose name starts with "occluded_samples", and how many are met.
std::pair<std::size_t, std::size_t> counts_met(const Expectation& x, const AnalysisResult& r) {
    std::size_t n = 0, met = 0;
    for (const ExpectationCheck& c : check_expectations(x, r))
        if (c.what.rfind("occluded_samples", 0) == 0) ++n, met += c.met;
    return {n, met};
}

const World& paper() {
    static const World w = load_scene(source_dir() / "scenes" / "paper_cereal_box.yaml");
    return w;
}

const AnalysisResult& paper_result() {
    static const AnalysisResult r = [] {
        const auto oracle = make_raycast_oracle(2);
        return analyse(paper(), *oracle);
    }();
    return r;
}

}  // namespace

TEST_CASE(the_paper_fixtures_hand_counts_are_met_and_a_sample_off_is_not) {
    Expectation x = *paper().expect;
    REQUIRE(x.occluded.size() == 4u);
    CHECK((counts_met(x, paper_result()) == std::pair<std::size_t, std::size_t>(4, 4)));
    x.occluded[0].samples += 1;  // 84001: one sample off, no tolerance
    CHECK((counts_met(x, paper_result()) == std::pair<std::size_t, std::size_t>(4, 3)));
    x.occluded_tolerance = 1;
    CHECK((counts_met(x, paper_result()) == std::pair<std::size_t, std::size_t>(4, 4)));
    x.occluded[0].samples += 1;  // 84002 against 84000 +- 1
    CHECK((counts_met(x, paper_result()) == std::pair<std::size_t, std::size_t>(4, 3)));
}

TEST_CASE(a_gripper_samples_count_is_its_contact_query) {
    const World w = load_scene(source_dir() / "scenes" / "gripper_blocked_center.yaml");
    const auto oracle = make_raycast_oracle(2);
    const AnalysisResult r = analyse(w, *oracle);
    Expectation x = *w.expect;
    CHECK((counts_met(x, r) == std::pair<std::size_t, std::size_t>(4, 4)));
    for (ExpectedCount& e : x.occluded)
        if (e.sample && *e.sample == 2) e.samples = 199;
    CHECK((counts_met(x, r) == std::pair<std::size_t, std::size_t>(4, 3)));
    // A sample never tried is absent, not met.
    x.occluded.push_back({"-z", 9, 0, {}});
    CHECK((counts_met(x, r) == std::pair<std::size_t, std::size_t>(5, 3)));
}

TEST_CASE(counts_of_another_grid_or_rule_are_not_compared_and_coarse_ones_not_met) {
    Expectation x = *paper().expect;
    x.occluded[0].samples = 1;  // wrong, but not compared below
    AnalysisResult other = paper_result();
    other.settings.resolution = 0.002;
    CHECK((counts_met(x, other) == std::pair<std::size_t, std::size_t>(4, 4)));
    other = paper_result();
    other.settings.conservative = true;
    CHECK((counts_met(x, other) == std::pair<std::size_t, std::size_t>(4, 4)));
    // The same grid, a count of the coarse grid: nothing to compare, so unmet.
    x = *paper().expect;
    AnalysisResult coarse = paper_result();
    coarse.directions[0].object_coarse = true;
    CHECK((counts_met(x, coarse) == std::pair<std::size_t, std::size_t>(4, 3)));
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
