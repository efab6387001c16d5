// read_point_cloud and the writers (engine/io/point_cloud.hpp): every format and
// variant gives back known points exactly, and every class of bad file is an InputError at
// the right file and line (or byte offset, in a binary body) saying what is wrong.
//
// Every cloud but PCL's own (data/real/, and its scene clouds) is written from here into a
// scratch folder, byte by byte, so each case shows the exact file it reads. Text files are
// raw strings whose first line is line 1.

#include <lzf.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <source_location>
#include <string>
#include <utility>
#include <vector>

#include "check.hpp"
#include "pcd_binary_twin.hpp"
#include "scratch_dir.hpp"
#include "visaccess/io/point_cloud.hpp"

using namespace visaccess;
namespace fs = std::filesystem;

namespace {

// A folder of its own for this run's files, removed at exit.
const fs::path& scratch() {
    static const visaccess::test::ScratchDir s("test_point_cloud");
    return s.dir;
}

fs::path write(const std::string& name, const std::string& bytes) {
    const fs::path path = scratch() / name;
    // A new file each time: ext4 flushes a file truncated and rewritten (auto_da_alloc), slowly.
    fs::remove(path);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw std::runtime_error("cannot write " + path.string());
    return path;
}

std::string read_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Binary bodies, value by value, in either byte order.
struct Bytes {
    std::string data;
    bool big_endian = false;

    template <typename T>
    Bytes& put(T value) {
        char raw[sizeof(T)];
        std::memcpy(raw, &value, sizeof(T));
        if (big_endian) std::reverse(raw, raw + sizeof(T));
        data.append(raw, sizeof(T));
        return *this;
    }
};

const SourceLocation kNamedAt{"scene.yaml", 12, 5};

// Points whose coordinates are exact in float, so every format can hold them exactly.
const std::vector<Vec3> kPoints{{0.5, -1.25, 3.0}, {1024.75, 0.0, -0.001953125}, {-7.5, 0.375, 100.0}};

void check_points(const std::vector<Vec3>& got, const std::vector<Vec3>& want,
                  std::source_location where = std::source_location::current()) {
    if (got.size() != want.size()) {
        test::fail(where.file_name(), static_cast<int>(where.line()),
                   "got " + std::to_string(got.size()) + " points, want " + std::to_string(want.size()));
        return;
    }
    for (std::size_t i = 0; i < got.size(); ++i)
        if (got[i] != want[i]) {
            std::ostringstream s;
            s << "point " << i << ": got " << got[i].transpose() << ", want " << want[i].transpose();
            test::fail(where.file_name(), static_cast<int>(where.line()), s.str());
        }
}

// The file must be refused with an InputError at `file`:`line` whose message holds each fragment.
InputError expect_error(const fs::path& file, std::size_t line, std::initializer_list<std::string> fragments,
                        std::source_location where = std::source_location::current()) {
    const auto at = [&](const std::string& what) {
        test::fail(where.file_name(), static_cast<int>(where.line()), what);
    };
    try {
        read_point_cloud(file, kNamedAt);
    } catch (const InputError& e) {
        if (e.where().file != file.string()) at("error in file '" + e.where().file + "', want '" + file.string() + "'");
        if (e.where().line != line)
            at("error at line " + std::to_string(e.where().line) + ", want " + std::to_string(line) + ": " + e.what());
        for (const std::string& fragment : fragments)
            if (e.message().find(fragment) == std::string::npos)
                at("message lacks '" + fragment + "': " + e.what());
        return e;
    }
    at("read_point_cloud(" + file.string() + ") did not throw");
    throw test::Abort{};
}

std::string vertex_header(const std::string& format, std::size_t n, const std::string& type = "float") {
    return "ply\nformat " + format + " 1.0\nelement vertex " + std::to_string(n) + "\nproperty " + type +
           " x\nproperty " + type + " y\nproperty " + type + " z\nend_header\n";
}

std::string float_body(const std::vector<Vec3>& points) {
    Bytes b;
    for (const Vec3& p : points) b.put(float(p.x())).put(float(p.y())).put(float(p.z()));
    return b.data;
}

}  // namespace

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
// PCD DATA binary_compressed, as PCL's PCDWriter::writeBinaryCompressed writes it. Each test
// cloud is written here both ways: as DATA binary (point by point) and compressed with
// liblzf's own lzf_compress (field by field, padding `_` left out, as PCL's writer does);
// the two must read the same points, bit for bit.

