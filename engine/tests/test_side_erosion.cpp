// analysis.side_tolerance: the sideways erosion of a tested body (world/side_erosion.hpp),
// the bodies the queries test (world/query_bodies.hpp), and what an eroded body changes in
// both oracles' counts.
#include <cmath>

#include "both_oracles.hpp"
#include "check.hpp"
#include "visaccess/core/pose.hpp"
#include "visaccess/oracle/view.hpp"
#include "visaccess/world/query_bodies.hpp"
#include "visaccess/world/side_erosion.hpp"

using namespace visaccess;

namespace {

// Every face plane of `eroded` is `original`'s moved inward by s |n_perp| (the Minkowski
// erosion by a disc of radius s across `axis`), and no face changes its normal.
void check_faces_moved_sideways(const TriangleMesh& original, const TriangleMesh& eroded, const Vec3& axis, double s) {
    const Vec3 a = axis.normalized();
    for (std::size_t i = 0; i < original.triangles.size(); ++i) {
        const auto& t = original.triangles[i];
        const Vec3 n0 = (original.vertices[t[1]] - original.vertices[t[0]]).cross(original.vertices[t[2]] - original.vertices[t[0]]).normalized();
        const Vec3 n1 = (eroded.vertices[t[1]] - eroded.vertices[t[0]]).cross(eroded.vertices[t[2]] - eroded.vertices[t[0]]).normalized();
        CHECK_MATRIX_NEAR(n1, n0, 1e-9);
        const double shift = (n0 - n0.dot(a) * a).norm() * s;
        for (const std::uint32_t v : t) CHECK_NEAR(n0.dot(eroded.vertices[v]), n0.dot(original.vertices[v]) - shift, 1e-12);
    }
}

}  // namespace

TEST_CASE(a_box_eroded_across_an_axis_shrinks_across_it_only) {
    const TriangleMesh box = make_box({0.2, 0.1, 0.05});
    const TriangleMesh e = eroded_sideways(box, Vec3::UnitX(), 0.004);
    const AlignedBox b = e.bounds();
    CHECK_MATRIX_NEAR(b.min, Vec3(-0.1, -0.046, -0.021), 1e-15);
    CHECK_MATRIX_NEAR(b.max, Vec3(0.1, 0.046, 0.021), 1e-15);
    check_faces_moved_sideways(box, e, Vec3::UnitX(), 0.004);
    CHECK(!erosion_defect(box, e));
}

TEST_CASE(a_box_eroded_across_a_skew_view_is_its_exact_erosion) {
    // A turned box seen along a direction of no symmetry: three face planes at every corner,
    // so each corner is where its three moved planes meet.
    const TriangleMesh box = make_box({0.08, 0.06, 0.12}).transformed(Pose(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized())));
    const Vec3 axis = Vec3(0.2, -0.5, 0.84).normalized();
    check_faces_moved_sideways(box, eroded_sideways(box, axis, 0.003), axis, 0.003);
}

TEST_CASE(a_cylinder_eroded_across_and_along_its_axis) {
    const TriangleMesh can = make_cylinder(0.03, 0.1, 48);
    // Along the axis: each side moves in by s (a vertex of the 48-gon by s / cos(pi/48)),
    // the caps stay.
    const TriangleMesh along = eroded_sideways(can, Vec3::UnitZ(), 0.002);
    check_faces_moved_sideways(can, along, Vec3::UnitZ(), 0.002);
    CHECK_NEAR(along.bounds().max.z(), 0.05, 1e-15);
    CHECK_NEAR(along.bounds().max.x(), 0.03 - 0.002 / std::cos(M_PI / 48), 1e-12);
    // Across it (seen along x): the caps move in by s, the sides by s |n_y|.
    const TriangleMesh across = eroded_sideways(can, Vec3::UnitX(), 0.002);
    check_faces_moved_sideways(can, across, Vec3::UnitX(), 0.002);
    CHECK_NEAR(across.bounds().max.z(), 0.048, 1e-12);
}

TEST_CASE(erosion_past_half_a_thickness_is_a_defect) {
    const TriangleMesh plate = make_box({0.1, 0.004, 0.1});
    CHECK(!erosion_defect(plate, eroded_sideways(plate, Vec3::UnitX(), 0.0019)));
    const auto defect = erosion_defect(plate, eroded_sideways(plate, Vec3::UnitX(), 0.0021));
    REQUIRE(defect.has_value());
    CHECK(defect->find("no volume is left") != std::string::npos);
    // Along the thin side's normal nothing moves it: no defect whatever s.
    CHECK(!erosion_defect(plate, eroded_sideways(plate, Vec3::UnitY(), 0.03)));
}

