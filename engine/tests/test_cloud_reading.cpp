// read_point_cloud (engine/io/point_cloud.hpp) on good files: every format and variant
// gives back known points exactly (PCD's binary_compressed: test_pcd_compressed.cpp), and
// how long a binary PLY takes.
//
// Every cloud is written from here into a scratch folder, byte by byte, so each case shows
// the exact file it reads. Text files are raw strings whose first line is line 1.

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "check.hpp"
#include "cloud_test_files.hpp"
#include "visaccess/io/point_cloud.hpp"

using namespace visaccess;
namespace fs = std::filesystem;
using namespace visaccess::test::clouds;

// ---------------------------------------------------------------------------------------
// PLY

TEST_CASE(ply_ascii_skips_other_properties_lists_and_elements) {
    // A camera element before the vertices, properties of every kind around x y z, a list
    // inside the vertex, and faces after: all skipped, the points exact.
    const fs::path file = write("ascii.ply", R"(ply
format ascii 1.0
comment other elements and properties around x y z
obj_info scanner 7
element camera 1
property float view_px
property list uchar float intrinsics
element vertex 3
property uchar red
property float x
property float32 y
property int flags
property float z
property list uint8 int32 neighbours
property double nx
element face 2
property list uchar int vertex_indices
end_header
1.5 4 1 2 3 4
255 0.5 -1.25 -7 3 2 1 2 0.25
0 1024.75 0 0 -0.001953125 0 1e-3

12 -7.5 0.375 +1 100 3 0 1 2 -0.5
3 0 1 2
4 0 1 2 0
)");
    const PointCloud cloud = read_point_cloud(file, kNamedAt);
    check_points(cloud.points, kPoints);
    CHECK(!cloud.viewpoint);
}

TEST_CASE(ply_ascii_float_values_keep_float_precision_double_values_exact) {
    // The same text gives float(0.1) under `float` and the nearest double under `double`,
    // just as a binary file of those types would hold; CRLF line ends are accepted.
    const std::string body = "0.1 -2.7 3.3\r\n";
    const PointCloud f = read_point_cloud(write("crlf_float.ply", vertex_header("ascii", 1) + body), kNamedAt);
    check_points(f.points, {Vec3(double(0.1f), double(-2.7f), double(3.3f))});
    const PointCloud d = read_point_cloud(write("crlf_double.ply", vertex_header("ascii", 1, "double") + body), kNamedAt);
    check_points(d.points, {Vec3(0.1, -2.7, 3.3)});
}

TEST_CASE(ply_binary_little_endian_skips_every_property_type_and_faces) {
    // One property of each PLY type (both spellings) around x y z: a wrong size for any of
    // them would shift x y z and the points would not come back exactly.
    for (const bool big : {false, true}) {
        std::string header = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                             " 1.0\nelement vertex 3\n"
                             "property char a\nproperty uint8 b\nproperty short c\nproperty ushort d\n"
                             "property float x\n"
                             "property int e\nproperty uint32 f\nproperty float64 g\n"
                             "property float y\n"
                             "property int8 h\nproperty uchar i\nproperty int16 j\nproperty uint16 k\n"
                             "property float z\n"
                             "property int32 l\nproperty uint m\nproperty float32 n\nproperty double o\n"
                             "element face 2\nproperty list uchar int vertex_indices\n"
                             "element edge 1\nproperty int vertex1\nproperty int vertex2\n"
                             "end_header\n";
        Bytes b;
        b.big_endian = big;
        for (const Vec3& p : kPoints) {
            b.put(std::int8_t(-1)).put(std::uint8_t(2)).put(std::int16_t(-3)).put(std::uint16_t(4));
            b.put(float(p.x()));
            b.put(std::int32_t(-5)).put(std::uint32_t(6)).put(7.5);
            b.put(float(p.y()));
            b.put(std::int8_t(8)).put(std::uint8_t(9)).put(std::int16_t(10)).put(std::uint16_t(11));
            b.put(float(p.z()));
            b.put(std::int32_t(12)).put(std::uint32_t(13)).put(14.5f).put(15.25);
        }
        b.put(std::uint8_t(3)).put(0).put(1).put(2);
        b.put(std::uint8_t(4)).put(0).put(1).put(2).put(0);
        b.put(0).put(1);
        const PointCloud cloud = read_point_cloud(write(big ? "types_be.ply" : "types_le.ply", header + b.data), kNamedAt);
        check_points(cloud.points, kPoints);
    }
}