namespace {

// A field of a test cloud: its header entries and each point's bytes for it.
struct TestField {
    std::string name;
    std::size_t size = 4;
    char type = 'F';
    std::size_t count = 1;
    std::vector<std::string> values;  // one entry per point, size * count bytes
};

// A field of `points` values of type T: `value(i, k)` is point i's k-th value.
template <typename T, typename Value>
TestField field(const std::string& name, char type, std::size_t count, std::size_t points, Value value) {
    TestField f{name, sizeof(T), type, count, {}};
    for (std::size_t i = 0; i < points; ++i) {
        Bytes b;
        for (std::size_t k = 0; k < count; ++k) b.put(static_cast<T>(value(i, k)));
        f.values.push_back(b.data);
    }
    return f;
}

template <typename T>
TestField axis_field(const char* name, Eigen::Index axis, const std::vector<Vec3>& points) {
    return field<T>(name, 'F', 1, points.size(), [&](std::size_t i, std::size_t) { return points[i][axis]; });
}

std::string lzf_compressed(const std::string& raw) {
    // Room for lzf_compress's worst case, a little more than its input.
    std::string out(raw.size() + raw.size() / 16 + 64, '\0');
    const unsigned int n = lzf_compress(raw.data(), static_cast<unsigned int>(raw.size()), out.data(),
                                        static_cast<unsigned int>(out.size()));
    if (n == 0 && !raw.empty()) throw std::runtime_error("lzf_compress failed");
    out.resize(n);
    return out;
}

// PCL's compressed body: the stream's size and the uncompressed size (little-endian uint32),
// then the stream.
std::string compressed_body(const std::string& raw) {
    const std::string stream = lzf_compressed(raw);
    Bytes b;
    b.put(static_cast<std::uint32_t>(stream.size())).put(static_cast<std::uint32_t>(raw.size()));
    return b.data + stream;
}

struct TestCloud {
    std::vector<TestField> fields;
    std::size_t width = 0;
    std::size_t height = 1;

