#pragma once
// For the PCD tests: clouds of test fields written as DATA binary (point by point) and as
// DATA binary_compressed, compressed with liblzf's own lzf_compress (field by field, padding
// `_` left out, as PCL's PCDWriter::writeBinaryCompressed does), and points compared bit
// for bit.
#include <lzf.h>

#include <bit>
#include <cstddef>
#include <cstdint>
#include <source_location>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "check.hpp"
#include "cloud_test_files.hpp"
#include "visaccess/core/mesh.hpp"

namespace visaccess::test::clouds {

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

inline std::string lzf_compressed(const std::string& raw) {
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
inline std::string compressed_body(const std::string& raw) {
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

inline TestCloud float_cloud(const std::vector<Vec3>& points) {
    return {{axis_field<float>("x", 0, points), axis_field<float>("y", 1, points), axis_field<float>("z", 2, points)},
            points.size(), 1};
}

// Bit for bit: -0.0 is not 0.0 here.
inline void check_same_bits(const std::string& what, const std::vector<Vec3>& got, const std::vector<Vec3>& want,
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

}  // namespace visaccess::test::clouds
