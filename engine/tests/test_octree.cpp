// The multi-resolution octree of paper III (world/octree.hpp): hand-counted cells.
#include "visaccess/world/octree.hpp"

#include <algorithm>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "check.hpp"
#include "timing.hpp"

using namespace visaccess;
using visaccess::test::best_of;
using visaccess::test::Timing;

namespace {


constexpr double res = 0.004;

// Resolution 4 mm: 4 mm cells within 10 cm of the target, 8 mm within 25 cm, 16 mm beyond.
OctreeSettings three_levels() {
    OctreeSettings s;
    s.resolution = res;
    s.levels = {{0.10, 0.004}, {0.25, 0.008}, {std::nullopt, 0.016}};
    return s;
}

AlignedBox big_workspace() {
    AlignedBox b;
    b.extend(Vec3::Constant(-10.0));
    b.extend(Vec3::Constant(10.0));
    return b;
}

// The centre of the grid cell of edge `edge` holding p (grids are aligned on the origin).
Vec3 grid_centre(const Vec3& p, double edge) {
    return Vec3((std::floor(p.x() / edge) + 0.5) * edge, (std::floor(p.y() / edge) + 0.5) * edge,
                (std::floor(p.z() / edge) + 0.5) * edge);
}

bool contains(const Cell& c, const Vec3& p) {
    return ((p - c.centre).cwiseAbs().array() <= 0.5 * c.edge).all();
}

// Whether the centre is an odd multiple of edge / 2 on every axis (aligned on the grid of its edge).
bool aligned(const Cell& c) {
    for (int a = 0; a < 3; ++a) {
        const double k = c.centre[a] / c.edge - 0.5;
        if (k != std::round(k)) return false;
    }
    return true;
}

bool same_cells(const CellSet& a, const CellSet& b) {
    if (a.cells.size() != b.cells.size()) return false;
    for (std::size_t i = 0; i < a.cells.size(); ++i)
        if (a.cells[i].centre != b.cells[i].centre || a.cells[i].edge != b.cells[i].edge ||
            a.cells[i].level != b.cells[i].level)
            return false;
    return true;
}

// A small deterministic generator for test clouds.
struct Lcg {
    std::uint64_t s;
    double next() {  // [0, 1)
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<double>(s >> 11) * 0x1.0p-53;
    }
};

// Points on the faces of a few boxes on a table, as a stereo capture of clutter would give.
std::vector<Vec3> clutter_cloud(std::size_t n) {
    const Vec3 boxes[4][2] = {{{-0.30, -0.20, 0.0}, {-0.10, 0.05, 0.25}},
                              {{0.05, -0.25, 0.0}, {0.20, -0.05, 0.12}},
                              {{0.10, 0.10, 0.0}, {0.35, 0.30, 0.30}},
                              {{-0.20, 0.15, 0.0}, {-0.05, 0.30, 0.08}}};
    Lcg g{42};
    std::vector<Vec3> pts;
    pts.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto& b = boxes[i % 4];
        Vec3 p = b[0] + (b[1] - b[0]).cwiseProduct(Vec3(g.next(), g.next(), g.next()));
        const int face = static_cast<int>(g.next() * 5.0);  // no bottom face: it stands on the table
        const int axis = face / 2;
        p[axis] = (face % 2 == 0 || axis == 2) ? b[1][axis] : b[0][axis];
        pts.push_back(p);
    }
    return pts;
}

}  // namespace

TEST_CASE(one_point_near_the_target_is_one_finest_cell) {
    const Vec3 p(0.011, 0.021, 0.031);
    const CellSet s = build_octree_cells({p}, three_levels(), Vec3::Zero(), big_workspace());
    CHECK_EQ(s.points, 1u);
    CHECK_EQ(s.leaves, 1u);
    REQUIRE(s.cells.size() == 1);
    const Cell& c = s.cells[0];
    CHECK_EQ(c.edge, res);
    CHECK_EQ(c.level, 0);
    CHECK(contains(c, p));
    CHECK(aligned(c));
    CHECK_MATRIX_NEAR(c.centre, grid_centre(p, res), 1e-15);
    CHECK_MATRIX_NEAR(s.bounds.min, c.centre - Vec3::Constant(0.002), 1e-15);
    CHECK_MATRIX_NEAR(s.bounds.max, c.centre + Vec3::Constant(0.002), 1e-15);
}

