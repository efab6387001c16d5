// The CPU proofs (oracle/query_proof.hpp) err only one way: a query proved free counts 0
// on both oracles, and a query proved blocked counts at least its proved samples on both.
// Hand cases at 1 mm pixels in a 100 mm workspace, looking down -z, a 0.5 mm tolerance;
// then random worlds of boxes, a tilted plane, octree cells and a joined target, seen
// along random directions, with bodies laid on the environment's surfaces within a pixel
// of the tolerance, where a loose bound would show first. Then the analysis: fast counts
// decide the paper fixture without a pass (its blocked directions proved blocked, its free
// direction proved free), with the verdicts of full counts; full counts prove free queries
// only, with every count as without proofs.
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "both_oracles.hpp"
#include "check.hpp"
#include "mm_scene.hpp"
#include "visaccess/analysis/analysis.hpp"
#include "visaccess/compare/result_diff.hpp"
#include "visaccess/core/splitmix64.hpp"
#include "visaccess/core/timers.hpp"
#include "visaccess/io/scene_loader.hpp"
#include "visaccess/oracle/query_proof.hpp"
#include "visaccess/world/octree.hpp"

using namespace visaccess;

namespace {

using test::at_mm;
using test::box_mm;
using test::mm;
AlignedBox workspace() { return test::workspace_100mm(); }
constexpr double tolerance = 0.5 * mm;

// What each oracle counts for `queries` on `env` (and `joined`) in `view`.
std::vector<std::vector<std::uint64_t>> oracle_counts(std::vector<std::unique_ptr<Oracle>>& oracles, const View& view,
                                                      const Environment& env, const TriangleMesh* joined,
                                                      const std::vector<BodyQuery>& queries) {
    std::vector<std::vector<std::uint64_t>> counts;
    for (auto& oracle : oracles) {
        oracle->prepare(view, env, tolerance);
        if (joined) oracle->add_to_environment(*joined);
        counts.push_back(oracle->batch_occluded_samples(queries));
    }
    return counts;
}

// A plate at z 40-42 mm under the view, a 10 mm cube standing on it (x, y 40-50), and a
// 6 mm cube as the body, whose bottom face is its deepest back face.
struct PlateScene {
    TriangleMesh plate = box_mm({0, 0, 40}, {100, 100, 42});
    TriangleMesh tower = box_mm({40, 40, 42}, {50, 50, 80});
    TriangleMesh body = box_mm({-3, -3, -3}, {3, 3, 3});
    Environment env;
    View view = View(-Vec3::UnitZ(), workspace(), mm, 0.02);
    PlateScene() {
        env.clip.workspace = workspace();
        env.meshes = {&plate, &tower};
        for (TriangleMesh* m : {&plate, &tower, &body}) m->seal();
    }
};

TEST_CASE(a_body_above_the_surface_by_less_than_the_tolerance_is_proved_free) {
    PlateScene s;
    auto oracles = test::both_oracles();
    QueryProof proof;
    proof.use(s.view, s.env, nullptr, tolerance);
    // Bottom at z 42 - 0.4 mm: into the plate by less than the tolerance (free); at 42 - 0.6:
    // by more (every sample of the bottom counts); at 42 + 5: well clear.
    const std::vector<BodyQuery> queries{{&s.body, at_mm(20, 20, 42 + 3 - 0.4)},
                                         {&s.body, at_mm(20, 20, 42 + 3 - 0.6)},
                                         {&s.body, at_mm(20, 20, 42 + 3 + 5)}};
    const auto counts = oracle_counts(oracles, s.view, s.env, nullptr, queries);
    for (const auto& c : counts) {
        CHECK_EQ(c[0], 0u);
        CHECK_EQ(c[1], 36u);  // 6 x 6 pixel centres of the bottom face
        CHECK_EQ(c[2], 0u);
    }
    CHECK(proof.proves_free(*queries[0].body, queries[0].pose));
    CHECK(!proof.proves_free(*queries[1].body, queries[1].pose));
    CHECK(proof.proves_free(*queries[2].body, queries[2].pose));
    // Blocked: only the body into the plate by more than the tolerance, by samples of the
    // bottom face that one of the plate's top triangles proves (all 36 lie under the top).
    const std::uint64_t blocked = proof.proved_blocked(*queries[1].body, queries[1].pose);
    CHECK(blocked >= 10u && blocked <= 36u);
    CHECK_EQ(proof.proved_blocked(*queries[0].body, queries[0].pose), 0u);
    CHECK_EQ(proof.proved_blocked(*queries[2].body, queries[2].pose), 0u);
}

TEST_CASE(a_body_two_pixels_beside_a_taller_box_is_proved_free_pixel_by_pixel) {
    PlateScene s;
    auto oracles = test::both_oracles();
    QueryProof proof;
    proof.use(s.view, s.env, nullptr, tolerance);
    // The tower's top (z 80) lies nearer than the body's bottom over the tower only: a body
    // 2 mm beside it (x 52-58) is free, one overlapping it by 2 mm (x 42-48 ... 48-54) is not.
    const std::vector<BodyQuery> queries{{&s.body, at_mm(55, 45, 60)}, {&s.body, at_mm(51, 45, 60)}};
    const auto counts = oracle_counts(oracles, s.view, s.env, nullptr, queries);
    for (const auto& c : counts) {
        CHECK_EQ(c[0], 0u);
        CHECK(c[1] > 0u);
    }
    const StatsSnapshot before = StatsSnapshot::now();
    CHECK(proof.proves_free(*queries[0].body, queries[0].pose));
    CHECK(!proof.proves_free(*queries[1].body, queries[1].pose));
    const StatsSnapshot done = StatsSnapshot::now().since(before);
    CHECK_EQ(done.counter("free_space.proven"), 1u);
    CHECK_EQ(done.counter("free_space.not_proven"), 1u);
    // Blocked where it overlaps the tower: the 2 x 6 pixels over the tower's top, fewer
    // those within 1/16 pixel of its edge (none: the edge lies on pixel edges).
    CHECK_EQ(proof.proved_blocked(*queries[1].body, queries[1].pose) > 0u, true);
    CHECK(proof.proved_blocked(*queries[1].body, queries[1].pose) <= 12u);
    CHECK_EQ(proof.proved_blocked(*queries[0].body, queries[0].pose), 0u);
}

TEST_CASE(a_box_standing_on_its_plate_is_proved_free_along_its_contact_seen_obliquely) {
    // A 30 x 10 x 40 mm box standing on the plate (its bottom face on the plate's top, the
    // contact of every analysis of a target on its table), seen from above tilted by 3 to 60
    // degrees: its bottom lies on the plate's plane at every pixel, and its sides are seen
    // within a few degrees of edge-on, changing depth by up to 19 mm a pixel. Bounds over
    // squares show no room along the contact: they split it towards single pixels (7 to 499
    // squares, and no proof at all in 2 of the 12 views); the planes of each pair of
    // triangles show it over the whole footprint at once (a side seen exactly edge-on along
    // a pixel edge covers no centre). Sunk into the plate by more than the tolerance, it is
    // blocked on both oracles and not proved free.
    PlateScene s;
    s.env.meshes = {&s.plate};
    TriangleMesh box = box_mm({-15, -5, -20}, {15, 5, 20});
    box.seal();
    auto oracles = test::both_oracles();
    const std::vector<BodyQuery> queries{{&box, at_mm(50, 50, 42 + 20)}, {&box, at_mm(50, 50, 42 + 20 - 0.6)}};
    int views = 0;
    for (const double degrees : {3.0, 5.0, 20.0, 60.0})
        for (const Vec3& towards : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0).normalized()}) {
            const double a = degrees * std::numbers::pi / 180;
            const View view(-std::cos(a) * Vec3::UnitZ() + std::sin(a) * towards, workspace(), mm, 0.02);
            const auto counts = oracle_counts(oracles, view, s.env, nullptr, queries);
            for (const auto& c : counts) {
                CHECK_EQ(c[0], 0u);
                CHECK(c[1] > 0u);
            }
            QueryProof proof;
            proof.use(view, s.env, nullptr, tolerance);
            const StatsSnapshot before = StatsSnapshot::now();
            CHECK(proof.proves_free(*queries[0].body, queries[0].pose));
            const std::uint64_t squares = StatsSnapshot::now().since(before).counter("free_space.squares");
            std::printf("  %4.0f degrees towards (%.2f, %.2f): %llu squares\n", degrees, towards.x(), towards.y(),
                        static_cast<unsigned long long>(squares));
            CHECK(squares <= 32u);
            CHECK(!proof.proves_free(*queries[1].body, queries[1].pose));
            const std::uint64_t blocked = proof.proved_blocked(*queries[1].body, queries[1].pose);
            CHECK(blocked > 0u);
            for (const auto& c : counts) CHECK(blocked <= c[1]);
            ++views;
        }
    CHECK_EQ(views, 12);
}