    std::string header(const std::string& data) const {
        std::string names, sizes, types, counts;
        // Appended piece by piece, not " " + ...: GCC 12 warns falsely (-Wrestrict) on that.
        for (const TestField& f : fields) {
            names += ' ';
            names += f.name;
            sizes += ' ';
            sizes += std::to_string(f.size);
            types += ' ';
            types += f.type;
            counts += ' ';
            counts += std::to_string(f.count);
        }
        return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS" + names + "\nSIZE" + sizes +
               "\nTYPE" + types + "\nCOUNT" + counts + "\nWIDTH " + std::to_string(width) + "\nHEIGHT " +
               std::to_string(height) + "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(width * height) +
               "\nDATA " + data + "\n";
    }
    std::string binary() const {
        std::string out = header("binary");
        for (std::size_t i = 0; i < width * height; ++i)
            for (const TestField& f : fields) out += f.values[i];
        return out;
    }
    // What binary_compressed compresses: each field's column in turn, `_` left out.
    std::string columns() const {
        std::string out;
        for (const TestField& f : fields)
            if (f.name != "_")
                for (const std::string& v : f.values) out += v;
        return out;
    }
    std::string compressed() const { return header("binary_compressed") + compressed_body(columns()); }
};

TestCloud float_cloud(const std::vector<Vec3>& points) {
    return {{axis_field<float>("x", 0, points), axis_field<float>("y", 1, points), axis_field<float>("z", 2, points)},
            points.size(), 1};
}

// x double, y float, z double, among fields of every other type, size and count; 3 points.
TestCloud mixed_cloud() {
    const std::size_t n = kPoints.size();
    TestCloud c;
    c.width = n;
    c.fields = {field<std::uint32_t>("rgb", 'U', 1, n, [](std::size_t i, std::size_t) { return 0xff000000u + i; }),
                axis_field<double>("x", 0, kPoints),
                field<std::int16_t>("label", 'I', 1, n, [](std::size_t i, std::size_t) { return -42 + int(i); }),
                axis_field<float>("y", 1, kPoints),
                field<float>("normal", 'F', 3, n, [](std::size_t i, std::size_t k) { return 0.5 * double(i + k); }),
                axis_field<double>("z", 2, kPoints),
                field<std::uint8_t>("histogram", 'U', 33, n, [](std::size_t i, std::size_t k) { return (i * 33 + k) % 256; }),
                field<std::int64_t>("id", 'I', 1, n, [](std::size_t i, std::size_t) { return -(std::int64_t{1} << 40) + std::int64_t(i); }),
                field<std::uint64_t>("stamp", 'U', 1, n, [](std::size_t i, std::size_t) { return (std::uint64_t{1} << 63) + i; }),
                field<std::int8_t>("tag", 'I', 2, n, [](std::size_t i, std::size_t k) { return int(i) - int(k); })};
    return c;
}

// Bit for bit: -0.0 is not 0.0 here.
void check_same_bits(const std::string& what, const std::vector<Vec3>& got, const std::vector<Vec3>& want,
                     std::source_location where = std::source_location::current()) {
    const auto fail = [&](const std::string& message) {
        test::fail(where.file_name(), static_cast<int>(where.line()), what + ": " + message);
    };
    if (got.size() != want.size()) {
        fail("got " + std::to_string(got.size()) + " points, want " + std::to_string(want.size()));
        return;
    }
    for (std::size_t i = 0; i < got.size(); ++i)
        for (Eigen::Index axis = 0; axis < 3; ++axis)
            if (std::bit_cast<std::uint64_t>(got[i][axis]) != std::bit_cast<std::uint64_t>(want[i][axis])) {
                std::ostringstream s;
                s << "point " << i << ": got " << got[i].transpose() << ", want " << want[i].transpose();
                fail(s.str());
                return;
            }
}

// The finite points of a twin whose fields begin with x y z as F 4 (milk.pcd, the scene
// clouds), counted by the test itself.
std::size_t finite_points(const test::PcdBinaryTwin& twin) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < twin.points; ++i) {
        float xyz[3];
        std::memcpy(xyz, twin.file.data() + twin.body + i * twin.record, sizeof xyz);
        n += std::isfinite(xyz[0]) && std::isfinite(xyz[1]) && std::isfinite(xyz[2]);
    }
    return n;
}

fs::path test_data() {
    // ctest sets VISACCESS_TEST_DATA; run by hand, the data lies beside this source file.
    if (const char* d = std::getenv("VISACCESS_TEST_DATA")) return d;
    return fs::path(__FILE__).parent_path() / "data";
}

Vec3 float_point(float x, float y, float z) { return {double(x), double(y), double(z)}; }

}  // namespace