TEST_CASE(the_same_point_far_away_is_one_coarse_aligned_cell) {
    const Vec3 p(0.011, 0.021, 0.031);
    const Vec3 target(0.6, 0.0, 0.0);
    const CellSet s = build_octree_cells({p}, three_levels(), target, big_workspace());
    CHECK_EQ(s.leaves, 1u);
    REQUIRE(s.cells.size() == 1);
    const Cell& c = s.cells[0];
    CHECK_EQ(c.edge, 0.016);   // resolution * 4, exactly
    CHECK_EQ(c.edge, res * 4);
    CHECK_EQ(c.level, 2);
    CHECK(contains(c, p));
    CHECK(aligned(c));
    CHECK_MATRIX_NEAR(c.centre, grid_centre(p, 0.016), 1e-15);
    // At a middle distance: the 8 mm level.
    const CellSet m = build_octree_cells({p}, three_levels(), Vec3(0.2, 0.0, 0.0), big_workspace());
    REQUIRE(m.cells.size() == 1);
    CHECK_EQ(m.cells[0].edge, 0.008);
    CHECK_EQ(m.cells[0].level, 1);
    CHECK(contains(m.cells[0], p));
    CHECK(aligned(m.cells[0]));
}

TEST_CASE(far_points_merge_while_near_points_stay_fine) {
    std::vector<Vec3> pts;
    // Near the target (origin): 4 points in 4 different 4 mm leaves of one 8 mm cube.
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) pts.emplace_back(0.001 + 0.004 * i, 0.001 + 0.004 * j, 0.001);
    // About 15 cm away: 2 leaves of one 8 mm cube -> one 8 mm cell.
    pts.emplace_back(0.1530, 0.001, 0.001);
    pts.emplace_back(0.1570, 0.005, 0.005);
    // About 50 cm away: 6 leaves of one 16 mm cube -> one 16 mm cell.
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 2; ++j) pts.emplace_back(0.4970 + 0.004 * i, 0.001 + 0.008 * j, 0.013);
    const CellSet s = build_octree_cells(pts, three_levels(), Vec3::Zero(), big_workspace());
    CHECK_EQ(s.points, pts.size());
    CHECK_EQ(s.leaves, 12u);
    REQUIRE(s.cells.size() == 6);
    int fine = 0, middle = 0, coarse = 0;
    for (const Cell& c : s.cells) {
        CHECK(aligned(c));
        if (c.edge == 0.004 && c.level == 0) ++fine;
        if (c.edge == 0.008 && c.level == 1) ++middle;
        if (c.edge == 0.016 && c.level == 2) ++coarse;
    }
    CHECK_EQ(fine, 4);
    CHECK_EQ(middle, 1);
    CHECK_EQ(coarse, 1);
    for (const Vec3& p : pts)
        CHECK(std::any_of(s.cells.begin(), s.cells.end(), [&](const Cell& c) { return contains(c, p); }));
}

TEST_CASE(a_distance_exactly_at_within_belongs_to_the_nearer_level) {
    // The 8 mm node holding p has its centre at distance d from the target; with within = d
    // that node is at the 4 mm level (distance <= within), so it splits; just below d, it
    // is at the 8 mm level and is emitted whole.
    const Vec3 p(0.0131, 0.0212, 0.0093);
    const Vec3 c8 = grid_centre(p, 0.008);
    const Vec3 target = c8 + Vec3(0.03, 0.04, 0.0);
    const double d = (c8 - target).norm();
    OctreeSettings s;
    s.resolution = res;
    s.levels = {{d, 0.004}, {std::nullopt, 0.008}};
    const CellSet at = build_octree_cells({p}, s, target, big_workspace());
    REQUIRE(at.cells.size() == 1);
    CHECK_EQ(at.cells[0].edge, 0.004);
    CHECK(contains(at.cells[0], p));
    s.levels[0].within = std::nextafter(d, 0.0);
    const CellSet below = build_octree_cells({p}, s, target, big_workspace());
    REQUIRE(below.cells.size() == 1);
    CHECK_EQ(below.cells[0].edge, 0.008);
    CHECK_EQ(below.cells[0].level, 1);
    CHECK_MATRIX_NEAR(below.cells[0].centre, c8, 1e-15);
}