TEST_CASE(environment_outside_the_clip_region_proves_no_block) {
    // The workspace ends at z 70: the tower's top (z 80) lies outside it, so both oracles
    // see the plate under a body whose bottom is at z 57 (0 samples), and so does the proof.
    PlateScene s;
    s.env.clip.workspace.max.z() = 0.07;
    auto oracles = test::both_oracles();
    const std::vector<BodyQuery> queries{{&s.body, at_mm(45, 45, 60)}};
    for (const auto& c : oracle_counts(oracles, s.view, s.env, nullptr, queries)) CHECK_EQ(c[0], 0u);
    QueryProof proof;
    proof.use(s.view, s.env, nullptr, tolerance);
    CHECK_EQ(proof.proved_blocked(*queries[0].body, queries[0].pose), 0u);
    // With the workspace's top above the tower again, its top blocks all 36 samples.
    s.env.clip.workspace.max.z() = 0.1;
    QueryProof again;
    again.use(s.view, s.env, nullptr, tolerance);
    CHECK(again.proved_blocked(*queries[0].body, queries[0].pose) > 0u);
}

TEST_CASE(a_query_outside_the_region_throws_as_the_oracles_do) {
    PlateScene s;
    View narrowed = s.view;
    AlignedBox corner;
    corner.min = Vec3::Zero();
    corner.max = Vec3(0.03, 0.03, 0.1);
    narrowed.narrow_region(narrowed.footprint(corner));
    QueryProof proof;
    proof.use(narrowed, s.env, nullptr, tolerance);
    CHECK(proof.proves_free(s.body, at_mm(10, 10, 60)));
    CHECK_THROWS(OracleFailure, proof.proves_free(s.body, at_mm(70, 70, 60)));
    // An empty body has no pixel to count.
    CHECK(proof.proves_free(TriangleMesh{}, at_mm(10, 10, 60)));
}

