// Poses, meshes, polygons, the pixel grid, the gripper frame and contact sampling/ordering.
#include <cmath>

#include "visaccess/analysis/contact_order.hpp"
#include "check.hpp"
#include "visaccess/core/pose.hpp"
#include "visaccess/oracle/view.hpp"
#include "visaccess/world/contact_curve.hpp"
#include "visaccess/world/polygon.hpp"
#include "visaccess/world/world.hpp"

using namespace visaccess;

TEST_CASE(rpy_is_fixed_axes_z_y_x) {
    // URDF: R = Rz(yaw) Ry(pitch) Rx(roll). Roll 90 degrees maps y to z.
    const auto q = quaternion_from_rpy(M_PI / 2, 0, 0);
    CHECK_MATRIX_NEAR(q * Vec3::UnitY(), Vec3::UnitZ(), 1e-12);
    // Roll then yaw: x stays x under roll, then yaw 90 maps x to y.
    const auto q2 = quaternion_from_rpy(M_PI / 2, 0, M_PI / 2);
    CHECK_MATRIX_NEAR(q2 * Vec3::UnitX(), Vec3::UnitY(), 1e-12);
    CHECK_MATRIX_NEAR(q2 * Vec3::UnitY(), Vec3::UnitZ(), 1e-12);
}

TEST_CASE(xyzw_is_ros_order_and_normalised) {
    // 90 degrees about z, scaled by 2: normalised on load.
    const auto q = quaternion_from_xyzw({0, 0, 2 * std::sin(M_PI / 4), 2 * std::cos(M_PI / 4)});
    CHECK_NEAR(q.norm(), 1.0, 1e-12);
    CHECK_MATRIX_NEAR(q * Vec3::UnitX(), Vec3::UnitY(), 1e-12);
}

TEST_CASE(box_and_cylinder_are_closed_and_outward) {
    const TriangleMesh box = make_box({0.1, 0.2, 0.3});
    CHECK(!closed_mesh_defect(box));
    CHECK_NEAR(box.signed_volume(), 0.006, 1e-12);
    const TriangleMesh cyl = make_cylinder(0.05, 0.1, 64);
    CHECK(!closed_mesh_defect(cyl));
    CHECK(cyl.signed_volume() > 0);
}

TEST_CASE(closed_mesh_defects_are_named) {
    TriangleMesh open = make_box({1, 1, 1});
    open.triangles.pop_back();
    const auto defect = closed_mesh_defect(open);
    REQUIRE(defect);
    CHECK(defect->find("open edge") != std::string::npos);

    TriangleMesh flipped = make_box({1, 1, 1});
    std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
    const auto winding = closed_mesh_defect(flipped);
    REQUIRE(winding);
    CHECK(winding->find("inconsistent winding") != std::string::npos);

    TriangleMesh inward = make_box({1, 1, 1});
    for (auto& t : inward.triangles) std::swap(t[1], t[2]);
    const auto in = closed_mesh_defect(inward);
    REQUIRE(in);
    CHECK(in->find("inward") != std::string::npos);
}

TEST_CASE(weld_merges_repeated_vertices) {
    TriangleMesh soup;  // two triangles of a square, vertices repeated per face as STL does
    soup.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    soup.triangles = {{0, 1, 2}, {3, 4, 5}};
    const TriangleMesh w = weld_vertices(soup);
    REQUIRE(w.vertices.size() == 4u);
    REQUIRE(w.triangles.size() == 2u);
    // Which vertices: each triangle keeps its corners' positions and winding, and the two
    // share the diagonal's vertices (the same indices), the seam (0,0)-(1,1).
    for (std::size_t t = 0; t < 2; ++t)
        for (int k = 0; k < 3; ++k)
            CHECK_MATRIX_NEAR(w.vertices[w.triangles[t][k]], soup.vertices[soup.triangles[t][k]], 0.0);
    CHECK_EQ(w.triangles[0][0], w.triangles[1][0]);  // (0, 0, 0)
    CHECK_EQ(w.triangles[0][2], w.triangles[1][1]);  // (1, 1, 0)
    CHECK(w.triangles[0][1] != w.triangles[1][2]);   // (1, 0, 0) and (0, 1, 0) stay apart
}

