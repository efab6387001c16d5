// Tolerances, result diffs (what a broken golden prints) and the lockstep oracle pair.
#include "visaccess/analysis/result_json.hpp"
#include "check.hpp"
#include "visaccess/compare/paired_oracle.hpp"
#include "visaccess/compare/result_diff.hpp"

using namespace visaccess;

namespace {

// Two directions: -x blocked at the object, -y free at its one sample (read through the
// typed reader, as diff reads a file).
AnalysisResult result() {
    return Json::parse(R"({
      "format": "visaccess/result-1", "scene": "s", "target": "t",
      "settings": {"resolution": 0.001, "contact_tolerance": 0.0005, "locality_radius": null, "mode": "near",
                   "contact_order": "center", "quality": false, "min_overlap": 0.0, "priorities": {},
                   "clearance": false, "min_clearance": 0.0, "conservative": false},
      "gripper": {"id": "g", "finger_length": 0.05},
      "directions": [
        {"name": "-x", "priority": 2, "direction": [-1, 0, 0], "evaluated": true, "grid": [10, 10],
         "object": {"occluded_samples": 1000, "retrievable": false}, "gripper": [], "accessible": false},
        {"name": "-y", "priority": 1, "direction": [0, 0, -1], "evaluated": true, "grid": [10, 10],
         "object": {"occluded_samples": 0, "retrievable": true},
         "gripper": [{"index": 1, "point": [0, 0, 0.3], "occluded_samples": 0, "accessible": true,
                      "stand_off": null, "overlap": null, "clearance": null}],
         "accessible": true}],
      "result": {"accessible": true, "direction": "-y", "sample_index": 1, "contact_point": [0, 0, 0.3],
                 "stand_off": null, "overlap": null, "clearance": null}
    })").get<AnalysisResult>();
}

bool mentions(const std::vector<std::string>& lines, const std::string& fragment) {
    for (const auto& l : lines)
        if (l.find(fragment) != std::string::npos) return true;
    return false;
}

// Answers every query with a fixed count.
class FixedOracle final : public Oracle {
public:
    explicit FixedOracle(std::uint64_t n) : n_(n) {}
    std::string name() const override { return "fixed"; }
    void prepare(const View&, const Environment&, double) override {}
    void add_to_environment(const TriangleMesh&) override {}
    std::uint64_t occluded_samples(const TriangleMesh&, const Pose&, QueryPicture* picture) override {
        ++calls;
        if (picture) {
            picture->rect = {0, 0, 1, 1};
            picture->env_depth = {1.0f};
            picture->body_depth = {2.0f};
            picture->occluded = {static_cast<std::uint32_t>(n_)};
        }
        return n_;
    }
    int calls = 0;

private:
    std::uint64_t n_;
};

}  // namespace

TEST_CASE(tolerance_is_absolute_plus_relative) {
    CHECK(oracle_agreement.accepts(1000, 1009));   // 4 + 5
    CHECK(!oracle_agreement.accepts(1000, 1011));  // 4 + 5 (of 1011)
    CHECK(oracle_agreement.accepts(0, 4));         // counts: the verdict is compared elsewhere
    CHECK(exact_counts.accepts(7, 7));
    CHECK(!exact_counts.accepts(7, 8));
}

TEST_CASE(identical_results_have_no_diff) { CHECK(diff_results(result(), result(), exact_counts).empty()); }

TEST_CASE(broken_golden_reports_each_difference_readably) {
    AnalysisResult golden = result();
    golden.directions[0].object_occluded_samples = 900;  // count beyond tolerance
    golden.directions[1].gripper[0].accessible = false;  // a verdict
    // The chosen access is one of the samples tried: another sample index moves both.
    golden.directions[1].gripper[0].index = 2;
    const auto lines = diff_results(golden, result(), golden_counts);
    for (const auto& l : lines) std::printf("  %s\n", l.c_str());
    CHECK_EQ(lines.size(), 4u);
    CHECK(mentions(lines, "directions[\"-x\"].object.occluded_samples: expected 900, got 1000 (differs by 100"));
    CHECK(mentions(lines, "directions[\"-y\"].gripper[0].accessible: expected false, got true"));
    CHECK(mentions(lines, "directions[\"-y\"].gripper[0].index: expected 2, got 1"));
    CHECK(mentions(lines, "result.sample_index: expected 2, got 1"));
}

