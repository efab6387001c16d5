#pragma once
// For the point-cloud tests (test_cloud_*.cpp, test_pcd_compressed.cpp): cloud files written
// byte by byte into a scratch folder, binary bodies value by value, the known points every
// format holds exactly, and the checks of the points read and of the errors refused.
#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <source_location>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "check.hpp"
#include "scratch_dir.hpp"
#include "visaccess/io/point_cloud.hpp"

namespace visaccess::test::clouds {

// A folder of its own for this run's files, removed at exit.
inline const std::filesystem::path& scratch() {
    static const visaccess::test::ScratchDir s("cloud_tests");
    return s.dir;
}

inline std::filesystem::path write(const std::string& name, const std::string& bytes) {
    const std::filesystem::path path = scratch() / name;
    // A new file each time: ext4 flushes a file truncated and rewritten (auto_da_alloc), slowly.
    std::filesystem::remove(path);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw std::runtime_error("cannot write " + path.string());
    return path;
}

inline std::string read_bytes(const std::filesystem::path& path) {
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

inline const SourceLocation kNamedAt{"scene.yaml", 12, 5};

// Points whose coordinates are exact in float, so every format can hold them exactly.
inline const std::vector<Vec3> kPoints{{0.5, -1.25, 3.0}, {1024.75, 0.0, -0.001953125}, {-7.5, 0.375, 100.0}};

inline void check_points(const std::vector<Vec3>& got, const std::vector<Vec3>& want,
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
inline InputError expect_error(const std::filesystem::path& file, std::size_t line, std::initializer_list<std::string> fragments,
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

inline std::string vertex_header(const std::string& format, std::size_t n, const std::string& type = "float") {
    return "ply\nformat " + format + " 1.0\nelement vertex " + std::to_string(n) + "\nproperty " + type +
           " x\nproperty " + type + " y\nproperty " + type + " z\nend_header\n";
}

inline std::string float_body(const std::vector<Vec3>& points) {
    Bytes b;
    for (const Vec3& p : points) b.put(float(p.x())).put(float(p.y())).put(float(p.z()));
    return b.data;
}

// The test data folder (engine/tests/data).
inline std::filesystem::path test_data() {
    // ctest sets VISACCESS_TEST_DATA; run by hand, the data lies beside this source file.
    if (const char* d = std::getenv("VISACCESS_TEST_DATA")) return d;
    return std::filesystem::path(__FILE__).parent_path() / "data";
}

}  // namespace visaccess::test::clouds
