// The report's own drawing and writing: SVG plots (log and whole-number axes, legend,
// points a log axis cannot show), and the Markdown and CSV views of a hand-made report.
#include <set>
#include <string>

#include "report_writers.hpp"
#include "svg_plot.hpp"
#include "check.hpp"  // engine/tests/

using namespace visaccess;
using namespace visaccess::bench;

namespace {

std::size_t occurrences(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t i = text.find(what); i != std::string::npos; i = text.find(what, i + 1)) ++n;
    return n;
}

}  // namespace

TEST_CASE(log_plot_has_decade_ticks_legend_and_skips_non_positive_points) {
    Plot p;
    p.title = "time against resolution";
    p.x_label = "resolution (cm)";
    p.y_label = "time (ms)";
    p.log_x = p.log_y = true;
    p.series = {{"GL", {{0.025, 40}, {0.05, 5}, {0.2, 1.5}}}, {"ray caster", {{0.025, 800}, {0.05, 0}, {0.2, 6}}}};
    const std::string svg = render_svg(p);
    CHECK(svg.rfind("<svg ", 0) == 0);
    CHECK(svg.find("</svg>") != std::string::npos);
    CHECK(svg.find(">GL</text>") != std::string::npos);          // the legend
    CHECK(svg.find(">ray caster</text>") != std::string::npos);
    CHECK(svg.find("time (ms) (log scale)") != std::string::npos);
    for (const char* tick : {">1</text>", ">10</text>", ">100</text>", ">1000</text>"}) CHECK(svg.find(tick) != std::string::npos);
    CHECK_EQ(occurrences(svg, "<circle"), 3u + 1u);  // GL's three points and its legend marker
    CHECK_EQ(occurrences(svg, "<rect x="), 1u + 2u + 1u);  // frame, the ray caster's two positive points, its legend marker
}

TEST_CASE(large_ticks_read_as_thousands) {
    Plot p;
    p.log_x = true;
    p.series = {{"GL", {{136, 6}, {14000, 25}}}};
    const std::string svg = render_svg(p);
    CHECK(svg.find(">10k</text>") != std::string::npos);
    CHECK(svg.find(">100k</text>") != std::string::npos);
    CHECK(svg.find("e+") == std::string::npos);
}

TEST_CASE(counts_get_whole_number_ticks) {
    Plot p;
    p.x_label = "threads";
    p.y_label = "ms";
    p.series = {{"GL", {{1, 10}, {2, 7}}}};
    const std::string svg = render_svg(p);
    CHECK(svg.find(">1.2</text>") == std::string::npos);
    CHECK(svg.find(">2</text>") != std::string::npos);
}

TEST_CASE(ten_series_get_ten_colours) {
    Plot p;
    for (int k = 0; k < 10; ++k) p.series.push_back({std::string(1, static_cast<char>('a' + k)), {{1, 1.0 + k}, {2, 2.0 + k}}});
    const std::string svg = render_svg(p);
    std::set<std::string> colours;
    for (std::size_t i = svg.find("<path "); i != std::string::npos; i = svg.find("<path ", i + 1)) {
        const std::size_t c = svg.find("stroke='", i) + 8;
        colours.insert(svg.substr(c, svg.find('\'', c) - c));
    }
    CHECK_EQ(colours.size(), 10u);
}

TEST_CASE(a_marked_point_gets_a_ring_and_its_label) {
    Plot p;
    p.log_x = p.log_y = true;
    p.series = {{"GL", {{10, 1}, {1000, 2}}},
                {"FCL ccd, INDEP (2 missed at 1000)", {{10, 3}, {1000, 40}}, {{1000, 40, "2 missed"}}}};
    const std::string svg = render_svg(p);
    CHECK_EQ(occurrences(svg, "<g class='mark'>"), 1u);
    CHECK_EQ(occurrences(svg, "r='8' fill='none' stroke='#d62728'"), 1u);  // the ring, in the second series' colour
    CHECK(svg.find(">2 missed</text></g>") != std::string::npos);
    CHECK(svg.find(">FCL ccd, INDEP (2 missed at 1000)</text>") != std::string::npos);  // the legend keeps the note
}