TEST_CASE(pcd_binary_compressed_reads_the_points_of_its_binary_twin_bit_for_bit) {
    const auto both_ways = [&](const std::string& what, const TestCloud& cloud, const std::vector<Vec3>& want) {
        const PointCloud binary = read_point_cloud(write(what + "_binary.pcd", cloud.binary()), kNamedAt);
        const PointCloud compressed = read_point_cloud(write(what + "_compressed.pcd", cloud.compressed()), kNamedAt);
        check_same_bits(what + " (binary)", binary.points, want);
        check_same_bits(what + " (compressed)", compressed.points, binary.points);
        CHECK(compressed.viewpoint && compressed.viewpoint->isApprox(Pose::Identity()));
    };
    both_ways("float", float_cloud(kPoints), kPoints);

    const std::vector<Vec3> precise{{0.1, -2.7, 1.0 / 3.0}, {1e-300, 6.02214076e23, -0.0}};
    both_ways("double",
              {{axis_field<double>("x", 0, precise), axis_field<double>("y", 1, precise),
                axis_field<double>("z", 2, precise)},
               precise.size(), 1},
              precise);

    both_ways("mixed", mixed_cloud(), kPoints);

    // PCL's padding: in a binary point, not in a compressed column (its header still names it).
    TestCloud padded = float_cloud(kPoints);
    padded.fields.insert(padded.fields.begin() + 1,
                         field<std::uint8_t>("_", 'U', 3, 3, [](std::size_t, std::size_t) { return 0xab; }));
    padded.fields.push_back(field<std::uint8_t>("_", 'U', 4, 3, [](std::size_t, std::size_t) { return 0xcd; }));
    both_ways("padded", padded, kPoints);
    CHECK_EQ(padded.columns().size(), 3u * 12u);

    // Organised, 3 x 2, with pixels without a return (all NaN, one NaN, an infinity) and rgba.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const std::vector<Vec3> pixels{{nan, nan, nan}, kPoints[0], {1, nan, 2}, kPoints[1], {inf, 0, 0}, kPoints[2]};
    TestCloud organised = float_cloud(pixels);
    organised.width = 3;
    organised.height = 2;
    organised.fields.push_back(field<std::uint32_t>("rgba", 'U', 1, 6, [](std::size_t i, std::size_t) { return 0xff102030u + i; }));
    both_ways("organised", organised, kPoints);

    // Large enough for LZF's back-references to matter: 64 x 40, every seventh pixel empty.
    std::vector<Vec3> grid, finite;
    for (std::size_t i = 0; i < 64 * 40; ++i) {
        const Vec3 p = i % 7 == 3 ? Vec3(nan, nan, nan)
                                  : Vec3(double(i % 64) * 0.125, double(i / 64) * 0.25, 1.5 + double(i % 5) * 0.0625);
        grid.push_back(p);
        if (p.allFinite()) finite.push_back(p);
    }
    TestCloud scan = float_cloud(grid);
    scan.width = 64;
    scan.height = 40;
    const std::string scan_bytes = scan.compressed();
    CHECK(scan_bytes.size() - scan.header("binary_compressed").size() < scan.columns().size() / 2);  // it compressed
    both_ways("grid", scan, finite);
}

TEST_CASE(pcd_binary_compressed_milk_from_pcl_reads_13704_points) {
    // engine/tests/data/real/README.md: PCL's test/milk.pcd, unorganised, x y z.
    const fs::path file = test_data() / "real" / "milk.pcd";
    const PointCloud cloud = read_point_cloud(file, kNamedAt);
    REQUIRE(cloud.points.size() == 13704u);
    CHECK(cloud.points[0] == float_point(-0.131607607f, -0.2095429f, 0.772000015f));
    CHECK(cloud.points[6852] == float_point(-0.0532142892f, -0.251881003f, 0.745000124f));
    CHECK(cloud.points[13703] == float_point(0.01380667f, -0.188206702f, 0.763000011f));
    REQUIRE(cloud.viewpoint.has_value());
    CHECK(cloud.viewpoint->isApprox(Pose::Identity()));
    const test::PcdBinaryTwin twin = test::pcd_binary_twin(read_bytes(file));
    CHECK_EQ(finite_points(twin), 13704u);
    check_same_bits("milk.pcd", cloud.points, read_point_cloud(write("milk_binary.pcd", twin.file), kNamedAt).points);
}