TEST_CASE(a_pruned_block_splits_virtually) {
    // 64 points fill every 4 mm leaf of one 16 mm cube: OctoMap collapses the block; near the
    // target it must still come out as 64 leaf cells, in the visit's order.
    const Vec3 corner(0.016, 0.032, 0.048);  // a 16 mm cube's minimum corner
    std::vector<Vec3> pts;
    for (int z = 0; z < 4; ++z)
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 4; ++x) pts.push_back(corner + res * Vec3(x + 0.5, y + 0.5, z + 0.5));
    const CellSet near = build_octree_cells(pts, three_levels(), Vec3::Zero(), big_workspace());
    CHECK_EQ(near.leaves, 64u);
    REQUIRE(near.cells.size() == 64);
    for (const Cell& c : near.cells) {
        CHECK_EQ(c.edge, res);
        CHECK_EQ(c.level, 0);
        CHECK(aligned(c));
    }
    // Child order 0..7 (bit 0 x, bit 1 y, bit 2 z) at each depth: the first 8 cells are the
    // first 8 mm octant's leaves, x fastest.
    for (int i = 0; i < 8; ++i)
        CHECK_MATRIX_NEAR(near.cells[i].centre, corner + res * Vec3((i & 1) + 0.5, ((i >> 1) & 1) + 0.5, ((i >> 2) & 1) + 0.5),
                          1e-15);
    for (const Vec3& p : pts)
        CHECK(std::count_if(near.cells.begin(), near.cells.end(), [&](const Cell& c) { return contains(c, p); }) == 1);
    // Every leaf but one: no collapse there, the same cells less one, in the same order.
    std::vector<Vec3> less(pts.begin(), pts.end() - 1);
    const CellSet partial = build_octree_cells(less, three_levels(), Vec3::Zero(), big_workspace());
    REQUIRE(partial.cells.size() == 63);
    for (std::size_t i = 0; i < 63; ++i) CHECK(partial.cells[i].centre == near.cells[i].centre);
    // Far away, the collapsed block is one 16 mm cell; in the middle, eight 8 mm cells.
    const CellSet far = build_octree_cells(pts, three_levels(), Vec3(0.8, 0.0, 0.0), big_workspace());
    REQUIRE(far.cells.size() == 1);
    CHECK_EQ(far.cells[0].edge, 0.016);
    CHECK_MATRIX_NEAR(far.cells[0].centre, corner + Vec3::Constant(0.008), 1e-15);
    const CellSet mid = build_octree_cells(pts, three_levels(), Vec3(0.2, 0.04, 0.05), big_workspace());
    CHECK_EQ(mid.cells.size(), 8u);
    for (const Cell& c : mid.cells) CHECK_EQ(c.edge, 0.008);
}

TEST_CASE(cells_wholly_outside_the_workspace_are_dropped) {
    AlignedBox ws;
    ws.extend(Vec3(0.004, -1.0, -1.0));
    ws.extend(Vec3(1.0, 1.0, 1.0));
    const std::vector<Vec3> pts = {
        {0.002, 0.002, 0.002},   // leaf [0, 0.004): its face touches the workspace: kept
        {-0.006, 0.002, 0.002},  // leaf [-0.008, -0.004): wholly outside: dropped
        {0.050, 0.002, 0.002},   // inside: kept
        {0.002, 1.5, 0.002},     // beyond max y: dropped
    };
    const CellSet s = build_octree_cells(pts, three_levels(), Vec3::Zero(), ws);
    CHECK_EQ(s.points, 4u);
    CHECK_EQ(s.leaves, 4u);  // counted before emission
    REQUIRE(s.cells.size() == 2);
    CHECK(contains(s.cells[0], pts[0]) || contains(s.cells[1], pts[0]));
    CHECK(contains(s.cells[0], pts[2]) || contains(s.cells[1], pts[2]));
    CHECK_EQ(s.bounds.min.x(), 0.0);
    // Nothing inside: no cells, empty bounds.
    AlignedBox away;
    away.extend(Vec3(5.0, 5.0, 5.0));
    away.extend(Vec3(6.0, 6.0, 6.0));
    const CellSet none = build_octree_cells(pts, three_levels(), Vec3::Zero(), away);
    CHECK(none.empty());
    CHECK(none.bounds.empty());
}

