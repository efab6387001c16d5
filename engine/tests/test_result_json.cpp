// The typed result model's JSON (analysis/result_json.hpp): every golden read and written
// again is the same text, byte for byte; a full result (timings, renderer, capture, octree,
// directions far mode did not reach) too; the analysis fills the whole result itself; and
// a document that is no result is refused, saying where.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "visaccess/analysis/result_json.hpp"
#include "check.hpp"
#include "source_dir.hpp"
#include "visaccess/core/error.hpp"
#include "visaccess/io/scene_loader.hpp"
#include "visaccess/oracle/raycast/raycast_oracle.hpp"

using namespace visaccess;
namespace fs = std::filesystem;

namespace {

using visaccess::test::source_dir;

std::string file_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// As `analyze --json` writes a result.
std::string written(const Json& j) { return j.dump(2) + "\n"; }

Json paper_golden() { return Json::parse(file_text(source_dir() / "golden" / "paper_cereal_box.json")); }

AnalysisResult analysed(const std::string& scene) {
    const World world = load_scene(source_dir() / "scenes" / scene);
    const auto oracle = make_raycast_oracle(1);
    return analyse(world, *oracle);
}

}  // namespace

TEST_CASE(every_golden_reads_and_writes_back_byte_for_byte) {
    std::size_t goldens = 0;
    for (const auto& entry : fs::recursive_directory_iterator(source_dir() / "golden")) {
        if (entry.path().extension() != ".json") continue;
        ++goldens;
        const std::string text = file_text(entry.path());
        const std::string again = written(stripped_result_json(read_result_file(entry.path().string())));
        if (again != text) std::printf("  %s differs when written again\n", entry.path().filename().c_str());
        CHECK(again == text);
    }
    CHECK(goldens >= 2 * 38);  // the fixtures of scenes/ each have one, and one of fast counts
}

TEST_CASE(a_full_result_reads_and_writes_back_byte_for_byte) {
    // Far mode leaves directions out, the capture adds its members and timings, quality its
    // measured stand-offs and overlaps.
    for (const char* scene : {"far_mode.yaml", "captured_shelf.yaml", "quality_fig9.yaml"}) {
        const AnalysisResult r = analysed(scene);
        const std::string text = written(r);
        const AnalysisResult back = Json::parse(text).get<AnalysisResult>();
        CHECK(written(back) == text);
        CHECK_EQ(back.renderer, r.renderer);
        CHECK_EQ(back.timing.load_ms, r.timing.load_ms);
        CHECK_EQ(back.timing.queries, r.timing.queries);
        REQUIRE(back.directions.size() == r.directions.size());
        for (std::size_t i = 0; i < r.directions.size(); ++i)
            CHECK_EQ(back.directions[i].analysis_ms, r.directions[i].analysis_ms);
        CHECK_EQ(back.choice.has_value(), r.choice.has_value());
        if (r.choice && back.choice) CHECK(back.choice->trial == r.choice->trial && back.choice->direction == r.choice->direction);
    }
}

TEST_CASE(a_result_of_fast_counts_reads_and_writes_back_with_its_coarse_and_proved_marks) {
    World world = load_scene(source_dir() / "scenes" / "paper_cereal_box.yaml");
    world.settings.counts = Counts::fast;
    const auto oracle = make_raycast_oracle(1);
    for (const bool proofs : {false, true}) {
        AnalysisOptions options;
        options.cpu_proofs = proofs;
        const AnalysisResult r = analyse(world, *oracle, options);
        const std::string text = written(r);
        CHECK(text.find("\"counts\": \"fast\"") != std::string::npos);
        CHECK_EQ(text.find("\"proved\": true") != std::string::npos, proofs);
        const AnalysisResult back = Json::parse(text).get<AnalysisResult>();
        CHECK(written(back) == text);
        CHECK_EQ(back.settings.counts, Counts::fast);
        REQUIRE(back.directions.size() == 4);
        // -x, +x and +y are blocked on the coarse grid (or proved blocked on the CPU), -y
        // free on the fine one (or proved free: unmarked, the full count).
        for (const std::size_t i : {0u, 1u, 3u}) {
            CHECK_EQ(back.directions[i].object_coarse, !proofs);
            CHECK_EQ(back.directions[i].object_proved, proofs);
        }
        CHECK(!back.directions[2].object_coarse && !back.directions[2].object_proved);
    }
}