TEST_CASE(clutter_near_the_footprint_is_left_to_the_oracle_untried) {
    PlateScene s;
    // 200 small boxes (2400 triangles) over the body's footprint, nearer than its bottom.
    std::vector<TriangleMesh> clutter;
    for (int i = 0; i < 200; ++i) {
        const double x = 15.0 + (i % 10), y = 15.0 + (i / 10) % 10, z = 62.0 + i / 100;
        clutter.push_back(box_mm({x, y, z}, {x + 0.5, y + 0.5, z + 0.5}));
    }
    Environment env = s.env;
    for (TriangleMesh& m : clutter) {
        m.seal();
        env.meshes.push_back(&m);
    }
    QueryProof proof;
    proof.use(s.view, env, nullptr, tolerance);
    const StatsSnapshot before = StatsSnapshot::now();
    CHECK(!proof.proves_free(s.body, at_mm(20, 20, 60)));
    CHECK_EQ(StatsSnapshot::now().since(before).counter("free_space.too_dense"), 1u);
    // Far from the clutter, the same environment is proved free.
    CHECK(proof.proves_free(s.body, at_mm(70, 70, 60)));
}

// A rotation about a random axis.
Eigen::Matrix3d random_rotation(SplitMix64& rng) {
    const Vec3 axis = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
    return Eigen::AngleAxisd(rng.uniform(0, 6.283185307179586), axis).toRotationMatrix();
}