TEST_CASE(ply_binary_double_and_mixed_coordinates_in_both_byte_orders) {
    const std::vector<Vec3> precise{{0.1, -2.7, 1.0 / 3.0}, {1e-300, 6.02214076e23, -0.0}};
    for (const bool big : {false, true}) {
        const std::string format = big ? "binary_big_endian" : "binary_little_endian";
        Bytes doubles;
        doubles.big_endian = big;
        for (const Vec3& p : precise) doubles.put(p.x()).put(p.y()).put(p.z());
        check_points(read_point_cloud(write("double_" + format + ".ply", vertex_header(format, 2, "float64") + doubles.data),
                                      kNamedAt).points,
                     precise);

        // x double, y float, z double: the mixed-type decoding path.
        Bytes mixed;
        mixed.big_endian = big;
        for (const Vec3& p : kPoints) mixed.put(p.x()).put(float(p.y())).put(p.z());
        const std::string header = "ply\nformat " + format +
                                   " 1.0\nelement vertex 3\nproperty double x\nproperty float y\n"
                                   "property double z\nend_header\n";
        check_points(read_point_cloud(write("mixed_" + format + ".ply", header + mixed.data), kNamedAt).points, kPoints);
    }
}

TEST_CASE(ply_binary_vertex_with_a_list_property) {
    // Records of varying length are walked one property at a time.
    const std::string header =
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
        "property list ushort float weights\nproperty float y\nproperty float z\nend_header\n";
    Bytes b;
    std::uint16_t items = 0;
    for (const Vec3& p : kPoints) {
        b.put(float(p.x())).put(items);
        for (std::uint16_t i = 0; i < items; ++i) b.put(float(i));
        b.put(float(p.y())).put(float(p.z()));
        items = static_cast<std::uint16_t>(items + 2);
    }
    check_points(read_point_cloud(write("vertex_list.ply", header + b.data), kNamedAt).points, kPoints);
}

TEST_CASE(ply_zero_vertices_and_upper_case_extension) {
    const PointCloud empty = read_point_cloud(write("empty.ply", vertex_header("binary_little_endian", 0)), kNamedAt);
    CHECK(empty.points.empty());
    const PointCloud upper =
        read_point_cloud(write("UPPER.PLY", vertex_header("binary_little_endian", 3) + float_body(kPoints)), kNamedAt);
    check_points(upper.points, kPoints);
}

// ---------------------------------------------------------------------------------------
// PCD

TEST_CASE(pcd_ascii_fields_in_any_order_with_a_viewpoint) {
    // x y z are picked by name among fields of other sizes and counts; z is a double.
    const fs::path file = write("odd_order.pcd", R"(# .PCD v0.7 - Point Cloud Data file format
VERSION 0.7
FIELDS rgb z x normal y
SIZE 4 8 4 4 4
TYPE U F F F F
COUNT 1 1 1 3 1
WIDTH 3
HEIGHT 1
VIEWPOINT 1 2 3 0.7071067811865476 0 0 0.7071067811865476
POINTS 3
DATA ascii
4278190335 3 0.5 0 0 1 -1.25
0 -0.001953125 1024.75 0.1 0.2 0.3 0

16777215 100 -7.5 1 0 0 0.375
)");
    const PointCloud cloud = read_point_cloud(file, kNamedAt);
    check_points(cloud.points, kPoints);
    REQUIRE(cloud.viewpoint.has_value());
    // 90 degrees about z (qw qx qy qz, PCL's order), then (1, 2, 3).
    CHECK_MATRIX_NEAR(cloud.viewpoint->translation(), Vec3(1, 2, 3), 1e-12);
    CHECK_MATRIX_NEAR(cloud.viewpoint->linear() * Vec3::UnitX(), Vec3::UnitY(), 1e-12);
}