TEST_CASE(a_side_tolerance_in_force_is_written_and_read_back) {
    // Plain mode at 0: not written (every result of the paper's test reads as before);
    // conservative mode's default and a given value: written as the value in force.
    World world = load_scene(source_dir() / "scenes" / "paper_cereal_box.yaml");
    const auto oracle = make_raycast_oracle(1);
    CHECK(written(analyse(world, *oracle)).find("side_tolerance") == std::string::npos);
    world.settings.conservative = true;
    const std::string conservative = written(analyse(world, *oracle));
    CHECK(conservative.find("\"side_tolerance\": 0.0005") != std::string::npos);
    world.settings.side_tolerance = 0.002;
    const std::string text = written(analyse(world, *oracle));
    const AnalysisResult back = Json::parse(text).get<AnalysisResult>();
    CHECK(back.settings.side_tolerance && *back.settings.side_tolerance == 0.002);
    CHECK(written(back) == text);
}

TEST_CASE(the_analysis_fills_the_whole_result) {
    const World world = load_scene(source_dir() / "scenes" / "captured_shelf.yaml");
    const auto oracle = make_raycast_oracle(1);
    const AnalysisResult r = analyse(world, *oracle);
    CHECK_EQ(r.oracle, "raycast");
    CHECK_EQ(r.renderer, oracle->renderer());
    CHECK_EQ(r.renderer, "Embree ray caster");
    // The load is the loader's own measure, its range-data parts inside it.
    CHECK(r.timing.load_ms > 0);
    CHECK_EQ(r.timing.load_ms, world.build_timing.load_ms);
    CHECK(r.timing.load_ms >= r.timing.planes_ms + r.timing.objects_ms + r.timing.octree_ms);
    CHECK(r.timing.octree_ms > 0);
    CHECK(r.capture.has_value() && r.octree.has_value());
}

