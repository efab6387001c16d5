// The cloud writers (engine/io/point_cloud.hpp): PLY, PCD in every encoding and XYZ write
// what they are given exactly, as PCL writes it, read back to the same points, and refuse
// what they cannot write without leaving a file behind.

#include <cstring>
#include <filesystem>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "check.hpp"
#include "cloud_test_files.hpp"
#include "pcd_test_clouds.hpp"
#include "visaccess/io/point_cloud.hpp"

using namespace visaccess;
namespace fs = std::filesystem;
using namespace visaccess::test::clouds;

// ---------------------------------------------------------------------------------------
// Writing

TEST_CASE(write_ply_points_round_trips_with_and_without_extras) {
    const fs::path plain = scratch() / "written" / "plain.ply";
    fs::create_directories(plain.parent_path());
    write_ply_points(plain, kPoints);
    check_points(read_point_cloud(plain, kNamedAt).points, kPoints);
    const std::string plain_bytes = read_bytes(plain);
    CHECK(plain_bytes.find("format binary_little_endian 1.0\n") != std::string::npos);
    CHECK(plain_bytes.find("property uchar") == std::string::npos);
    CHECK_EQ(plain_bytes.size() - (plain_bytes.find("end_header\n") + 11), 3u * 12u);

    PlyVertexProperties extras;
    extras.size = {0.004f, 0.008f, 0.016f};
    extras.colour = {{{255, 0, 0}}, {{0, 255, 0}}, {{1, 2, 3}}};
    extras.level = {0, 1, 2};
    const fs::path cells = scratch() / "written" / "cells.ply";
    write_ply_points(cells, kPoints, extras);
    check_points(read_point_cloud(cells, kNamedAt).points, kPoints);
    const std::string bytes = read_bytes(cells);
    CHECK(bytes.find("property float x\nproperty float y\nproperty float z\nproperty float size\n"
                     "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar level\n"
                     "end_header\n") != std::string::npos);
    const std::size_t body = bytes.find("end_header\n") + 11;
    REQUIRE(bytes.size() == body + 3 * 20);
    // The second point's extras, little endian, right after its x y z.
    float size = 0;
    std::memcpy(&size, bytes.data() + body + 20 + 12, 4);
    CHECK_EQ(size, 0.008f);
    CHECK_EQ(static_cast<unsigned char>(bytes[body + 20 + 17]), 255u);
    CHECK_EQ(static_cast<unsigned char>(bytes[body + 20 + 19]), 1u);

    // Only some extras: level alone.
    PlyVertexProperties levels;
    levels.level = {3, 4, 5};
    write_ply_points(cells, kPoints, levels);  // replaces the file written above
    check_points(read_point_cloud(cells, kNamedAt).points, kPoints);
    CHECK(read_bytes(cells).find("property float size") == std::string::npos);

    write_ply_points(plain, {});
    CHECK(read_point_cloud(plain, kNamedAt).points.empty());

    // No temporary is left behind.
    std::size_t files = 0;
    for (const auto& entry : fs::directory_iterator(plain.parent_path())) {
        ++files;
        CHECK(entry.path().extension() == ".ply");
    }
    CHECK_EQ(files, 2u);
}

TEST_CASE(write_pcd_points_writes_what_pcl_writes_in_every_encoding) {
    const fs::path folder = scratch() / "written_pcd";
    fs::create_directories(folder);
    // Float points: F 4, and the very bytes of the test's own PCL layout (TestCloud).
    const PointCloud floats{kPoints, std::nullopt};
    const std::pair<PcdEncoding, const char*> encodings[] = {
        {PcdEncoding::ascii, "ascii"}, {PcdEncoding::binary, "binary"}, {PcdEncoding::binary_compressed, "binary_compressed"}};
    for (const auto& [encoding, name] : encodings) {
        const fs::path file = folder / (std::string("floats_") + name + ".pcd");
        write_pcd_points(file, floats, encoding);
        const PointCloud back = read_point_cloud(file, kNamedAt);
        check_same_bits(name, back.points, kPoints);
        REQUIRE(back.viewpoint.has_value());
        CHECK(back.viewpoint->isApprox(Pose::Identity()));
        const std::string bytes = read_bytes(file);
        CHECK(bytes.find("\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\n") != std::string::npos);
        if (encoding == PcdEncoding::binary) CHECK(bytes == float_cloud(kPoints).binary());
        if (encoding == PcdEncoding::binary_compressed) CHECK(bytes == float_cloud(kPoints).compressed());
        if (encoding == PcdEncoding::ascii) CHECK(bytes.find("DATA ascii\n0.5 -1.25 3\n1024.75 0 -0.001953125\n") != std::string::npos);
    }
    // Doubles that no float holds: F 8, exact; the viewpoint kept.
    Pose viewpoint = Pose::Identity();
    viewpoint.linear() = Eigen::AngleAxisd(0.5, Vec3(0, 0, 1)).toRotationMatrix();
    viewpoint.translation() = Vec3(0.1, -2, 3.5);
    const PointCloud doubles{{{0.1, -2.7, 1.0 / 3.0}, {1e-300, 6.02214076e23, -0.0}, {1e300, 0, 0}}, viewpoint};
    for (const auto& [encoding, name] : encodings) {
        const fs::path file = folder / (std::string("doubles_") + name + ".pcd");
        write_pcd_points(file, doubles, encoding);
        const PointCloud back = read_point_cloud(file, kNamedAt);
        check_same_bits(name, back.points, doubles.points);
        REQUIRE(back.viewpoint.has_value());
        CHECK(back.viewpoint->isApprox(viewpoint, 1e-12));
        CHECK(read_bytes(file).find("\nSIZE 8 8 8\n") != std::string::npos);
    }
    // No points: PCL's empty body (compressed: sizes 0 and 0, no stream).
    for (const auto& [encoding, name] : encodings) {
        const fs::path file = folder / (std::string("empty_") + name + ".pcd");
        write_pcd_points(file, PointCloud{}, encoding);
        CHECK(read_point_cloud(file, kNamedAt).points.empty());
    }
    CHECK_EQ(read_bytes(folder / "empty_binary_compressed.pcd"), float_cloud({}).header("binary_compressed") +
                                                                     std::string(8, '\0'));
    CHECK_THROWS(std::invalid_argument,
                 write_pcd_points(folder / "nan.pcd", PointCloud{{Vec3(0, std::numeric_limits<double>::quiet_NaN(), 0)}, {}},
                                  PcdEncoding::binary));
    CHECK(!fs::exists(folder / "nan.pcd"));
}