TEST_CASE(bisected_values_agree_within_one_pixel) {
    AnalysisResult a = result();
    GripperTrial& ta = a.directions[1].gripper[0];
    ta.stand_off = 0.0200;
    ta.overlap = 0.6;
    ta.clearance = 0.010;
    AnalysisResult b = a;
    GripperTrial& tb = b.directions[1].gripper[0];
    tb.stand_off = 0.0209;     // 0.9 pixel (1 mm)
    tb.overlap = 0.6 - 0.018;  // 0.9 mm over 5 cm
    tb.clearance = 0.0109;
    CHECK(diff_results(a, b, golden_counts).empty());
    // Each of the trial's three, and the same three of the chosen access.
    CHECK_EQ(diff_results(a, b, exact_counts, exact_bisection).size(), 6u);
    tb.overlap = 0.6 - 0.022;  // 1.1 mm over 5 cm
    tb.clearance.reset();      // measured against not
    const auto lines = diff_results(a, b, golden_counts);
    for (const auto& l : lines) std::printf("  %s\n", l.c_str());
    CHECK_EQ(lines.size(), 4u);
    CHECK(mentions(lines, "directions[\"-y\"].gripper[0].overlap: expected 0.6, got 0.578 (differs by"));
    CHECK(mentions(lines, "result.overlap: expected 0.6, got 0.578 (differs by"));
    CHECK(mentions(lines, "one-pixel tolerance allows 0.02"));
    CHECK(mentions(lines, "directions[\"-y\"].gripper[0].clearance: expected 0.01, got null"));
}

TEST_CASE(counts_within_tolerance_pass_but_a_flipped_verdict_never_does) {
    AnalysisResult near = result();
    near.directions[0].object_occluded_samples = 1003;
    CHECK(diff_results(result(), near, golden_counts).empty());
    CHECK_EQ(diff_results(result(), near, exact_counts).size(), 1u);
    AnalysisResult flipped = result();
    flipped.directions[1].object_occluded_samples = 2;  // within 4 samples, but non-zero
    const auto lines = diff_results(result(), flipped, golden_counts);
    CHECK(mentions(lines, "the verdict differs"));
}

TEST_CASE(different_samples_tried_is_a_difference) {
    AnalysisResult more = result();
    more.directions[1].gripper.push_back(more.directions[1].gripper[0]);
    CHECK(mentions(diff_results(result(), more, golden_counts), "samples tried"));
}

TEST_CASE(another_choice_names_its_direction_and_sample) {
    AnalysisResult none = result();
    none.choice.reset();
    const auto lines = diff_results(result(), none, golden_counts);
    for (const auto& l : lines) std::printf("  %s\n", l.c_str());
    CHECK_EQ(lines.size(), 4u);
    CHECK(mentions(lines, "result.accessible: expected true, got false"));
    CHECK(mentions(lines, "result.direction: expected \"-y\", got null"));
    CHECK(mentions(lines, "result.sample_index: expected 1, got null"));
    CHECK(mentions(lines, "result.contact_point: expected [0.0,0.0,0.3], got null"));
}

TEST_CASE(paired_oracle_follows_the_primary_and_pictures_disagreements) {
    FixedOracle gl(5), rc(5), zero(0);
    const TriangleMesh box = make_box({1, 1, 1});
    PairedOracle same(gl, rc, oracle_agreement);
    const BodyQuery query{&box, Pose::Identity()};
    CHECK_EQ(same.occluded_samples(box, Pose::Identity(), nullptr), 5u);
    CHECK(same.pair(query).agrees());
    CHECK(!same.pair(query).primary_picture);

    PairedOracle differ(gl, zero, oracle_agreement);
    CHECK_EQ(differ.occluded_samples(box, Pose::Identity(), nullptr), 5u);  // the primary's answer
    CHECK(!differ.pair(query).verdicts_agree);
    REQUIRE(differ.pair(query).primary_picture && differ.pair(query).secondary_picture);  // asked again, with pictures
    CHECK_EQ(differ.pair(query).primary_picture->occluded[0], 5u);
    CHECK_EQ(zero.calls, 2);
}

TEST_CASE(paired_oracle_keeps_every_pair_of_a_batch_on_its_view) {
    FixedOracle gl(5), zero(0);
    const TriangleMesh box = make_box({1, 1, 1});
    const BodyQuery here{&box, Pose::Identity()};
    const BodyQuery there{&box, Pose(Eigen::Translation3d(0.5, 0, 0))};
    PairedOracle differ(gl, zero, oracle_agreement);
    const std::vector<BodyQuery> batch{here, there};
    const std::vector<std::uint64_t> counts = differ.batch_occluded_samples(batch);
    CHECK_EQ(counts.size(), 2u);
    CHECK_EQ(counts[1], 5u);
    // Looked up in any order after the batch, as the analysis uses queries asked ahead.
    CHECK(!differ.pair(there).verdicts_agree);
    CHECK(differ.pair(here).primary_picture.has_value());
    CHECK_EQ(zero.calls, 4);  // two in the batch, two again with pictures
    // Asked again on another view: each view keeps its own pairs until another run starts.
    const View first({0, 0, 1}, make_box({1, 1, 1}).bounds(), 0.1, 0.1), second({1, 0, 0}, make_box({1, 1, 1}).bounds(), 0.1, 0.1);
    differ.prepare(first, Environment{}, 0.001);
    CHECK_THROWS(OracleFailure, differ.pair(here));  // not asked on it yet
    differ.batch_occluded_samples(batch);
    differ.prepare(second, Environment{}, 0.001);
    CHECK_THROWS(OracleFailure, differ.pair(second, here));
    CHECK(!differ.pair(first, here).verdicts_agree);  // asked on the first view, before the second was prepared
    differ.reserve(first);  // another run
    CHECK_THROWS(OracleFailure, differ.pair(first, here));
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
