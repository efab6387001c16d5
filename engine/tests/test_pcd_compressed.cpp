// read_point_cloud on PCD DATA binary_compressed, as PCL's PCDWriter::writeBinaryCompressed
// writes it: each test cloud written both ways (pcd_test_clouds.hpp) reads the same points,
// bit for bit; PCL's own clouds (data/real/, and its scene clouds) read their finite points;
// bad bodies are errors at their byte offset.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "check.hpp"
#include "cloud_test_files.hpp"
#include "pcd_binary_twin.hpp"
#include "pcd_test_clouds.hpp"
#include "visaccess/io/point_cloud.hpp"

using namespace visaccess;
namespace fs = std::filesystem;
using namespace visaccess::test::clouds;

namespace {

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

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
