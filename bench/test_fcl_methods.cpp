// The FCL columns' verdicts on tiny sweeps whose answers are known (issue 26, item 2): a
// 2 mm cube lifted 1 m through a 0.1 mm plate, a plate beside its way, and one 4 mm octree
// cell in its way. What FCL 0.7 really does is pinned here, misses included: the report's
// columns fail with these checks if a method stops behaving as described in fcl_methods.hpp.
#include <string>

#include "fcl_methods.hpp"
#include "visaccess/analysis/analysis.hpp"
#include "visaccess/core/timers.hpp"
#include "visaccess/io/scene_loader.hpp"
#include "visaccess/world/octree.hpp"
#include "check.hpp"  // engine/tests/

using namespace visaccess;
using namespace visaccess::bench;

namespace {

// The workspace: 20 cm square, z from -1 cm to 1 m; the body lifted along +z (direction -z).
Clip workspace() {
    Clip c;
    c.workspace.extend(Vec3(-0.1, -0.1, -0.01));
    c.workspace.extend(Vec3(0.1, 0.1, 1.0));
    return c;
}
const Vec3 up_and_away(0, 0, -1);  // the access direction: the body moves along -direction = +z
const TriangleMesh cube = make_box({0.002, 0.002, 0.002});

SweepVerdict sweep_through(const TriangleMesh& obstacle, FclUserMethod m, const CellSet* cells = nullptr) {
    const std::vector<NamedMesh> pieces{{"plate", &obstacle}};
    FclUserWorld world(pieces, cells, workspace(), 0.001, m == FclUserMethod::moveit_octree);
    return world.sweep(cube, Pose::Identity(), up_and_away, 0.0, m, 0.0005);
}

// The exact check on the same sweep.
bool exact_collides(const TriangleMesh& obstacle, const CellSet* cells = nullptr) {
    ExactEnvironment env({{"plate", &obstacle}}, cells, workspace(), 0.001);
    return env.sweep(cube, Pose::Identity(), up_and_away, 0.0, SweepMethod::continuous, 0.0005).collides;
}

// 0.1 mm thick at z = 0.505: between the 1% poses at 0.501 and 0.511 (the cube spans 2 mm).
const TriangleMesh thin_plate = make_box({0.1, 0.1, 0.0001}, {0, 0, 0.50505});
const TriangleMesh plate_beside = make_box({0.02, 0.02, 0.0001}, {0.05, 0.05, 0.50505});

// Pieces that are no box are BVH meshes (surfaces only): the plate with a 1 mm box far away.
TriangleMesh as_mesh(TriangleMesh m) {
    m.append(make_box({0.001, 0.001, 0.001}, {0.09, 0.09, 0.9}));
    return m;
}
const TriangleMesh thick_plate = make_box({0.1, 0.1, 0.01}, {0, 0, 0.5});

void expect(const TriangleMesh& obstacle, FclUserMethod m, bool collides, const CellSet* cells = nullptr) {
    const SweepVerdict v = sweep_through(obstacle, m, cells);
    if (v.collides != collides) std::fprintf(stderr, "%s: collides %d, pinned %d\n", method_key(m).c_str(), v.collides, collides);
    CHECK_EQ(v.collides, collides);
}

}  // namespace

TEST_CASE(the_exact_check_blocks_every_sweep_here_and_frees_the_one_beside) {
    CHECK(exact_collides(thin_plate));
    CHECK(exact_collides(as_mesh(thin_plate)));
    CHECK(exact_collides(thick_plate));
    CHECK(exact_collides(as_mesh(thick_plate)));
    CHECK(!exact_collides(plate_beside));
}

TEST_CASE(nothing_blocks_the_sweep_beside_the_plate) {
    for (const FclUserMethod m : fcl_user_methods) expect(plate_beside, m, false);
}

// The 0.1 mm plate as an fcl::Box: the 1% poses step over it, the resolution poses catch it,
// and continuousCollide's conservative advancement misses it with either solver (fcl#331's kind).
TEST_CASE(thin_box_plate_one_percent_steps_over_and_ccd_misses_it) {
    expect(thin_plate, FclUserMethod::moveit_segment, false);
    expect(thin_plate, FclUserMethod::moveit_octree, false);
    expect(thin_plate, FclUserMethod::moveit_resolution, true);
    expect(thin_plate, FclUserMethod::ccd_libccd, false);
    expect(thin_plate, FclUserMethod::ccd_indep, false);
}

