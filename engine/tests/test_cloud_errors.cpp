// read_point_cloud on bad files: every class of bad file is an InputError at the right
// file and line (or byte offset, in a binary body) saying what is wrong, and every prefix
// and many corruptions of valid files are read or refused.
//
// Every cloud is written from here into a scratch folder, byte by byte, so each case shows
// the exact file it reads. Text files are raw strings whose first line is line 1.

#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "check.hpp"
#include "cloud_test_files.hpp"
#include "visaccess/io/point_cloud.hpp"

using namespace visaccess;
namespace fs = std::filesystem;
using namespace visaccess::test::clouds;

// ---------------------------------------------------------------------------------------
// Errors

TEST_CASE(unreadable_file_and_unknown_extension_are_errors_at_the_naming_key) {
    for (const fs::path& file : {scratch() / "absent.ply", scratch() / "cloud.obj", scratch() / "noextension"}) {
        try {
            read_point_cloud(file, kNamedAt);
            test::fail(__FILE__, __LINE__, file.string() + " did not throw");
        } catch (const InputError& e) {
            CHECK_EQ(e.where().file, kNamedAt.file);
            CHECK_EQ(e.where().line, kNamedAt.line);
            CHECK_EQ(e.where().column, kNamedAt.column);
            CHECK(e.message().find(file.string()) != std::string::npos);
        }
    }
    fs::create_directories(scratch() / "folder.pcd");
    try {
        read_point_cloud(scratch() / "folder.pcd", kNamedAt);
        test::fail(__FILE__, __LINE__, "a folder did not throw");
    } catch (const InputError& e) {
        CHECK_EQ(e.where().line, kNamedAt.line);
        CHECK(e.message().find("not a regular file") != std::string::npos);
    }
}

TEST_CASE(ply_truncated_binary_body_is_an_error_not_a_short_cloud) {
    const std::string header = vertex_header("binary_little_endian", 3);
    const std::string body = float_body(kPoints);
    const fs::path file = write("truncated.ply", header + body.substr(0, 30));
    expect_error(file, 0,
                 {"truncated", "expected 3 vertices of 12 bytes",
                  "file ends at byte offset " + std::to_string(header.size() + 30)});

    // Records with lists: the face that runs past the end is named with its byte offset.
    const std::string with_faces = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                                   "property float y\nproperty float z\nelement face 2\n"
                                   "property list uchar int vertex_indices\nend_header\n";
    Bytes faces;
    faces.put(std::uint8_t(3)).put(0).put(1).put(2).put(std::uint8_t(3)).put(0);
    const std::size_t second_face = with_faces.size() + body.size() + 13;
    expect_error(write("truncated_face.ply", with_faces + body + faces.data), 0,
                 {"truncated", "face 1 at byte offset " + std::to_string(second_face)});
}

TEST_CASE(ply_binary_non_finite_and_trailing_bytes_are_errors_with_byte_offsets) {
    const std::string header = vertex_header("binary_big_endian", 2);
    Bytes b;
    b.big_endian = true;
    b.put(1.0f).put(2.0f).put(3.0f).put(4.0f).put(std::numeric_limits<float>::infinity()).put(6.0f);
    expect_error(write("inf.ply", header + b.data), 0,
                 {"vertex 1", "byte offset " + std::to_string(header.size() + 12), "non-finite"});
    expect_error(write("trailing.ply", vertex_header("binary_little_endian", 3) + float_body(kPoints) + "\n"), 0,
                 {"1 unexpected bytes after the last element"});
}

TEST_CASE(ply_header_errors_name_the_line) {
    expect_error(write("missing_z.ply", R"(ply
format ascii 1.0
element vertex 1
property float x
property float y
end_header
1 2
)"),
                 3, {"no property z"});
    expect_error(write("no_end_header.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\n"),
                 4, {"no end_header"});
    expect_error(write("no_end_header_empty.ply", "ply\n"), 1, {"no end_header"});
    expect_error(write("not_ply.ply", "PLY\nformat ascii 1.0\n"), 1, {"not a PLY file"});
    expect_error(write("empty_file.ply", ""), 1, {"not a PLY file"});
    expect_error(write("int_x.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty int x\nproperty float y\n"
                                    "property float z\nend_header\n1 2 3\n"),
                 4, {"x must be a float or double"});
    const InputError bad_type = expect_error(
        write("bad_type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty quad y\nend_header\n"),
        5, {"unknown PLY type 'quad'"});
    CHECK_EQ(bad_type.where().column, 10u);
    expect_error(write("bad_format.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n"), 2,
                 {"unknown PLY format"});
    expect_error(write("float_count.ply", "ply\nformat ascii 1.0\nelement vertex 1\n"
                                          "property list float int n\nend_header\n"),
                 4, {"integer type"});
    expect_error(write("no_vertex.ply", "ply\nformat ascii 1.0\nelement face 0\nend_header\n"), 4,
                 {"no vertex element"});
    expect_error(write("twice_x.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float x\n"),
                 5, {"a second property 'x'"});
    expect_error(write("twice_vertex.ply", "ply\nformat ascii 1.0\nelement vertex 1\nelement vertex 1\nend_header\n"),
                 4, {"a second element 'vertex'"});
    expect_error(write("gibberish.ply", "ply\nformat ascii 1.0\nvertices 3\nend_header\n"), 3,
                 {"unknown PLY header keyword 'vertices'"});
}