TEST_CASE(a_part_turned_inside_out_is_a_defect_while_the_volume_stays) {
    // Two parts: a 10 cm box and a 2 cm one (3.8 % of the area). The small one mirrored in x is
    // inside out (its y and z faces turn over: 2.6 % of the area), the whole still has volume.
    TriangleMesh two = make_box({0.1, 0.1, 0.1});
    two.append(make_box({0.02, 0.02, 0.02}, Vec3(0.2, 0, 0)));
    TriangleMesh turned = two;
    for (std::size_t v = 8; v < turned.vertices.size(); ++v) turned.vertices[v].x() = 0.4 - turned.vertices[v].x();
    REQUIRE(turned.signed_volume() > 0);
    const auto defect = erosion_defect(two, turned);
    REQUIRE(defect.has_value());
    CHECK(defect->find("2.6 % of its surface turns over") != std::string::npos);
    CHECK(!erosion_defect(two, eroded_sideways(two, Vec3::UnitX(), 0.002)));
}

TEST_CASE(query_bodies_are_the_worlds_own_meshes_without_side_tolerance) {
    World w;
    Object target;
    target.local = make_box({0.1, 0.1, 0.1});
    target.access.push_back({"-x", Vec3(-1, 0, 0), 1, {}});
    w.objects.push_back(target);
    w.gripper.mesh = make_box({0.01, 0.02, 0.04});
    w.gripper.sideways = sideways_offsets(w.gripper.mesh);
    QueryBodies plain(w);
    CHECK(&plain.object(w.objects[0].access[0]) == &w.objects[0].local);
    CHECK(&plain.gripper(0) == &w.gripper.mesh);
    CHECK_EQ(side_tolerance(w.settings), 0.0);
    // Conservative mode's default is the contact tolerance; an explicit value wins.
    w.settings.conservative = true;
    CHECK_EQ(side_tolerance(w.settings), w.settings.contact_tolerance);
    w.settings.side_tolerance = 0.002;
    CHECK_EQ(side_tolerance(w.settings), 0.002);
    QueryBodies eroded(w);
    const AlignedBox ob = eroded.object(w.objects[0].access[0]).bounds();
    CHECK_MATRIX_NEAR(ob.max, Vec3(0.05, 0.048, 0.048), 1e-15);
    // The gripper across its approach (z): x and y shrink, z stays; growth and erosion add.
    CHECK_MATRIX_NEAR(eroded.gripper(0).bounds().max, Vec3(0.003, 0.008, 0.02), 1e-15);
    CHECK_MATRIX_NEAR(eroded.gripper(0.001).bounds().max, Vec3(0.004, 0.009, 0.02), 1e-15);
    CHECK(eroded.gripper(0).sealed());
    // Too much: the gripper's 1 cm finger erodes inside out.
    w.settings.side_tolerance = 0.006;
    const auto defect = side_erosion_defect(w);
    REQUIRE(defect.has_value());
    CHECK(defect->find("the gripper") != std::string::npos);
}

TEST_CASE(both_oracles_count_the_eroded_body_alike) {
    // A plate standing 0.4 mm into a block's sweep from the side, at 0.5 mm pixels: counted
    // with the block as it is, not once the block is eroded by 1 mm.
    World w;
    w.workspace.min = Vec3(-0.1, -0.1, -0.1);
    w.workspace.max = Vec3(0.1, 0.1, 0.1);
    const TriangleMesh block = make_box({0.04, 0.04, 0.04});
    const TriangleMesh plate = make_box({0.002, 0.01, 0.04}, Vec3(-0.03, 0.0196 + 0.005, 0));  // y from 0.0196
    Environment env;
    env.meshes = {&plate};
    env.clip.workspace = w.workspace;
    const View view(Vec3(1, 0, 0), w.workspace, 0.0005, 0.05);
    const TriangleMesh eroded = eroded_sideways(block, Vec3::UnitX(), 0.001);
    for (const auto& oracle : test::both_oracles()) {
        oracle->prepare(view, env, 0.0005);
        const std::uint64_t whole = oracle->occluded_samples(block, Pose::Identity());
        CHECK(whole > 0u);
        CHECK_EQ(oracle->occluded_samples(eroded, Pose::Identity()), std::uint64_t{0});
    }
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