TEST_CASE(pcd_binary_mixed_sizes_with_an_identity_viewpoint) {
    const std::string header =
        "VERSION .7\nFIELDS rgb z _ x label y\nSIZE 4 8 1 4 2 8\nTYPE U F U F I F\nCOUNT 1 1 3 1 1 1\n"
        "WIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA binary\n";
    Bytes b;
    for (const Vec3& p : kPoints) {
        b.put(std::uint32_t(0xff00ff00u)).put(p.z());
        b.put(std::uint8_t(1)).put(std::uint8_t(2)).put(std::uint8_t(3));
        b.put(float(p.x())).put(std::int16_t(-42)).put(p.y());
    }
    const PointCloud cloud = read_point_cloud(write("mixed.pcd", header + b.data), kNamedAt);
    check_points(cloud.points, kPoints);
    // An identity viewpoint is still a viewpoint: the file said where the sensor was.
    REQUIRE(cloud.viewpoint.has_value());
    CHECK(cloud.viewpoint->isApprox(Pose::Identity()));
}

TEST_CASE(pcd_without_viewpoint_has_none) {
    const PointCloud cloud = read_point_cloud(write("plain.pcd", R"(FIELDS x y z
SIZE 4 4 4
TYPE F F F
WIDTH 1
HEIGHT 1
POINTS 1
DATA ascii
1 2 3
)"),
                                              kNamedAt);
    check_points(cloud.points, {Vec3(1, 2, 3)});
    CHECK(!cloud.viewpoint);
}

TEST_CASE(pcd_organised_cloud_skips_non_finite_points_as_pcl_remove_nan_does) {
    const PointCloud ascii = read_point_cloud(write("organised.pcd", R"(FIELDS x y z
SIZE 4 4 4
TYPE F F F
WIDTH 2
HEIGHT 2
POINTS 4
DATA ascii
0.5 -1.25 3
nan nan nan
1024.75 0 -0.001953125
-7.5 inf 1
)"),
                                             kNamedAt);
    check_points(ascii.points, {kPoints[0], kPoints[1]});

    Bytes b;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    b.put(nan).put(nan).put(nan);
    for (const Vec3& p : kPoints) b.put(float(p.x())).put(float(p.y())).put(float(p.z()));
    b.put(1.0f).put(nan).put(2.0f);
    b.put(nan).put(nan).put(nan);
    const std::string header = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 3\nHEIGHT 2\nPOINTS 6\nDATA binary\n";
    check_points(read_point_cloud(write("organised_binary.pcd", header + b.data), kNamedAt).points, kPoints);
}

// ---------------------------------------------------------------------------------------
// XYZ

TEST_CASE(xyz_skips_comments_blank_lines_and_extra_columns) {
    const fs::path file = write("scan.xyz",
                                "# x y z r g b\n"
                                "0.5 -1.25 3 255 0 0\r\n"
                                "\n"
                                "   # an indented comment\n"
                                "1024.75\t0 -0.001953125\n"
                                "\t \n"
                                "-7.5 0.375 +100 intensity=7");
    check_points(read_point_cloud(file, kNamedAt).points, kPoints);
}

// ---------------------------------------------------------------------------------------
// Speed: printed, not asserted (machines differ). VISACCESS_CLOUD_TIMING_POINTS=3000000 for
// the issue's 3M-point figure.

TEST_CASE(binary_ply_load_time_is_printed) {
    std::size_t n = 200'000;
    if (const char* env = std::getenv("VISACCESS_CLOUD_TIMING_POINTS")) n = std::strtoul(env, nullptr, 10);
    std::vector<Vec3> points(n);
    for (std::size_t i = 0; i < n; ++i)
        points[i] = Vec3(double(i % 1000) * 0.125, double(i / 1000 % 1000) * 0.25, double(i / 1000000) * 0.5);
    const fs::path file = scratch() / "timing.ply";
    const auto t0 = std::chrono::steady_clock::now();
    write_ply_points(file, points);
    const auto t1 = std::chrono::steady_clock::now();
    const PointCloud cloud = read_point_cloud(file, kNamedAt);
    const auto t2 = std::chrono::steady_clock::now();
    CHECK_EQ(cloud.points.size(), n);
    if (n > 0) CHECK(cloud.points.back() == points.back());
    const auto ms = [](auto d) { return std::chrono::duration<double, std::milli>(d).count(); };
    std::printf("  binary PLY of %zu points: written in %.1f ms, read in %.1f ms\n", n, ms(t1 - t0), ms(t2 - t1));
    fs::remove(file);
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
