// Fast counts (analysis.counts: fast): the coarse grids' geometry, and whole analyses of the
// paper fixture with full and fast counts giving the same verdicts on both oracles, plain and
// conservative, each coarse count where the coarse grid may decide and only there.
#include <memory>
#include <string>

#include "both_oracles.hpp"
#include "check.hpp"
#include <algorithm>
#include <set>

#include "visaccess/analysis/analysis.hpp"
#include "visaccess/analysis/coarse_cells.hpp"
#include "visaccess/world/octree.hpp"
#include "visaccess/compare/result_diff.hpp"
#include "visaccess/core/timers.hpp"
#include "visaccess/io/scene_loader.hpp"
#include "visaccess/oracle/gl/gl_oracle.hpp"
#include "visaccess/oracle/raycast/raycast_oracle.hpp"

using namespace visaccess;

namespace {

AlignedBox box(const Vec3& lo, const Vec3& hi) {
    AlignedBox b;
    b.min = lo;
    b.max = hi;
    return b;
}

// 1 mm pixels over a workspace `cells` mm wide (and 90 mm high), looking down -z.
View view_mm(int cells) { return View(-Vec3::UnitZ(), box(Vec3::Zero(), Vec3(0.001 * cells, 0.09, 0.05)), 0.001, 0.01); }

std::unique_ptr<Oracle> osmesa_or_skip() {
    try {
        return make_gl_oracle(GlBackend::osmesa);
    } catch (const ContextUnavailable& e) {
        SKIP(std::string("no osmesa context: ") + e.what());
    }
}

World paper_fixture(bool conservative, Counts counts) {
    World w = load_scene(std::string(VISACCESS_SCENES) + "/paper_cereal_box.yaml");
    w.settings.conservative = conservative;
    w.settings.counts = counts;
    return w;
}

// The analysis without the CPU proofs (oracle/query_proof.hpp): every query reaches the
// oracle, so the coarse grid decides what the proofs would have.
AnalysisOptions without_proofs() {
    AnalysisOptions o;
    o.cpu_proofs = false;
    return o;
}

// Full and fast counts of the paper fixture on `oracle`: the same verdicts, and each count
// marked coarse exactly where the coarse grid decides (plain: a block, proven by an
// occluded coarse sample, which is one of the fine grid's, so at most the full count;
// conservative: freedom, a zero). With the CPU proofs (plain counting), the blocked objects
// are proved on the CPU instead, at most their full counts too, and no count is coarse.
void full_and_fast_agree(Oracle& oracle, bool conservative, bool proofs) {
    const AnalysisResult full = analyse(paper_fixture(conservative, Counts::full), oracle);
    const AnalysisResult fast =
        analyse(paper_fixture(conservative, Counts::fast), oracle, proofs ? AnalysisOptions{} : without_proofs());
    for (const std::string& line : diff_results(full, fast, verdicts_only)) std::printf("  %s\n", line.c_str());
    CHECK(diff_results(full, fast, verdicts_only).empty());
    CHECK_EQ(fast.settings.counts, Counts::fast);
    std::size_t coarse = 0, proved = 0;
    const bool proving = proofs && !conservative;
    for (std::size_t i = 0; i < fast.directions.size(); ++i) {
        const DirectionResult& f = fast.directions[i];
        const DirectionResult& e = full.directions[i];
        CHECK_EQ(f.object_coarse, !proving && coarse_count_decides(f.object_occluded_samples, conservative));
        CHECK_EQ(f.object_proved, proving && f.object_occluded_samples > 0);
        if (f.object_proved) {
            ++proved;
            CHECK(f.object_occluded_samples <= e.object_occluded_samples);
        } else if (f.object_coarse) {
            ++coarse;
            CHECK(conservative ? f.object_occluded_samples == 0 : f.object_occluded_samples <= e.object_occluded_samples);
        } else {
            CHECK_EQ(f.object_occluded_samples, e.object_occluded_samples);
        }
        for (std::size_t k = 0; k < f.gripper.size(); ++k) {
            coarse += f.gripper[k].coarse;
            // Plain counting never asks contacts on the coarse grid (a block found there ends the direction).
            if (!conservative) CHECK(!f.gripper[k].coarse);
            if (!f.gripper[k].coarse) CHECK_EQ(f.gripper[k].occluded_samples, e.gripper[k].occluded_samples);
        }
    }
    // The fixture's three blocked directions (plain: on the coarse grid, or proved on the
    // CPU), or its free one's object and 9 contacts (conservative), are decided there.
    CHECK_EQ(coarse, conservative ? 10u : proving ? 0u : 3u);
    CHECK_EQ(proved, proving ? 3u : 0u);
    // The blocks are found on a ninth of the pixels: fewer samples counted.
    if (!conservative)
        for (std::size_t i = 0; i < fast.directions.size(); ++i)
            if (fast.directions[i].object_coarse)
                CHECK(9 * fast.directions[i].object_occluded_samples < 10 * full.directions[i].object_occluded_samples);
}

}  // namespace