TEST_CASE(write_pcd_points_round_trips_pcl_milk_through_every_encoding) {
    // PCL's compressed milk.pcd, written back in each encoding and read: the same points.
    const PointCloud milk = read_point_cloud(test_data() / "real" / "milk.pcd", kNamedAt);
    const fs::path folder = scratch() / "milk_round_trip";
    fs::create_directories(folder);
    for (const PcdEncoding encoding : {PcdEncoding::ascii, PcdEncoding::binary, PcdEncoding::binary_compressed}) {
        write_pcd_points(folder / "milk.pcd", milk, encoding);
        check_same_bits("milk", read_point_cloud(folder / "milk.pcd", kNamedAt).points, milk.points);
    }
    write_xyz_points(folder / "milk.xyz", milk.points);
    check_same_bits("milk.xyz", read_point_cloud(folder / "milk.xyz", kNamedAt).points, milk.points);
}

TEST_CASE(write_xyz_points_is_exact_and_refuses_non_finite_points) {
    const fs::path folder = scratch() / "written_xyz";
    fs::create_directories(folder);
    const std::vector<Vec3> precise{{0.1, -2.7, 1.0 / 3.0}, {1e-300, 6.02214076e23, -0.0}};
    write_xyz_points(folder / "precise.xyz", precise);
    check_same_bits("xyz", read_point_cloud(folder / "precise.xyz", kNamedAt).points, precise);
    CHECK_EQ(read_bytes(folder / "precise.xyz"), "0.1 -2.7 0.3333333333333333\n1e-300 6.02214076e+23 -0\n");
    CHECK_THROWS(std::invalid_argument,
                 write_xyz_points(folder / "inf.xyz", {Vec3(std::numeric_limits<double>::infinity(), 0, 0)}));
    CHECK(!fs::exists(folder / "inf.xyz"));
}

TEST_CASE(write_ply_points_refuses_bad_extras_and_cleans_up_on_failure) {
    const fs::path folder = scratch() / "refused";
    fs::create_directories(folder);
    PlyVertexProperties short_colour;
    short_colour.colour = {{{1, 2, 3}}};
    CHECK_THROWS(std::invalid_argument, write_ply_points(folder / "a.ply", kPoints, short_colour));
    PlyVertexProperties long_size;
    long_size.size = {1, 2, 3, 4};
    CHECK_THROWS(std::invalid_argument, write_ply_points(folder / "a.ply", kPoints, long_size));
    PlyVertexProperties short_level;
    short_level.level = {1};
    CHECK_THROWS(std::invalid_argument, write_ply_points(folder / "a.ply", kPoints, short_level));
    CHECK_THROWS(std::invalid_argument,
                 write_ply_points(folder / "a.ply", {Vec3(0, std::numeric_limits<double>::quiet_NaN(), 0)}));
    CHECK_THROWS(std::invalid_argument, write_ply_points(folder / "a.ply", {Vec3(1e39, 0, 0)}));
    CHECK_THROWS(std::runtime_error, write_ply_points(folder / "missing" / "a.ply", kPoints));
    // The rename fails over a non-empty folder: the temporary must go too.
    fs::create_directories(folder / "taken.ply" / "inside");
    CHECK_THROWS(std::runtime_error, write_ply_points(folder / "taken.ply", kPoints));
    std::size_t entries = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(folder)) ++entries;
    CHECK_EQ(entries, 1u);  // only taken.ply
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