Vec3 random_direction(SplitMix64& rng) {
    for (;;) {
        const Vec3 d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
        if (d.norm() > 0.2 && d.norm() <= 1) return d.normalized();
    }
}

// A random world: a tilted plane through the workspace, boxes, octree cells, a target.
struct RandomWorld {
    std::vector<TriangleMesh> meshes;
    TriangleMesh target;
    CellSet cells;
    Environment env;

    explicit RandomWorld(SplitMix64& rng) {
        const Vec3 centre = Vec3::Constant(0.05);
        // The plane: a 300 mm square (beyond the workspace: the clip region cuts it).
        const Eigen::Matrix3d tilt = Eigen::AngleAxisd(rng.uniform(-0.6, 0.6), Vec3::UnitX()).toRotationMatrix() *
                                     Eigen::AngleAxisd(rng.uniform(-0.6, 0.6), Vec3::UnitY()).toRotationMatrix();
        TriangleMesh plane;
        for (const auto& [u, v] : {std::pair{-0.15, -0.15}, {0.15, -0.15}, {0.15, 0.15}, {-0.15, 0.15}})
            plane.vertices.push_back(centre + tilt * Vec3(u, v, rng.uniform(-0.03, -0.01)));
        plane.triangles = {{0, 1, 2}, {0, 2, 3}};
        meshes.push_back(plane);
        const auto box = [&](double lo, double hi) {
            TriangleMesh b = make_box(Vec3(rng.uniform(lo, hi), rng.uniform(lo, hi), rng.uniform(lo, hi)));
            Pose p = Pose::Identity();
            p.linear() = random_rotation(rng);
            p.translation() = Vec3(rng.uniform(0.01, 0.09), rng.uniform(0.01, 0.09), rng.uniform(0.01, 0.09));
            return b.transformed(p);
        };
        const std::size_t boxes = rng.below(6);
        for (std::size_t i = 0; i < boxes; ++i) meshes.push_back(box(0.004, 0.03));
        target = box(0.015, 0.04);
        for (std::size_t i = rng.below(8); i > 0; --i)
            cells.cells.push_back({Vec3(rng.uniform(0, 0.1), rng.uniform(0, 0.1), rng.uniform(0, 0.1)), 0.004 * double(1 + rng.below(3)), 0});
        for (const Cell& c : cells.cells) {
            cells.bounds.extend(c.centre - Vec3::Constant(c.edge / 2));
            cells.bounds.extend(c.centre + Vec3::Constant(c.edge / 2));
        }
        cells.fingerprint = cells_fingerprint(cells.cells);
        for (TriangleMesh& m : meshes) m.seal();
        target.seal();
        env.clip.workspace = workspace();
        if (rng.below(3) == 0) {  // a locality sphere, as the paper's
            env.clip.sphere_centre = target.bounds().centre();
            env.clip.sphere_radius = rng.uniform(0.02, 0.08);
        }
        for (const TriangleMesh& m : meshes) env.meshes.push_back(&m);
        if (!cells.empty()) env.cells = &cells;
    }
};