TEST_CASE(coarse_centres_are_fine_centres) {
    for (const int cells : {60, 61, 62, 63}) {
        const View fine = view_mm(cells);
        const View coarse = fine.coarsened_centres(3);
        CHECK_EQ(fine.width(), cells);
        // Only coarse pixels whose centre is a fine pixel's: 3 I + 1 <= width - 1.
        CHECK_EQ(coarse.width(), (cells - 2) / 3 + 1);
        CHECK_EQ(coarse.height(), (fine.height() - 2) / 3 + 1);
        CHECK_NEAR(coarse.resolution(), 0.003, 1e-15);
        CHECK_NEAR(coarse.depth_range(), fine.depth_range(), 0.0);
        for (int j = 0; j < coarse.height(); ++j)
            for (int i = 0; i < coarse.width(); ++i) {
                CHECK(3 * i + 1 < fine.width() && 3 * j + 1 < fine.height());
                CHECK((coarse.pixel_ray_origin(i, j) - fine.pixel_ray_origin(3 * i + 1, 3 * j + 1)).norm() < 1e-12);
            }
        CHECK(coarse.region().area() == coarse.full().area());
    }
    CHECK_THROWS(std::invalid_argument, view_mm(60).coarsened_centres(2));
}

TEST_CASE(coarse_squares_cover_the_fine_grid) {
    for (const int cells : {60, 61, 62}) {
        const View fine = view_mm(cells);
        const View coarse = fine.coarsened_squares(3);
        CHECK_EQ(coarse.width(), (cells + 2) / 3);
        CHECK(3 * coarse.width() >= fine.width() && 3 * (coarse.width() - 1) < fine.width());
        // Coarse square I spans fine pixels 3 I .. 3 I + 2: its centre is fine pixel 3 I + 1's.
        CHECK((coarse.pixel_ray_origin(0, 0) - fine.pixel_ray_origin(1, 1)).norm() < 1e-12);
        const Eigen::Vector3d g = coarse.to_grid(fine.pixel_ray_origin(fine.width() - 1, 0));
        CHECK(g.x() < coarse.width());
    }
}

TEST_CASE(a_coarse_count_decides_one_verdict_only) {
    CHECK(coarse_count_decides(1, false));   // plain: an occluded coarse sample is a fine one
    CHECK(!coarse_count_decides(0, false));  // ... but none may miss what lies between them
    CHECK(coarse_count_decides(0, true));    // conservative: a coarse square covers its fine ones
    CHECK(!coarse_count_decides(5, true));
}