TEST_CASE(ply_ascii_errors_name_line_and_column) {
    const std::string header = vertex_header("ascii", 3);  // 7 lines: the body starts at line 8
    const InputError bad = expect_error(write("bad_token.ply", header + "1 2 3\n0.5 abc 1\n1 2 3\n"), 9,
                                        {"bad number 'abc'", "'y'"});
    CHECK_EQ(bad.where().column, 5u);
    const InputError nan = expect_error(write("nan.ply", header + "1 2 3\n1 2 3\n1 2 -nan\n"), 10, {"non-finite z"});
    CHECK_EQ(nan.where().column, 5u);
    expect_error(write("huge_float.ply", header + "1e39 2 3\n1 2 3\n1 2 3\n"), 8, {"non-finite x"});
    expect_error(write("few_values.ply", header + "1 2 3\n1 2\n"), 9, {"too few values", "'z'"});
    const InputError many = expect_error(write("many_values.ply", header + "1 2 3 4\n"), 8, {"more values"});
    CHECK_EQ(many.where().column, 7u);
    expect_error(write("short_ascii.ply", header + "1 2 3\n1 2 3\n"), 10, {"truncated", "expected 3 vertex records"});
    expect_error(write("after_last.ply", header + "1 2 3\n1 2 3\n1 2 3\n\n1 2 3\n"), 12, {"after the last element"});
    expect_error(write("bad_list.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                       "property float z\nelement face 1\nproperty list uchar int v\nend_header\n"
                                       "1 2 3\n4 0 1 2\n"),
                 11, {"too few values"});
}

TEST_CASE(absurd_counts_are_refused_before_allocating) {
    // Over the limit: refused in the header, whatever the body.
    expect_error(write("four_billion.ply", vertex_header("binary_little_endian", 4000000000u) + std::string(1024, '\0')),
                 3, {"4000000000", "50000000"});
    // Under the limit but far beyond the file: refused before any vertex is allocated.
    expect_error(write("forty_million.ply", vertex_header("binary_little_endian", 40000000u) + std::string(1024, '\0')),
                 0, {"truncated", "expected 40000000 vertices of 12 bytes"});
    // Faces after the vertices claim four billion records of at least 5 bytes.
    expect_error(write("many_faces.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                                         "property float y\nproperty float z\nelement face 4000000000\n"
                                         "property list uchar int vertex_indices\nend_header\n" +
                                             float_body(kPoints) + std::string(100, '\0')),
                 0, {"truncated", "4000000000 'face' elements of at least 1 bytes"});
    expect_error(write("many_faces_ascii.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                                               "property float y\nproperty float z\nelement face 4000000000\n"
                                               "property list uchar int vertex_indices\nend_header\n1 2 3\n3 0 0 0\n"),
                 12, {"truncated", "expected 4000000000 face records"});
    expect_error(write("bad_count.ply", "ply\nformat ascii 1.0\nelement vertex 99999999999999999999999\nend_header\n"), 3,
                 {"bad element count"});
    expect_error(write("many.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 4000000000\nHEIGHT 1\n"
                                   "POINTS 4000000000\nDATA binary\n"),
                 6, {"50000000"});
    expect_error(write("forty_million.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 40000000\nHEIGHT 1\n"
                                            "POINTS 40000000\nDATA binary\n" + std::string(64, '\0')),
                 0, {"truncated", "expected 40000000 points of 12 bytes"});
    expect_error(write("huge_count.pcd", "FIELDS x y z n\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 99999999999\n"
                                         "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA binary\n"),
                 4, {"COUNT 99999999999"});
}