TEST_CASE(the_same_points_give_the_same_cells_in_any_order) {
    std::vector<Vec3> pts = clutter_cloud(20000);
    const Vec3 target(0.0, 0.0, 0.1);
    const CellSet a = build_octree_cells(pts, three_levels(), target, big_workspace());
    const CellSet b = build_octree_cells(pts, three_levels(), target, big_workspace());
    CHECK(!a.empty());
    CHECK(same_cells(a, b));
    CHECK_EQ(a.fingerprint, b.fingerprint);
    std::reverse(pts.begin(), pts.end());
    std::rotate(pts.begin(), pts.begin() + 777, pts.end());
    const CellSet c = build_octree_cells(pts, three_levels(), target, big_workspace());
    CHECK(same_cells(a, c));
    CHECK_EQ(a.fingerprint, c.fingerprint);
    CHECK_EQ(a.leaves, c.leaves);
    // Another target: other cells, another fingerprint.
    const CellSet d = build_octree_cells(pts, three_levels(), Vec3(0.3, 0.3, 0.1), big_workspace());
    CHECK(a.fingerprint != d.fingerprint);
    // A cell is never larger than its level's cell (it may be smaller: a node split for a
    // nearer level can have children that fall in a farther one).
    for (const Cell& cell : a.cells) CHECK(cell.edge <= three_levels().levels[cell.level].cell);
}

TEST_CASE(a_point_beyond_the_key_range_is_a_defect_naming_the_limit) {
    CHECK(!octree_range_defect({{0.1, 0.2, 0.3}, {-131.07, 0.0, 131.07}}, res).has_value());
    const auto defect = octree_range_defect({{0.1, 0.2, 0.3}, {200.0, 0.5, 0.0}}, res);
    REQUIRE(defect.has_value());
    CHECK(defect->find("131.072") != std::string::npos);    // the limit, in metres
    CHECK(defect->find("(200, 0.5, 0)") != std::string::npos);  // the point
    CHECK(defect->find("point 1") != std::string::npos);
    CHECK(octree_range_defect({{0.0, 131.08, 0.0}}, res).has_value());
    CHECK(octree_range_defect({{0.0, 0.0, -131.08}}, res).has_value());
    CHECK(octree_range_defect({{0.0, 0.0, 1e300}}, res).has_value());
    CHECK(octree_range_defect({{0.0, std::nan(""), 0.0}}, res).has_value());
    CHECK(octree_range_defect({}, 0.0).has_value());
}

TEST_CASE(cell_mesh_is_the_closed_cube) {
    const Cell c{Vec3(0.01, 0.02, 0.03), 0.008, 1};
    const TriangleMesh m = cell_mesh(c);
    CHECK_EQ(m.triangles.size(), 12u);
    CHECK(!closed_mesh_defect(m).has_value());
    CHECK_NEAR(m.signed_volume(), 0.008 * 0.008 * 0.008, 1e-15);
    CHECK_MATRIX_NEAR(m.bounds().min, c.centre - Vec3::Constant(0.004), 1e-15);
    CHECK_MATRIX_NEAR(m.bounds().max, c.centre + Vec3::Constant(0.004), 1e-15);
}

TEST_CASE(timing_300k_points) {
    // Printed, not asserted: the paper's octree took 60 ms.
    const std::vector<Vec3> pts = clutter_cloud(300000);
    const Vec3 target(-0.2, -0.075, 0.125);
    for (const double r : {0.004, 0.001}) {
        OctreeSettings s;
        s.resolution = r;
        s.levels = {{0.10, r}, {0.25, 2 * r}, {std::nullopt, 4 * r}};
        CellSet cells;
        const Timing t = best_of(5, [&] { cells = build_octree_cells(pts, s, target, big_workspace()); });
        std::printf("octree: 300000 points at %g mm: %zu leaves, %zu cells: %.1f ms wall (user %.1f, system %.1f, "
                    "%ld page faults), best of 5\n",
                    r * 1000, cells.leaves, cells.cells.size(), t.wall_ms, t.user_ms, t.sys_ms, t.faults);
        CHECK(!cells.empty());
    }
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