TEST_CASE(pcd_binary_compressed_pcl_scene_clouds_read_their_finite_points) {
    // PCL's two organised 640 x 480 scenes (x y z rgba), to be shipped in scenes/real/clouds/;
    // VISACCESS_REAL_CLOUDS names another folder that holds them.
    const char* env = std::getenv("VISACCESS_REAL_CLOUDS");
    const fs::path folder = env ? fs::path(env) : fs::path(VISACCESS_SCENES) / "real" / "clouds";
    struct Scene {
        const char* file;
        std::size_t finite;
        Vec3 first, last;
    };
    const Scene scenes[] = {
        {"milk_cartoon_all_small_clorox.pcd", 241407, float_point(0.965645671f, -0.848022878f, 1.99199998f),
         float_point(0.273725688f, 0.219668597f, 0.515999973f)},
        {"table_scene_mug_stereo_textured.pcd", 209280, float_point(-0.381909996f, -0.448199987f, 2.02579999f),
         float_point(0.225370005f, 0.17904f, 0.70292002f)}};
    for (const Scene& scene : scenes)
        if (!fs::exists(folder / scene.file)) SKIP((folder / scene.file).string() + " is not there");
    const auto ms = [](auto d) { return std::chrono::duration<double, std::milli>(d).count(); };
    for (const Scene& scene : scenes) {
        const fs::path file = folder / scene.file;
        const PointCloud cloud = read_point_cloud(file, kNamedAt);
        const test::PcdBinaryTwin twin = test::pcd_binary_twin(read_bytes(file));
        CHECK_EQ(finite_points(twin), scene.finite);
        REQUIRE(cloud.points.size() == scene.finite);
        CHECK(cloud.points.front() == scene.first);
        CHECK(cloud.points.back() == scene.last);
        const fs::path binary = write(std::string("binary_") + scene.file, twin.file);
        check_same_bits(scene.file, cloud.points, read_point_cloud(binary, kNamedAt).points);

        // Load times, printed, not asserted (machines differ): the median of 15 loads of each.
        const auto median_ms = [&](const fs::path& path) {
            std::vector<double> times;
            for (int run = 0; run < 15; ++run) {
                const auto t0 = std::chrono::steady_clock::now();
                CHECK_EQ(read_point_cloud(path, kNamedAt).points.size(), scene.finite);
                times.push_back(ms(std::chrono::steady_clock::now() - t0));
            }
            std::sort(times.begin(), times.end());
            return times[7];
        };
        const double compressed_ms = median_ms(file);
        const double binary_ms = median_ms(binary);
        std::printf("  %s: binary_compressed (%zu bytes) read in %.2f ms, as binary (%zu bytes) in %.2f ms "
                    "(medians of 15)\n",
                    scene.file, static_cast<std::size_t>(fs::file_size(file)), compressed_ms, twin.file.size(),
                    binary_ms);
    }
}

TEST_CASE(pcd_binary_compressed_bad_bodies_are_errors_at_their_byte_offset) {
    const TestCloud cloud = float_cloud(kPoints);  // 3 points of 12 bytes: 36 uncompressed
    const std::string header = cloud.header("binary_compressed");
    const std::string sizes_at = std::to_string(header.size());
    const std::string uncompressed_at = std::to_string(header.size() + 4);
    const std::string stream_at = std::to_string(header.size() + 8);
    const std::string stream = lzf_compressed(cloud.columns());
    const auto body = [](std::uint32_t compressed, std::uint32_t uncompressed, const std::string& bytes) {
        Bytes b;
        b.put(compressed).put(uncompressed);
        return b.data + bytes;
    };

    expect_error(write("no_sizes.pcd", header), 0,
                 {"truncated", "needs 8 bytes", "from byte offset " + sizes_at + ", the file has 0"});
    expect_error(write("short_sizes.pcd", header + std::string("\x05\0\0\0\x24", 5)), 0,
                 {"from byte offset " + sizes_at + ", the file has 5"});
    expect_error(write("long_stream.pcd", header + body(1000, 36, stream)), 0,
                 {"truncated", "the compressed size at byte offset " + sizes_at + " is 1000 bytes",
                  "the file has " + std::to_string(stream.size()) + " bytes from byte offset " + stream_at});
    expect_error(write("wrong_size.pcd", header + body(std::uint32_t(stream.size()), 35, stream)), 0,
                 {"the uncompressed size at byte offset " + uncompressed_at + " is 35 bytes",
                  "3 points of 12 bytes (the fields but '_') take 36"});
    expect_error(write("zero_size.pcd", header + body(std::uint32_t(stream.size()), 0, stream)), 0,
                 {"uncompressed size at byte offset " + uncompressed_at + " is 0 bytes", "take 36"});
    expect_error(write("empty_stream.pcd", header + body(0, 36, "")), 0,
                 {"the LZF stream of 0 bytes at byte offset " + stream_at + " cannot decompress to the 36 bytes",
                  "88-fold"});
    // A back-reference before the first byte: lzf_decompress returns 0 (EINVAL).
    expect_error(write("corrupt_stream.pcd", header + body(2, 36, std::string("\x20\x00", 2))), 0,
                 {"the LZF stream of 2 bytes at byte offset " + stream_at + " is corrupt"});
    // Valid streams of the wrong length: two points' columns, and four points'.
    const std::string short_stream = lzf_compressed(cloud.columns().substr(0, 24));
    expect_error(write("short_stream.pcd", header + body(std::uint32_t(short_stream.size()), 36, short_stream)), 0,
                 {"byte offset " + stream_at + " decompresses to 24 bytes, not the 36 bytes of the uncompressed size"});
    const std::string long_stream = lzf_compressed(cloud.columns() + cloud.columns().substr(0, 12));
    expect_error(write("longer_stream.pcd", header + body(std::uint32_t(long_stream.size()), 36, long_stream)), 0,
                 {"byte offset " + stream_at + " decompresses to more than the 36 bytes"});

    // y of point 1 is NaN: y's column starts after 3 x values, point 1's y 4 bytes into it.
    const std::vector<Vec3> nan_y{kPoints[0], {1, std::numeric_limits<double>::quiet_NaN(), 3}, kPoints[2]};
    expect_error(write("unorganised_nan.pcd", float_cloud(nan_y).compressed()), 0,
                 {"point 1 has a non-finite coordinate (in an unorganised cloud, HEIGHT 1): its y is at byte "
                  "offset 16 of the data decompressed from byte offset " + stream_at});

    // Sizes no file can back: refused before anything of that size is allocated.
    const std::string forty_million = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 40000000\nHEIGHT 1\n"
                                      "POINTS 40000000\nDATA binary_compressed\n";
    expect_error(write("forty_million_compressed.pcd", forty_million + body(100, 480000000, std::string(100, '\0'))),
                 0, {"the LZF stream of 100 bytes", "cannot decompress to the 480000000 bytes"});
    expect_error(write("beyond_uint32.pcd", "FIELDS x y z h\nSIZE 4 4 4 1\nTYPE F F F U\nCOUNT 1 1 1 4294967296\n"
                                            "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA binary_compressed\n" +
                                                body(0, 0, "")),
                 0, {"2 points of 4294967308 bytes", "take more than the 4294967295 bytes it can hold"});

    // No points: PCL writes sizes 0 and 0, and no stream.
    TestCloud none = float_cloud({});
    const std::string none_header = none.header("binary_compressed");
    CHECK(read_point_cloud(write("none.pcd", none_header + body(0, 0, "")), kNamedAt).points.empty());
    expect_error(write("none_sized.pcd", none_header + body(0, 12, "")), 0,
                 {"is 12 bytes, but 0 points of 12 bytes (the fields but '_') take 0"});
    expect_error(write("none_no_sizes.pcd", none_header), 0, {"needs 8 bytes"});
}