// The same plate as a mesh (BVHModel<OBBRSS>): continuousCollide catches it with either solver.
TEST_CASE(thin_mesh_plate_ccd_catches_it_one_percent_steps_over) {
    expect(as_mesh(thin_plate), FclUserMethod::moveit_segment, false);
    expect(as_mesh(thin_plate), FclUserMethod::moveit_resolution, true);
    expect(as_mesh(thin_plate), FclUserMethod::ccd_libccd, true);
    expect(as_mesh(thin_plate), FclUserMethod::ccd_indep, true);
}

// A 1 cm plate as a box: every pose that meets it collides (a box is solid), so the 1% poses
// catch it; conservative advancement catches it with libccd and misses it with INDEP.
TEST_CASE(thick_box_plate_ccd_indep_misses_it) {
    expect(thick_plate, FclUserMethod::moveit_segment, true);
    expect(thick_plate, FclUserMethod::moveit_resolution, true);
    expect(thick_plate, FclUserMethod::ccd_libccd, true);
    expect(thick_plate, FclUserMethod::ccd_indep, false);
}

// The 1 cm plate as a mesh: a mesh is its surface, so a 1% pose wholly inside it is free, and
// conservative advancement misses it with either solver; only the resolution poses, one of
// which crosses its faces, catch it.
TEST_CASE(thick_mesh_plate_only_resolution_steps_catch_it) {
    expect(as_mesh(thick_plate), FclUserMethod::moveit_segment, false);
    expect(as_mesh(thick_plate), FclUserMethod::moveit_resolution, true);
    expect(as_mesh(thick_plate), FclUserMethod::ccd_libccd, false);
    expect(as_mesh(thick_plate), FclUserMethod::ccd_indep, false);
}

// One 4 mm octree cell in the way: as an fcl::OcTree and as an fcl::Box the discrete poses
// catch it; conservative advancement catches the box with INDEP and misses it with libccd.
TEST_CASE(an_octree_cell_in_the_way) {
    CellSet cells;
    cells.cells.push_back({Vec3(0.002, 0.002, 0.302), 0.004, 0});
    cells.fingerprint = cells_fingerprint(cells.cells);
    CHECK(exact_collides(plate_beside, &cells));
    expect(plate_beside, FclUserMethod::moveit_octree, true, &cells);
    expect(plate_beside, FclUserMethod::moveit_segment, true, &cells);
    expect(plate_beside, FclUserMethod::moveit_resolution, true, &cells);
    expect(plate_beside, FclUserMethod::ccd_indep, true, &cells);
    expect(plate_beside, FclUserMethod::ccd_libccd, false, &cells);
}

// Boxes become fcl::Box shapes, other meshes BVH models; each cell its own box.
TEST_CASE(the_world_as_moveit_builds_it) {
    const TriangleMesh mesh = as_mesh(thin_plate);
    CellSet cells;
    cells.cells = {{Vec3(0.002, 0.002, 0.302), 0.004, 0}, {Vec3(0.01, 0.002, 0.302), 0.008, 1}};
    cells.fingerprint = cells_fingerprint(cells.cells);
    const FclUserWorld boxes({{"a", &thin_plate}, {"b", &mesh}}, &cells, workspace(), 0.001, false);
    CHECK_EQ(boxes.objects(), 4u);
    CHECK_EQ(boxes.boxes(), 3u);
    const FclUserWorld octree({{"a", &thin_plate}, {"b", &mesh}}, &cells, workspace(), 0.001, true);
    CHECK_EQ(octree.objects(), 3u);
    CHECK_EQ(octree.boxes(), 1u);
}

// The CPU proofs of the analysis answer the pixel rule's question, not a sweep's: an FCL
// column is asked every query (the paper fixture's 13 with full counts, 4 objects and the
// free direction's coarse and fine object and 9 contacts with fast counts), and none is proved.
TEST_CASE(every_query_of_an_analysis_reaches_the_fcl_column) {
    for (const Counts counts : {Counts::full, Counts::fast}) {
        World w = load_scene(std::string(VISACCESS_SOURCE_DIR) + "/scenes/paper_cereal_box.yaml");
        w.settings.counts = counts;
        FclUserOracle oracle(FclUserMethod::moveit_segment);
        CHECK(!oracle.counts_on_the_grid());
        const StatsSnapshot before = StatsSnapshot::now();
        const AnalysisResult r = analyse(w, oracle);
        const StatsSnapshot work = StatsSnapshot::now().since(before);
        CHECK_EQ(work.counter("free_space.proven") + work.counter("free_space.not_proven") +
                     work.counter("blocked_proof.proven") + work.counter("blocked_proof.not_proven"),
                 0u);
        CHECK_EQ(r.timing.queries, counts == Counts::full ? 13u : 14u);  // fast: the free direction's coarse query too
        CHECK_EQ(r.choice.has_value(), true);
    }
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