// Plain counting asks only the object query on the coarse grid: its region and depth limit
// are the target's. Conservative counting asks the contacts there too: the fine view's.
TEST_CASE(the_coarse_view_holds_every_body_asked_there) {
    for (const bool conservative : {false, true}) {
        const World w = paper_fixture(conservative, Counts::fast);
        const Object& target = w.target_object();
        for (const AccessInstance& a : target.access) {
            const View fine = access_view(w, a);
            const View coarse = coarse_access_view(w, a, fine);
            CHECK(coarse.in_region(coarse.footprint(target.local.bounds(), target.pose)));
            CHECK(!coarse.region().empty() && coarse.region().area() * 9 < fine.region().area() * 2);
            if (!conservative) {
                CHECK_EQ(coarse.region().area(), coarse.footprint(target.local.bounds(), target.pose).area());
                CHECK_EQ(coarse.depth_limit(), coarse.depth_span(target.local.bounds(), target.pose).second);
            } else {
                CHECK_EQ(coarse.depth_limit(), fine.depth_limit());
            }
        }
    }
}

World wall_of_cells(Counts counts) {
    World w = load_scene(std::string(VISACCESS_SCENES) + "/points_wall_pcd_viewpoint.yaml");
    w.settings.counts = counts;
    return w;
}

// The fixture's wall of cells (x = 0.135) stands in the "-x" sweep (the box leaves toward +x)
// with more cells than the budget: the coarse pass draws the budget of cells whose far side
// lies deepest (nearest the target), in the set's order; the other directions see none that
// may count, and draw what they see.
TEST_CASE(a_coarse_pass_over_many_cells_draws_those_nearest_the_target) {
    const World w = wall_of_cells(Counts::fast);
    const Environment env = object_test_environment(w);
    CHECK(env.cells && env.cells->cells.size() > coarse_cell_budget);
    CHECK(coarse_part_worth_trying(env));
    const CellSelector selector(*env.cells);
    const double tolerance = w.settings.contact_tolerance;
    for (const AccessInstance& a : w.target_object().access) {
        const View coarse = coarse_access_view(w, a, access_view(w, a));
        const std::unique_ptr<CellSet> part = cells_nearest_target(env, selector, coarse, tolerance);
        if (a.name != "-x") {  // no cell that may count: the wall is behind, or beside, the target
            CHECK(!part);
            continue;
        }
        CHECK(part);
        if (!part) continue;
        CHECK_EQ(part->cells.size(), coarse_cell_budget);
        CHECK_EQ(part->fingerprint, cells_fingerprint(part->cells));
        // A subsequence of the set, and no cell left out lies deeper than one taken.
        const auto far = [&](const Cell& c) { return coarse.depth_span(cell_mesh(c).bounds()).second; };
        std::set<std::size_t> taken;
        std::size_t next = 0;
        for (const Cell& c : part->cells) {
            while (next < env.cells->cells.size() && env.cells->cells[next].centre != c.centre) ++next;
            CHECK(next < env.cells->cells.size());
            taken.insert(next++);
        }
        double shallowest_taken = std::numeric_limits<double>::infinity();
        for (const Cell& c : part->cells) shallowest_taken = std::min(shallowest_taken, far(c));
        const CellSelection s = selector.select(coarse, env.clip);
        for (const auto* list : {&s.inside_clip, &s.straddling})
            for (const std::uint32_t i : *list)
                if (!taken.contains(i) && coarse.depth_span(cell_mesh(env.cells->cells[i]).bounds()).first <=
                                              coarse.environment_cutoff(tolerance))
                    CHECK(far(env.cells->cells[i]) <= shallowest_taken + 1e-9);
    }
    // Meshes of more triangles than coarse_part_mesh_triangles: no part (it would copy them).
    const TriangleMesh big = make_cylinder(0.01, 0.01, coarse_part_mesh_triangles);
    Environment heavy = env;
    heavy.meshes.push_back(&big);
    CHECK(!coarse_part_worth_trying(heavy));
    CHECK(!cells_nearest_target(heavy, selector, coarse_access_view(w, w.target_object().access[0], access_view(w, w.target_object().access[0])), tolerance));
}