TEST_CASE(polygon_triangulation_convex_and_notched) {
    const auto square = triangulate_polygon({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
    CHECK(!square.error);
    CHECK_EQ(square.mesh.triangles.size(), 2u);
    // An L shape: ear clipping must not cover the notch. Area 3.
    const auto ell = triangulate_polygon({{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}});
    REQUIRE(!ell.error);
    double area = 0;
    for (const auto& t : ell.mesh.triangles)
        area += 0.5 * (ell.mesh.vertices[t[1]] - ell.mesh.vertices[t[0]]).cross(ell.mesh.vertices[t[2]] - ell.mesh.vertices[t[0]]).norm();
    CHECK_NEAR(area, 3.0, 1e-12);
    CHECK(triangulate_polygon({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}).error);          // collinear
    CHECK(triangulate_polygon({{0, 0, 0}, {1, 0, 0}, {1, 1, 0.01}, {0, 1, 0}}).error);  // not planar
    CHECK(triangulate_polygon({{0, 0, 0}, {1, 0, 0}}).error);                       // too few
}

TEST_CASE(paper_grid_is_1200_square_along_x) {
    AlignedBox ws;
    ws.min = {-0.3, -0.3, -0.02};
    ws.max = {0.3, 0.3, 0.58};
    const View view(-Vec3::UnitX(), ws, 0.0005, 0.0);
    CHECK_EQ(view.width(), 1200);
    CHECK_EQ(view.height(), 1200);
    // Right-handed eye frame: u x v = -f; image up is world z.
    CHECK_MATRIX_NEAR(view.right().cross(view.up()), -view.forward(), 1e-12);
    CHECK_MATRIX_NEAR(view.up(), Vec3::UnitZ(), 1e-12);
    // Pixel centres: the first lies half a pixel inside the workspace's corner.
    const Vec3 o = view.pixel_ray_origin(0, 0);
    const Eigen::Vector3d g = view.to_grid(o);
    CHECK_NEAR(g.x(), 0.5, 1e-9);
    CHECK_NEAR(g.y(), 0.5, 1e-9);
    CHECK_NEAR(g.z(), 0.0, 1e-12);
    // Looking down, the image's right is world x and its up world y.
    const View down(-Vec3::UnitZ(), ws, 0.0005, 0.0);
    CHECK_MATRIX_NEAR(down.right(), Vec3::UnitX(), 1e-12);
    CHECK_MATRIX_NEAR(down.up(), Vec3::UnitY(), 1e-12);
}

TEST_CASE(clip_matrix_maps_grid_corners_to_ndc) {
    AlignedBox ws;
    ws.min = {0, 0, 0};
    ws.max = {0.1, 0.2, 0.3};
    const View view(Vec3(1, 1, 0).normalized(), ws, 0.001, 0.05);
    const Eigen::Matrix4d m = view.clip_from_world();
    // Pixel (i, j)'s centre lands on NDC ((i + 0.5) / W * 2 - 1, ...), near plane at z = -1.
    const Vec3 p = view.pixel_ray_origin(3, 7);
    const Eigen::Vector4d c = m * p.homogeneous();
    CHECK_NEAR(c.x(), (3.5 / view.width()) * 2 - 1, 1e-9);
    CHECK_NEAR(c.y(), (7.5 / view.height()) * 2 - 1, 1e-9);
    CHECK_NEAR(c.z(), -1.0, 1e-9);
    const Eigen::Vector4d f = m * (p + view.depth_range() * view.forward()).homogeneous();
    CHECK_NEAR(f.z(), 1.0, 1e-9);
}

TEST_CASE(footprint_covers_every_covered_pixel_centre) {
    AlignedBox ws;
    ws.min = {-0.3, -0.3, -0.3};
    ws.max = {0.3, 0.3, 0.3};
    const View view(-Vec3::UnitZ(), ws, 0.01, 0.0);
    AlignedBox b;
    b.min = {0.0, 0.0, 0.0};
    b.max = {0.05, 0.02, 0.1};
    const PixelRect r = view.footprint(b);
    // x in [0, 0.05] covers centres of pixels 30..34, y in [0, 0.02] covers 30..31.
    CHECK(r.x0 <= 30 && r.x1 >= 35);
    CHECK(r.y0 <= 30 && r.y1 >= 32);
    CHECK(r.width() <= 7);  // one pixel of slack each side, no more
}

TEST_CASE(gripper_frame_z_approach_x_closing) {
    const Vec3 approach(0, 0, -1), closing(0, 1, 0.3);  // closing not orthogonal: projected
    const Pose p = gripper_pose({1, 2, 3}, approach, closing);
    CHECK_MATRIX_NEAR(p.linear().col(2), approach, 1e-12);
    CHECK_MATRIX_NEAR(p.linear().col(0), Vec3::UnitY(), 1e-12);
    CHECK_NEAR(p.linear().determinant(), 1.0, 1e-12);
    CHECK_MATRIX_NEAR(p.translation(), Vec3(1, 2, 3), 0.0);
}

TEST_CASE(contact_curve_samples_by_arc_length) {
    // An L-shaped polyline of length 2: 5 samples at arc 0, 0.5, 1, 1.5, 2.
    const auto s = sample_contact_curve({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, {Vec3::UnitZ()}, 5);
    REQUIRE(s);
    REQUIRE(s->size() == 5u);
    CHECK_MATRIX_NEAR((*s)[1].point, Vec3(0.5, 0, 0), 1e-12);
    CHECK_MATRIX_NEAR((*s)[2].point, Vec3(1, 0, 0), 1e-12);
    CHECK_MATRIX_NEAR((*s)[3].point, Vec3(1, 0.5, 0), 1e-12);
    CHECK_MATRIX_NEAR((*s)[4].point, Vec3(1, 1, 0), 1e-12);
    const auto mid = sample_contact_curve({{0, 0, 0}, {2, 0, 0}}, {Vec3::UnitZ()}, 1);
    CHECK_MATRIX_NEAR((*mid)[0].point, Vec3(1, 0, 0), 1e-12);
    // Per-point closing axes are interpolated; opposite ones vanish midway.
    const auto turn = sample_contact_curve({{0, 0, 0}, {1, 0, 0}}, {Vec3::UnitY(), Vec3::UnitZ()}, 3);
    CHECK_MATRIX_NEAR((*turn)[1].closing, Vec3(0, 1, 1).normalized(), 1e-12);
    CHECK(!sample_contact_curve({{0, 0, 0}, {1, 0, 0}}, {Vec3::UnitY(), -Vec3::UnitY()}, 3));
}

static std::vector<ContactSample> at_heights(std::vector<double> z) {
    std::vector<ContactSample> s;
    for (double h : z) s.push_back({Vec3(0, 0, h), Vec3::UnitX()});
    return s;
}

TEST_CASE(center_order_ties_to_lower_index) {
    const auto five = contact_order(at_heights({0, 0, 0, 0, 0}), ContactOrder::center);
    CHECK_EQ(five, (std::vector<std::size_t>{2, 1, 3, 0, 4}));
    const auto four = contact_order(at_heights({0, 0, 0, 0}), ContactOrder::center);
    CHECK_EQ(four, (std::vector<std::size_t>{1, 2, 0, 3}));
}

TEST_CASE(top_order_highest_first_micrometre_ties) {
    // Samples 1 and 3 are within a micrometre: a tie, lower index first.
    const auto o = contact_order(at_heights({0.1, 0.3, 0.2, 0.3000005, 0.0}), ContactOrder::top);
    CHECK_EQ(o, (std::vector<std::size_t>{1, 3, 2, 0, 4}));
    const auto listed = contact_order(at_heights({0.1, 0.3, 0.2}), ContactOrder::listed);
    CHECK_EQ(listed, (std::vector<std::size_t>{0, 1, 2}));
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