TEST_CASE(pcd_errors_name_the_line) {
    const std::string fields = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n";
    const InputError data = expect_error(
        write("unknown_data.pcd", fields + "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA binary_lzma\n" + std::string(20, 'x')),
        7, {"unknown DATA 'binary_lzma'", "binary_compressed"});
    CHECK_EQ(data.where().column, 6u);
    expect_error(write("mismatch.pcd", fields + "WIDTH 3\nHEIGHT 2\nPOINTS 5\nDATA ascii\n"), 6,
                 {"WIDTH 3 * HEIGHT 2 does not match POINTS 5"});
    expect_error(write("no_z.pcd", "FIELDS x y rgb\nSIZE 4 4 4\nTYPE F F U\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n"),
                 1, {"no field z"});
    expect_error(write("int_x.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE I F F\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n"),
                 3, {"x must be TYPE F"});
    expect_error(write("twice_y.pcd", "FIELDS x y y z\nSIZE 4 4 4 4\nTYPE F F F F\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n"),
                 1, {"a second field 'y'"});
    expect_error(write("arity.pcd", "FIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n"), 2,
                 {"SIZE has 2 values for 3 FIELDS"});
    expect_error(write("bad_size.pcd", "FIELDS x y z\nSIZE 4 2 4\nTYPE F F F\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n"),
                 2, {"cannot have SIZE 2"});
    expect_error(write("no_data.pcd", fields + "WIDTH 1\nHEIGHT 1\nPOINTS 1\n"), 6, {"no DATA line"});
    expect_error(write("no_height.pcd", fields + "WIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n"), 6, {"no HEIGHT line"});
    expect_error(write("unknown_key.pcd", "# comment\n" + fields + "COLOUR red\n"), 5, {"unknown PCD header line 'COLOUR'"});
    expect_error(write("viewpoint.pcd", fields + "WIDTH 1\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0\nPOINTS 1\nDATA ascii\n"), 6,
                 {"VIEWPOINT takes 7 values"});
    expect_error(write("unorganised_nan.pcd", fields + "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n1 2 3\n1 nan 3\n"), 9,
                 {"non-finite", "unorganised"});
    Bytes b;
    b.put(1.0f).put(2.0f).put(std::numeric_limits<float>::quiet_NaN());
    const std::string binary_header = fields + "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA binary\n";
    expect_error(write("unorganised_nan_binary.pcd", binary_header + b.data), 0,
                 {"byte offset " + std::to_string(binary_header.size()), "non-finite"});
    expect_error(write("short_binary.pcd", binary_header + "12345678"), 0,
                 {"truncated", "expected 1 points of 12 bytes", "file ends at byte offset"});
    expect_error(write("short_ascii.pcd", fields + "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n1 2 3\n"), 9,
                 {"truncated"});
    const InputError token =
        expect_error(write("bad_token.pcd", fields + "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3x\n"), 8,
                     {"bad number '3x'"});
    CHECK_EQ(token.where().column, 5u);
}

TEST_CASE(xyz_errors_name_line_and_column) {
    const InputError missing = expect_error(write("two.xyz", "# header\n1 2 3\n4 5\n"), 3, {"z is missing"});
    CHECK_EQ(missing.where().column, 4u);
    const InputError bad = expect_error(write("comma.xyz", "1,2,3\n"), 1, {"bad number '1,2,3'"});
    CHECK_EQ(bad.where().column, 1u);
    const InputError inf = expect_error(write("inf.xyz", "1 2 3\n\n 1 inf 3 7\n"), 3, {"non-finite y"});
    CHECK_EQ(inf.where().column, 4u);
}

// ---------------------------------------------------------------------------------------
// Hostile input: every prefix and many corruptions of valid files are read or refused with
// an InputError (the sanitiser builds and the libFuzzer harness cover far more).

TEST_CASE(every_prefix_and_byte_corruption_is_read_or_refused) {
    // The binary files (the first two) are whole only when every byte is there: each of their
    // strict prefixes must be refused. A text file's prefix may be a valid shorter file.
    std::vector<std::pair<std::string, std::string>> files;
    {
        std::string header = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                             "property list uchar short w\nproperty float y\nproperty float z\nelement face 1\n"
                             "property list uchar int v\nend_header\n";
        Bytes b;
        for (const Vec3& p : kPoints) b.put(float(p.x())).put(std::uint8_t(1)).put(std::int16_t(5)).put(float(p.y())).put(float(p.z()));
        b.put(std::uint8_t(3)).put(0).put(1).put(2);
        files.emplace_back(".ply", header + b.data);
    }
    {
        Bytes b;
        for (const Vec3& p : kPoints) b.put(std::uint16_t(7)).put(p.z()).put(float(p.x())).put(float(p.y()));
        files.emplace_back(".pcd", "FIELDS l z x y\nSIZE 2 8 4 4\nTYPE U F F F\nWIDTH 3\nHEIGHT 1\n"
                                   "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA binary\n" + b.data);
    }
    files.emplace_back(".ply", vertex_header("ascii", 2) + "1 2 3\n4 5 6\n");
    files.emplace_back(".xyz", "# c\n1 2 3\n4 5 6 7\n");
    int read = 0, refused = 0;
    const auto attempt = [&](const std::string& ext, const std::string& bytes) {
        const fs::path file = write("hostile" + ext, bytes);
        try {
            read_point_cloud(file, kNamedAt);
            ++read;
            return true;
        } catch (const InputError&) {
            ++refused;
            return false;
        }
    };
    for (std::size_t f = 0; f < files.size(); ++f) {
        const auto& [ext, bytes] = files[f];
        for (std::size_t n = 0; n <= bytes.size(); ++n) {
            const bool was_read = attempt(ext, bytes.substr(0, n));
            if (f < 2 && was_read != (n == bytes.size()))
                test::fail(__FILE__, __LINE__, "binary " + ext + " prefix of " + std::to_string(n) + " of " +
                                                   std::to_string(bytes.size()) + " bytes: " + (was_read ? "read" : "refused"));
        }
        for (std::size_t i = 0; i < bytes.size(); ++i)
            for (const char c : {'\0', '\xff', '9', ' ', '\n'}) {
                std::string corrupt = bytes;
                corrupt[i] = c;
                attempt(ext, corrupt);
            }
    }
    CHECK(read > 0);
    CHECK(refused > 0);
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