TEST_CASE(marks_a_log_axis_cannot_show_are_left_out_and_labels_do_not_overlap) {
    Plot p;
    p.log_x = p.log_y = true;
    // Two columns missing at the same point, one at y = 0 (no place on a log axis).
    p.series = {{"a", {{10, 5}, {100, 5}}, {{100, 5, "1 missed"}}},
                {"b", {{10, 5}, {100, 5}}, {{100, 5, "3 missed"}}},
                {"c", {{10, 5}, {100, 0}}, {{100, 0, "9 missed"}}}};
    const std::string svg = render_svg(p);
    CHECK_EQ(occurrences(svg, "<g class='mark'>"), 2u);
    CHECK(svg.find(">9 missed<") == std::string::npos);
    // The second label is moved below the first: their baselines differ.
    const auto baseline = [&](const std::string& label) {
        const std::size_t end = svg.find(">" + label + "<");
        const std::size_t y = svg.rfind(" y='", end);
        return std::stod(svg.substr(y + 4));
    };
    CHECK(baseline("3 missed") - baseline("1 missed") >= 12);
}

TEST_CASE(markdown_and_csv_carry_every_row_and_reason) {
    Json r;
    r["machine"] = {{"cpu", "Test CPU"}, {"cores", 2}, {"mesa", "22.3.6"}, {"llvm", "15.0.6"},
                    {"lp_num_threads", "1"}, {"commit", "abc123"}};
    r["renderers"] = {{"GL, OSMesa", "llvmpipe"}};
    r["settings"] = {{"scene", "paper"}, {"resolution_cm", 0.05}, {"grid", {1200, 1200}}, {"warmup", 1}, {"repeat", 3}, {"quick", false}};
    r["columns"] = Json::array({{{"key", "cpu"}, {"title", "no oracle"}}, {{"key", "gl_osmesa"}, {"title", "GL, OSMesa"}}});
    StatsSnapshot counted;
    counted.counters["analysis.queries"] = 13;
    r["rows"] = Json::array(
        {{{"key", "sift"}, {"label", "SIFT feature calculation"}, {"paper_ms", 188}, {"note", "not applicable: outside"},
          {"cells", {{"cpu", text_cell("n/a")}, {"gl_osmesa", text_cell("n/a")}}}},
         {{"key", "analysis"}, {"label", "Accessibility test without quality measuring"}, {"paper_ms", 13},
          {"ratios", "GL/paper 0.42"},
          {"cells", {{"cpu", text_cell("-")}, {"gl_osmesa", timing_cell(summarize({5, 6, 7}), counted)}}}}});
    r["figures"] = Json::array({{{"scene", "paper"}, {"grid", "1200 x 1200"}, {"gl_ms", 6.0}, {"gl_over_13", 6.0 / 13},
                                 {"raycast_over_gl", 8.0}, {"gl_over_floor", 1.5}, {"raycast_over_floor", 1.2},
                                 {"egl_over_gl", 1.0}, {"fcl_continuous_over_gl", 0.5}, {"fcl_discrete_over_gl", 3.0},
                                 {"gl_fast_ms", 2.5}, {"fcl_continuous_over_gl_fast", 1.2}}});
    r["verdicts"] = Json::array({{{"scene", "paper"}, {"queries", 13}, {"agree", 12}, {"subpixel_misses", 1},
                                  {"coarse_steps", 0}, {"other", 0}, {"details", {"-y object: sub-pixel miss of ours"}}}});
    const std::string md = report_markdown(r);
    CHECK(md.find("| SIFT feature calculation | n/a | n/a | 188 |") != std::string::npos);
    CHECK(md.find("| Accessibility test without quality measuring | - | 6.00 / 7.00 | 13.0 | GL/paper 0.42 |") != std::string::npos);
    CHECK(md.find("not applicable: outside") != std::string::npos);
    CHECK(md.find("13 queries") != std::string::npos);
    CHECK(md.find("| paper | 13 | 12 | 1 | 0 | 0 |") != std::string::npos);
    CHECK(md.find("| 1.5x | 1.2x | 2.50 | 1.2x |") != std::string::npos);  // floor ratios, then fast counts beside FCL
    CHECK(md.find("Test CPU, 2 hardware threads") != std::string::npos);
    const std::string csv = report_csv(r);
    CHECK_EQ(occurrences(csv, "\n"), 1u + 4u);  // header and two cells of two rows
    CHECK(csv.find("Accessibility test without quality measuring,\"GL, OSMesa\",6,7,5,7,3,13,") != std::string::npos);
    const std::string head = report_headlines(r);
    CHECK(head.find("GL/OSMesa 6.00 / 7.00") != std::string::npos);
    CHECK(head.find("12 of 13 agree, 1 sub-pixel misses of ours") != std::string::npos);
    CHECK(head.find("; fast counts: GL 2.50 ms, FCL-c/GL 1.2x") != std::string::npos);
}