TEST_CASE(proved_queries_count_as_proved_on_both_oracles_in_random_worlds) {
    auto oracles = test::both_oracles();
    SplitMix64 rng{20261215};
    const TriangleMesh body = [] {
        TriangleMesh b = make_box(Vec3(0.012, 0.006, 0.009));
        b.seal();
        return b;
    }();
    std::size_t queries = 0, zero = 0, proved = 0, close_proved = 0, blocked = 0, close_blocked = 0;
    for (int world = 0; world < 60; ++world) {
        const RandomWorld w(rng);
        for (int v = 0; v < 3; ++v) {
            const double resolution = rng.below(2) ? mm : 0.7 * mm;
            const View view(random_direction(rng), workspace(), resolution, 0.03);
            const Vec3 f = view.forward();
            // Bodies laid on the environment: the deepest corner at a surface point seen along
            // the view, offset by the tolerance and up to a pixel either way; and some anywhere.
            std::vector<BodyQuery> asked;
            std::vector<bool> close;
            for (int b = 0; b < 10; ++b) {
                Pose p = Pose::Identity();
                p.linear() = rng.below(2) ? random_rotation(rng) : Eigen::Matrix3d::Identity();
                p.translation() = Vec3(rng.uniform(0.01, 0.09), rng.uniform(0.01, 0.09), rng.uniform(0.01, 0.09));
                const bool laid = b < 7;
                if (laid) {
                    const TriangleMesh& m = rng.below(3) == 0 ? w.target : w.meshes[rng.below(w.meshes.size())];
                    const auto& t = m.triangles[rng.below(m.triangles.size())];
                    const double a = rng.uniform(0, 1), c = rng.uniform(0, 1 - a);
                    const Vec3 surface = m.vertices[t[0]] + a * (m.vertices[t[1]] - m.vertices[t[0]]) +
                                         c * (m.vertices[t[2]] - m.vertices[t[0]]);
                    double deepest = -1e9;
                    for (const Vec3& corner : body.bounds().corners()) deepest = std::max(deepest, f.dot(p.linear() * corner));
                    const double offset = tolerance + rng.uniform(-1, 1) * resolution;
                    p.translation() = surface - f * deepest + f * offset;
                }
                // Inside the workspace's grid and depth (the view's margin holds them).
                AlignedBox placed;
                for (const Vec3& corner : body.bounds().corners()) placed.extend(p * corner);
                if ((placed.min.array() < 0.0).any() || (placed.max.array() > 0.1).any()) continue;
                asked.push_back({&body, p});
                close.push_back(laid);
            }
            const auto counts = oracle_counts(oracles, view, w.env, &w.target, asked);
            QueryProof proof;
            proof.use(view, w.env, &w.target, tolerance);
            for (std::size_t q = 0; q < asked.size(); ++q) {
                const bool free = proof.proves_free(*asked[q].body, asked[q].pose);
                const std::uint64_t occluded = proof.proved_blocked(*asked[q].body, asked[q].pose);
                CHECK(!(free && occluded));
                bool all_zero = true;
                for (std::size_t o = 0; o < oracles.size(); ++o) {
                    all_zero = all_zero && counts[o][q] == 0;
                    if ((free && counts[o][q] != 0) || counts[o][q] < occluded)
                        std::printf("  world %d view %d query %zu: proved %s, %s counts %llu\n", world, v, q,
                                    free ? "free" : ("blocked by " + std::to_string(occluded)).c_str(),
                                    oracles[o]->name().c_str(), static_cast<unsigned long long>(counts[o][q]));
                    CHECK(!free || counts[o][q] == 0);
                    CHECK(counts[o][q] >= occluded);
                }
                ++queries;
                zero += all_zero;
                proved += free;
                close_proved += free && close[q];
                blocked += occluded > 0;
                close_blocked += occluded > 0 && close[q];
            }
        }
    }
    std::printf("  %zu queries: %zu count 0 on both oracles, %zu of them proved (%zu laid on a surface); "
                "%zu proved blocked (%zu laid on a surface)\n",
                queries, zero, proved, close_proved, blocked, close_blocked);
    // The test means something: queries of both kinds, and the proofs show most free ones
    // and most blocked ones, those laid within a pixel of the tolerance too.
    CHECK(queries >= 1000u);
    CHECK(zero >= queries / 4 && zero <= queries - queries / 4);
    CHECK(proved >= zero / 2);
    CHECK(close_proved >= 50u);
    CHECK(blocked >= (queries - zero) / 2);
    CHECK(close_blocked >= 50u);
}