TEST_CASE(a_document_that_is_no_result_is_refused_where_it_is_wrong) {
    struct Bad {
        const char* what;
        void (*spoil)(Json&);
        const char* message;
        bool missing;
    };
    const Bad table[] = {
        {"no result", [](Json& j) { j.erase("result"); }, "it has no 'result'", true},
        {"no trial index", [](Json& j) { j["directions"][2]["gripper"][0].erase("index"); },
         "its 'directions[2].gripper[0]' has no 'index'", true},
        {"a priority as text", [](Json& j) { j["directions"][1]["priority"] = "high"; },
         "its 'directions[1].priority' is a string, expected a number", false},
        {"a negative count", [](Json& j) { j["directions"][0]["object"]["occluded_samples"] = -1; },
         "its 'directions[0].object.occluded_samples' is a number, expected a whole number of at least 0", false},
        {"a fractional count", [](Json& j) { j["directions"][2]["gripper"][3]["occluded_samples"] = 2.5; },
         "its 'directions[2].gripper[3].occluded_samples' is a number, expected a whole number of at least 0", false},
        {"an unknown member", [](Json& j) { j["settings"]["colour"] = "red"; },
         "its 'settings.colour' is not a member of a visaccess/result-1 result", false},
        {"another format", [](Json& j) { j["format"] = "visaccess/result-2"; },
         "its 'format' is \"visaccess/result-2\", expected \"visaccess/result-1\"", false},
        {"a side tolerance of 0 written", [](Json& j) { j["settings"]["side_tolerance"] = 0; },
         "its 'settings.side_tolerance' is not above 0 (it is written only where it erodes)", false},
        {"an unknown mode", [](Json& j) { j["settings"]["mode"] = "sideways"; },
         "its 'settings.mode' is \"sideways\", expected one of near, far", false},
        {"a point of two coordinates", [](Json& j) { j["directions"][2]["gripper"][1]["point"] = {0, 1}; },
         "its 'directions[2].gripper[1].point' is an array, expected [x, y, z]", false},
        {"a chosen sample never tried", [](Json& j) { j["result"]["sample_index"] = 99; },
         "its 'result.sample_index' names no sample tried along \"-y\"", false},
        {"a chosen direction that is not there", [](Json& j) { j["result"]["direction"] = "+z"; },
         "its 'result.direction' names no direction of 'directions'", false},
        {"a contact point not the sample's", [](Json& j) { j["result"]["contact_point"] = {0, 0, 0.31}; },
         "its 'result.contact_point' is not that of sample 4 along \"-y\" ([0.0,0.0,0.3])", false},
        {"a grid on a direction not evaluated",
         [](Json& j) {
             j["directions"][3]["evaluated"] = false;
             j["directions"][3].erase("object");
         },
         "its 'directions[3].grid' is there, but the direction was not evaluated", false},
        {"timings of a capture without one", [](Json& j) { j["timing_ms"] = Json::parse(R"({"load": 1, "octree": 0,
             "analysis": 2, "environment": 1, "queries": 1, "environment_passes": 5, "query_count": 13, "planes": 0,
             "per_direction": {"-x": 0.1, "+x": 0.1, "-y": 1, "+y": 0.1}})"); },
         "its 'timing_ms.planes' is there, but the result has no 'capture'", false},
        {"a document that is a list", [](Json& j) { j = Json::array({1, 2}); }, "it is an array, expected an object", false},
        {"an unknown counts setting", [](Json& j) { j["settings"]["counts"] = "half"; },
         "its 'settings.counts' is \"half\", expected one of full, fast", false},
        {"a coarse mark of false", [](Json& j) { j["directions"][0]["object"]["coarse"] = false; },
         "its 'directions[0].object.coarse' is false; a count of the fine grid has no 'coarse'", false},
        {"a coarse count in a result of full counts", [](Json& j) { j["directions"][2]["gripper"][0]["coarse"] = true; },
         "its 'directions' hold a count of the coarse grid, but settings.counts is not \"fast\"", false},
        {"a proved mark of false", [](Json& j) { j["directions"][0]["object"]["proved"] = false; },
         "its 'directions[0].object.proved' is false; a count the oracle gave has no 'proved'", false},
        {"a proved count of 0", [](Json& j) { j["directions"][2]["object"]["proved"] = true; },
         "its 'directions[2].object.proved' marks a count of 0; a proved count is of occluded samples", false},
        {"a proved count beside a coarse mark",
         [](Json& j) {
             j["directions"][0]["object"]["coarse"] = true;
             j["directions"][0]["object"]["proved"] = true;
         },
         "its 'directions[0].object.proved' is there beside 'coarse'; a count is one or the other", false},
        {"a proved count in a result of full counts", [](Json& j) { j["directions"][0]["object"]["proved"] = true; },
         "its 'directions' hold a count proved on the CPU, but settings.counts is not \"fast\"", false},
    };
    for (const Bad& bad : table) {
        Json j = paper_golden();
        bad.spoil(j);
        try {
            j.get<AnalysisResult>();
            std::printf("  %s: read\n", bad.what);
            CHECK(false);  // refused
        } catch (const ResultFormatError& e) {
            if (std::string(e.what()) != bad.message) std::printf("  %s: %s\n", bad.what, e.what());
            CHECK_EQ(std::string(e.what()), bad.message);
            CHECK_EQ(e.missing(), bad.missing);
        }
    }
}

TEST_CASE(a_bad_result_file_is_bad_input_naming_the_file) {
    const fs::path dir = fs::temp_directory_path() / ("visaccess_test_result_json_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    // The refusal's message after the file's name, which must come first.
    const auto refusal = [&](const std::string& name, const std::string& text) {
        const fs::path p = dir / name;
        std::ofstream(p, std::ios::binary) << text;
        try {
            read_result_file(p.string());
        } catch (const UsageError& e) {
            // Appended, not "'" + ...: GCC 12 warns falsely (-Wrestrict) on that.
            const std::string named = std::string(1, '\'').append(p.string()).append("' ");
            const std::string what = e.what();
            return what.rfind(named, 0) == 0 ? what.substr(named.size()) : "(the file not named first) " + what;
        }
        return std::string("(read)");
    };
    Json j = paper_golden();
    j.erase("result");
    CHECK_EQ(refusal("incomplete.json", j.dump()), "is not a complete visaccess/result-1 result: it has no 'result'");
    j = paper_golden();
    j["directions"][0]["name"] = 7;
    CHECK_EQ(refusal("wrong.json", j.dump()),
             "is not a visaccess/result-1 result: its 'directions[0].name' is a number, expected a string");
    CHECK_EQ(refusal("deep.json", std::string(100000, '[') + std::string(100000, ']')),
             "nests deeper than 64 levels; a visaccess/result-1 document is 5 deep");
    // A megabyte key makes a short message.
    j = paper_golden();
    j[std::string(1 << 20, 'k')] = 1;
    CHECK(refusal("long_key.json", j.dump()).size() < 600);
    fs::remove_all(dir);
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