TEST_CASE(pcd_binary_compressed_every_prefix_is_refused_and_bytes_after_the_stream_are_ignored) {
    TestCloud organised = mixed_cloud();
    const std::string bytes = organised.compressed();
    const std::size_t body = organised.header("binary_compressed").size();
    std::size_t refused = 0;
    for (std::size_t n = 0; n < bytes.size(); ++n) {
        try {
            read_point_cloud(write("prefix.pcd", bytes.substr(0, n)), kNamedAt);
            test::fail(__FILE__, __LINE__, "the prefix of " + std::to_string(n) + " bytes was read");
        } catch (const InputError&) {
            ++refused;
        }
    }
    CHECK_EQ(refused, bytes.size());

    // As PCL's reader, ours reads nothing after the stream: PCL's writer leaves zeros there.
    const std::vector<Vec3> want = read_point_cloud(write("whole.pcd", bytes), kNamedAt).points;
    check_points(want, kPoints);
    check_same_bits("zeros after", read_point_cloud(write("zeros_after.pcd", bytes + std::string(3901, '\0')), kNamedAt).points,
                    want);
    check_same_bits("text after", read_point_cloud(write("text_after.pcd", bytes + "\nanything\n"), kNamedAt).points, want);

    // Any byte of the body changed: read or refused with an InputError, nothing else.
    int read = 0, bad = 0;
    for (std::size_t i = body; i < bytes.size(); ++i)
        for (const char c : {'\0', '\xff', '\x20', '\x1f', '\x80'}) {
            std::string corrupt = bytes;
            corrupt[i] = c;
            try {
                read_point_cloud(write("corrupt.pcd", corrupt), kNamedAt);
                ++read;
            } catch (const InputError&) {
                ++bad;
            }
        }
    CHECK(read > 0);
    CHECK(bad > 0);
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