// A report with only what the goal table's writers read: two scenes, one with a column that misses.
Json goal_report() {
    Json r;
    const std::vector<std::string> where = {"-y object: missed (exact: blocked by obstacles[3])",
                                            "+x gripper s1: missed (exact: blocked by cell)", "-z object: false reject (exact: free)"};
    const Json a = fcl_goal_entry("paper + 1000 boxes in the sweeps", "sweep: boxes in the sweeps", 0.5, 5,
                                  {{"fcl_continuous", "FCL, continuous", 40.0, 2, 4, 0, 0, {}},
                                   {"fcl_discrete", "FCL, discrete", 0.25, 5, 4, 0, 0, {}},
                                   {"fcl_ccd_indep", "FCL ccd, INDEP", 0.1, 5, 4, 2, 1, where}});
    const Json b = fcl_goal_entry("real_mug", "real capture", 2.0, 5, {{"fcl_ccd_libccd", "FCL ccd, libccd", 1.0, 1, 4, 2, 1, where}});
    r["fcl_against_gl_fast"] = {{"scenes", {a, b}}, {"note", "--quick: a subset"}};
    return r;
}

TEST_CASE(the_goal_entry_picks_the_fastest_column_without_misses) {
    const Json r = goal_report();
    const Json& a = r["fcl_against_gl_fast"]["scenes"][0];
    CHECK_EQ(a["fastest_clean_fcl"].get<std::string>(), std::string("fcl_discrete"));  // ccd INDEP is faster, but misses
    CHECK_EQ(a["gl_fast_over_fastest_clean_fcl"].get<double>(), 2.0);
    CHECK_EQ(a["fcl_columns"][2]["over_gl_fast"].get<double>(), 0.2);
    CHECK(!r["fcl_against_gl_fast"]["scenes"][1].contains("fastest_clean_fcl"));  // its one column misses
}

TEST_CASE(the_goal_table_in_markdown_csv_and_headlines) {
    Json r = goal_report();
    r["machine"] = {{"cpu", "Test CPU"}, {"cores", 2}, {"mesa", "22.3.6"}, {"llvm", "15.0.6"}, {"lp_num_threads", "1"},
                    {"commit", "abc123"}};
    r["renderers"] = Json::object();
    r["settings"] = {{"scene", "paper"}, {"resolution_cm", 0.05}, {"grid", {1200, 1200}}, {"warmup", 1}, {"repeat", 3}, {"quick", true}};
    r["columns"] = Json::array();
    r["rows"] = r["figures"] = r["verdicts"] = Json::array();
    const std::string md = report_markdown(r);
    CHECK(md.find("--quick: a subset.") != std::string::npos);  // the table's note: which scenes
    CHECK(md.find("| paper + 1000 boxes in the sweeps | sweep: boxes in the sweeps, 5 runs | 0.50 | FCL, discrete | 0.25 | 2.0x | "
                  "FCL ccd, INDEP: 2 missed, 1 false reject |") != std::string::npos);
    CHECK(md.find("| real_mug | real capture, 5 runs | 2.00 | none without misses |  |  | FCL ccd, libccd: 2 missed, 1 false reject |") !=
          std::string::npos);
    CHECK(md.find("| paper + 1000 boxes in the sweeps | FCL ccd, INDEP | 0.10 | 5 | 0.20x | 4 | 2 | 1 | -y object") != std::string::npos);
    CHECK(md.find("| real_mug | FCL ccd, libccd | 1.00 | 1 | 0.50x |") != std::string::npos);
    CHECK(md.find("**GL fast (0.50 ms) / fastest FCL without misses (FCL, discrete)** | | | 2.0x |") != std::string::npos);
    const std::string csv = report_fcl_csv(r);
    CHECK_EQ(occurrences(csv, "\n"), 1u + 4u);  // the header and four columns
    CHECK(csv.find("real_mug,real capture,2,5,\"FCL ccd, libccd\",1,1,0.5,4,2,1,") != std::string::npos);
    const std::string head = report_headlines(r);
    CHECK(head.find("paper + 1000 boxes in the sweeps: GL fast 0.50 ms / fastest FCL without misses (FCL, discrete, 0.25 ms) "
                    "2.0x; misses: fcl_ccd_indep 2 missed, 1 false reject") != std::string::npos);
    CHECK(head.find("real_mug: GL fast 2.00 ms, every FCL column has misses") != std::string::npos);
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