// Against part of the cells, the blocked direction is still proven blocked on the coarse
// grid, with fewer samples than against all of them, and both oracles give full verdicts
// (without the CPU proofs, which would prove it blocked before any pass).
TEST_CASE(fast_counts_over_part_of_the_cells_give_full_verdicts) {
    std::vector<std::uint64_t> blocked_counts;
    for (const auto& oracle : test::both_oracles()) {
        const AnalysisResult full = analyse(wall_of_cells(Counts::full), *oracle);
        const AnalysisResult fast = analyse(wall_of_cells(Counts::fast), *oracle, without_proofs());
        for (const std::string& line : diff_results(full, fast, verdicts_only)) std::printf("  %s\n", line.c_str());
        CHECK(diff_results(full, fast, verdicts_only).empty());
        for (std::size_t i = 0; i < fast.directions.size(); ++i) {
            const DirectionResult& f = fast.directions[i];
            if (f.name != "-x") continue;
            CHECK(f.object_coarse);
            CHECK(0 < f.object_occluded_samples && 9 * f.object_occluded_samples < 10 * full.directions[i].object_occluded_samples);
            blocked_counts.push_back(f.object_occluded_samples);
        }
    }
    if (blocked_counts.size() == 2) CHECK_EQ(blocked_counts[0], blocked_counts[1]);  // the same cells, the same pixel centres
}

TEST_CASE(fast_counts_give_full_verdicts_on_the_ray_caster) {
    auto rc = make_raycast_oracle(2);
    for (const bool proofs : {false, true}) {
        full_and_fast_agree(*rc, false, proofs);
        full_and_fast_agree(*rc, true, proofs);
    }
}

TEST_CASE(fast_counts_give_full_verdicts_on_gl) {
    auto gl = osmesa_or_skip();
    for (const bool proofs : {false, true}) {
        full_and_fast_agree(*gl, false, proofs);
        full_and_fast_agree(*gl, true, proofs);
    }
}

// The analysis tells the oracle every view before the first (Oracle::reserve): GL allocates
// its depth buffer once, though fast counts' coarse views come first and are smaller, and a
// colour buffer only for pictures.
TEST_CASE(an_analysis_allocates_the_gl_framebuffer_once) {
    for (const bool pictures : {false, true}) {
        auto gl = osmesa_or_skip();
        AnalysisOptions options;
        options.pictures = pictures;
        options.observer = [](const QueryId&, const View&, std::uint64_t, const QueryPicture*) {};
        options.cpu_proofs = false;  // the coarse views are drawn
        const StatsSnapshot before = StatsSnapshot::now();
        analyse(paper_fixture(false, Counts::fast), *gl, options);
        analyse(paper_fixture(false, Counts::full), *gl, options);  // the same views: no more
        CHECK_EQ(StatsSnapshot::now().since(before).counter("gl.framebuffer_allocations"), pictures ? 2u : 1u);
    }
}

// A run whose views need far fewer pixels than an earlier run's gets a framebuffer of its
// own size (every query pays for the buffer's tiles), once; its counts are a fresh oracle's.
TEST_CASE(a_run_of_smaller_views_shrinks_the_gl_framebuffer_once) {
    auto gl = osmesa_or_skip();
    World fine = paper_fixture(false, Counts::fast);
    fine.settings.resolution = 0.00025;  // 2400 x 2400: four times the pixels
    analyse(fine, *gl, without_proofs());  // every view drawn
    const World paper = paper_fixture(false, Counts::fast);
    const StatsSnapshot before = StatsSnapshot::now();
    const AnalysisResult shrunk = analyse(paper, *gl, without_proofs());
    analyse(paper, *gl, without_proofs());  // the same views again: no more
    CHECK_EQ(StatsSnapshot::now().since(before).counter("gl.framebuffer_allocations"), 1u);
    auto fresh = osmesa_or_skip();
    CHECK(diff_results(analyse(paper, *fresh, without_proofs()), shrunk, exact_counts).empty());
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
