#pragma once
// A PCL binary_compressed PCD re-encoded as DATA binary by its own decoding (liblzf), apart
// from the project's reader: the same header and fields, every point (NaNs kept), laid out
// point by point as PCL's binary writer does. For the tests that compare the reader's points
// with a twin's, and the bench that times the two encodings of one cloud. Throws
// std::runtime_error on a file it cannot re-encode.
#include <lzf.h>

#include <cstdint>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace visaccess::test {

struct PcdBinaryTwin {
    std::string file;         // the DATA binary PCD
    std::size_t body = 0;     // where its points start in `file`
    std::size_t points = 0;   // POINTS
    std::size_t record = 0;   // bytes a point
};

inline PcdBinaryTwin pcd_binary_twin(const std::string& compressed) {
    const std::string data_line = "DATA binary_compressed\n";
    const std::size_t at = compressed.find(data_line);
    if (at == std::string::npos) throw std::runtime_error("not a binary_compressed PCD");
    const std::string header = compressed.substr(0, at);
    // One header line's numbers (SIZE, COUNT, POINTS).
    const auto numbers = [&](const std::string& key) {
        const std::size_t line = header.find("\n" + key + " ");
        if (line == std::string::npos) throw std::runtime_error("the PCD header has no " + key + " line");
        std::istringstream words(header.substr(line + key.size() + 2, header.find('\n', line + 1) - line - key.size() - 2));
        std::vector<std::size_t> v;
        for (std::size_t x; words >> x;) v.push_back(x);
        return v;
    };
    const std::vector<std::size_t> size = numbers("SIZE"), count = numbers("COUNT");
    if (size.size() != count.size()) throw std::runtime_error("SIZE and COUNT differ in length");
    PcdBinaryTwin twin;
    twin.points = numbers("POINTS").at(0);
    for (std::size_t f = 0; f < size.size(); ++f) twin.record += size[f] * count[f];
    const std::size_t stream = at + data_line.size();
    if (compressed.size() < stream + 8) throw std::runtime_error("no stream sizes after DATA");
    std::uint32_t packed = 0, unpacked = 0;
    std::memcpy(&packed, compressed.data() + stream, 4);
    std::memcpy(&unpacked, compressed.data() + stream + 4, 4);
    if (unpacked != twin.points * twin.record) throw std::runtime_error("the uncompressed size is not POINTS records");
    std::string columns(unpacked, '\0');
    if (lzf_decompress(compressed.data() + stream + 8, packed, columns.data(), unpacked) != unpacked)
        throw std::runtime_error("the LZF stream does not decompress");
    twin.file = header + "DATA binary\n";
    twin.body = twin.file.size();
    twin.file.resize(twin.body + twin.points * twin.record);
    for (std::size_t f = 0, column = 0, offset = 0; f < size.size(); ++f) {  // field by field into records
        const std::size_t w = size[f] * count[f];
        for (std::size_t i = 0; i < twin.points; ++i)
            std::memcpy(&twin.file[twin.body + i * twin.record + offset], &columns[column + i * w], w);
        column += twin.points * w, offset += w;
    }
    return twin;
}

}  // namespace visaccess::test