World paper_fixture(Counts counts) {
    World w = load_scene(std::string(VISACCESS_SCENES) + "/paper_cereal_box.yaml");
    w.settings.counts = counts;
    return w;
}

TEST_CASE(fast_counts_decide_the_paper_fixture_without_the_oracle) {
    for (auto& oracle : test::both_oracles()) {
        const AnalysisResult full = analyse(paper_fixture(Counts::full), *oracle);
        StatsSnapshot before = StatsSnapshot::now();
        const AnalysisResult fast = analyse(paper_fixture(Counts::fast), *oracle);
        const StatsSnapshot work = StatsSnapshot::now().since(before);
        std::printf("  %s: %llu proved free, %llu proved blocked, %llu environment passes\n", oracle->name().c_str(),
                    static_cast<unsigned long long>(work.counter("free_space.proven")),
                    static_cast<unsigned long long>(work.counter("blocked_proof.proven")),
                    static_cast<unsigned long long>(work.counter("analysis.environment_passes")));
        CHECK(diff_results(full, fast, verdicts_only).empty());
        // The free direction: its object and its nine contacts, each proved; their counts
        // are full counts' (0), not coarse ones. The three blocked ones: each object proved
        // blocked, by at most its full count.
        CHECK_EQ(work.counter("free_space.proven"), 10u);
        CHECK_EQ(work.counter("blocked_proof.proven"), 3u);
        for (std::size_t i = 0; i < fast.directions.size(); ++i) {
            const DirectionResult& d = fast.directions[i];
            CHECK(!d.object_coarse);
            CHECK_EQ(d.object_proved, !d.retrievable);
            if (!d.retrievable) {
                CHECK(d.object_occluded_samples > 0u);
                CHECK(d.object_occluded_samples <= full.directions[i].object_occluded_samples);
                continue;
            }
            CHECK_EQ(d.object_occluded_samples, full.directions[i].object_occluded_samples);
            CHECK_EQ(d.gripper.size(), full.directions[i].gripper.size());
            for (std::size_t k = 0; k < d.gripper.size(); ++k)
                CHECK_EQ(d.gripper[k].occluded_samples, full.directions[i].gripper[k].occluded_samples);
        }
        // No pass is drawn at all.
        CHECK_EQ(work.counter("analysis.environment_passes"), 0u);

        // Full counts prove the same free queries, with every count of a full analysis
        // without proofs, and never prove a block: the three blocked objects are full passes.
        AnalysisOptions no_proofs;
        no_proofs.cpu_proofs = false;
        before = StatsSnapshot::now();
        const AnalysisResult full_proved = analyse(paper_fixture(Counts::full), *oracle);
        const StatsSnapshot full_work = StatsSnapshot::now().since(before);
        CHECK(diff_results(full, full_proved, exact_counts).empty());
        CHECK_EQ(full_work.counter("free_space.proven"), 10u);
        CHECK_EQ(full_work.counter("blocked_proof.proven") + full_work.counter("blocked_proof.not_proven"), 0u);
        CHECK_EQ(full_work.counter("analysis.environment_passes"), 3u);
        // Without proofs, and with pictures (which every query draws), nothing is proved.
        before = StatsSnapshot::now();
        const AnalysisResult unproved_full = analyse(paper_fixture(Counts::full), *oracle, no_proofs);
        AnalysisOptions pictures;
        pictures.pictures = true;
        analyse(paper_fixture(Counts::fast), *oracle, pictures);
        const StatsSnapshot unproved = StatsSnapshot::now().since(before);
        CHECK(diff_results(full, unproved_full, exact_counts).empty());
        CHECK_EQ(unproved.counter("free_space.proven") + unproved.counter("free_space.not_proven") +
                     unproved.counter("free_space.too_dense") + unproved.counter("blocked_proof.proven") +
                     unproved.counter("blocked_proof.not_proven"),
                 0u);
    }
}

}  // namespace

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
