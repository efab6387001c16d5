#include "pcd_header.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_set>
#include <utility>

#include "cloud_common.hpp"
#include "cloud_text.hpp"

namespace visaccess::detail {
namespace {

struct PcdKeyLine {
    std::vector<Token> values;
    std::size_t line = 0;  // 0: absent
};

}  // namespace

PcdHeader parse_pcd_header(const std::string& name, std::string_view bytes) {
    LineReader lines(bytes, 0, 1);
    PcdKeyLine version, fields, sizes, types, counts, width, height, points_line, viewpoint, data;
    const std::array<std::pair<std::string_view, PcdKeyLine*>, 10> keys{{{"VERSION", &version},
                                                                         {"FIELDS", &fields},
                                                                         {"SIZE", &sizes},
                                                                         {"TYPE", &types},
                                                                         {"COUNT", &counts},
                                                                         {"WIDTH", &width},
                                                                         {"HEIGHT", &height},
                                                                         {"POINTS", &points_line},
                                                                         {"VIEWPOINT", &viewpoint},
                                                                         {"DATA", &data}}};
    std::size_t last_line = 1;
    for (Line line; !data.line && lines.next(line);) {
        last_line = line.number;
        Tokens tokens(line.text);
        Token keyword;
        if (!tokens.next(keyword) || keyword.text.front() == '#') continue;
        const auto key = std::find_if(keys.begin(), keys.end(), [&](const auto& k) { return k.first == keyword.text; });
        if (key == keys.end()) fail_at(name, line.number, keyword.column, "unknown PCD header line " + shown(keyword.text));
        PcdKeyLine& entry = *key->second;
        if (entry.line) fail_at(name, line.number, keyword.column, "a second " + std::string(key->first) + " line");
        entry.line = line.number;
        for (Token t; tokens.next(t);) entry.values.push_back(t);
        if (entry.values.empty()) fail_at(name, line.number, keyword.column, std::string(key->first) + " has no value");
    }
    if (!data.line) fail_at(name, last_line, 1, "the PCD header has no DATA line");
    for (const auto& [key, entry] : keys)
        if (!entry->line && key != "VERSION" && key != "COUNT" && key != "VIEWPOINT")
            fail_at(name, data.line, 1, "the PCD header has no " + std::string(key) + " line");

    const auto unsigned_value = [&](const PcdKeyLine& entry, const Token& token, const char* what) {
        std::uint64_t v = 0;
        if (!parse_unsigned(token.text, v))
            fail_at(name, entry.line, token.column,
                    std::string("bad ") + what + " " + shown(token.text) + " (expected a non-negative integer)");
        return v;
    };
    const auto single_value = [&](const PcdKeyLine& entry, const char* key) {
        if (entry.values.size() != 1)
            fail_at(name, entry.line, entry.values[1].column, std::string(key) + " takes one value");
        return unsigned_value(entry, entry.values[0], key);
    };

    PcdHeader header;
    // Fields: SIZE, TYPE and COUNT give one value per field.
    std::vector<PcdField>& layout = header.fields;
    layout.resize(fields.values.size());
    const auto check_arity = [&](const PcdKeyLine& entry, const char* key) {
        if (entry.values.size() != layout.size())
            fail_at(name, entry.line, 1,
                    std::string(key) + " has " + std::to_string(entry.values.size()) + " values for " +
                        std::to_string(layout.size()) + " FIELDS");
    };
    check_arity(sizes, "SIZE");
    check_arity(types, "TYPE");
    if (counts.line) check_arity(counts, "COUNT");
    std::uint64_t& point_size = header.point_size;
    std::uint64_t& values_per_point = header.values_per_point;
    std::unordered_set<std::string> field_names;
    for (std::size_t f = 0; f < layout.size(); ++f) {
        PcdField& field = layout[f];
        field.name = std::string(fields.values[f].text);
        field.size = unsigned_value(sizes, sizes.values[f], "SIZE");
        const Token& type = types.values[f];
        if (type.text != "F" && type.text != "I" && type.text != "U")
            fail_at(name, types.line, type.column, "bad TYPE " + shown(type.text) + " (expected F, I or U)");
        field.type = type.text[0];
        const bool size_ok = field.type == 'F' ? (field.size == 4 || field.size == 8)
                                               : (field.size == 1 || field.size == 2 || field.size == 4 || field.size == 8);
        if (!size_ok)
            fail_at(name, sizes.line, sizes.values[f].column,
                    "field " + shown(field.name) + " of TYPE " + field.type + " cannot have SIZE " +
                        std::to_string(field.size));
        if (counts.line) {
            field.count = unsigned_value(counts, counts.values[f], "COUNT");
            // The cap keeps every sum below in 64 bits; no real field comes near it.
            if (field.count == 0 || field.count > (std::uint64_t{1} << 32))
                fail_at(name, counts.line, counts.values[f].column,
                        "field " + shown(field.name) + " has COUNT " + std::to_string(field.count) +
                            " (expected 1 to 2^32)");
        }
        if (field.name != "_" && !field_names.insert(field.name).second)  // PCL's padding fields may repeat
            fail_at(name, fields.line, fields.values[f].column, "a second field " + shown(field.name));
        point_size += field.size * field.count;
        values_per_point += field.count;
        if (point_size > (std::uint64_t{1} << 40))
            fail_at(name, counts.line ? counts.line : sizes.line, 1, "the fields add up to an absurd point size");
    }
    constexpr std::array<const char*, 3> kAxes{"x", "y", "z"};
    for (std::size_t axis = 0; axis < 3; ++axis) {
        std::uint64_t byte = 0, value = 0;
        std::size_t f = 0;
        for (; f < layout.size() && layout[f].name != kAxes[axis]; ++f) {
            byte += layout[f].size * layout[f].count;
            value += layout[f].count;
        }
        if (f == layout.size()) fail_at(name, fields.line, 1, std::string("the PCD has no field ") + kAxes[axis]);
        if (layout[f].type != 'F' || layout[f].count != 1)
            fail_at(name, types.line, types.values[f].column,
                    std::string("field ") + kAxes[axis] + " must be TYPE F with COUNT 1");
        header.xyz_field[axis] = f;
        header.xyz_byte[axis] = byte;
        header.xyz_value[axis] = value;
    }

    const std::uint64_t w = single_value(width, "WIDTH");
    const std::uint64_t h = single_value(height, "HEIGHT");
    const std::uint64_t n = single_value(points_line, "POINTS");
    if (n > kMaxPoints)
        fail_at(name, points_line.line, points_line.values[0].column,
                "POINTS " + std::to_string(n) + " is too many; " + points_limit_text());
    if ((h != 0 && w > n / h) || w * h != n)  // the first test keeps w * h from overflowing
        fail_at(name, points_line.line, points_line.values[0].column,
                "WIDTH " + std::to_string(w) + " * HEIGHT " + std::to_string(h) + " does not match POINTS " +
                    std::to_string(n));
    header.points = n;
    header.organised = h > 1;

    if (viewpoint.line) {
        if (viewpoint.values.size() != 7)
            fail_at(name, viewpoint.line, 1, "VIEWPOINT takes 7 values: tx ty tz qw qx qy qz");
        std::array<double, 7> v{};
        for (std::size_t i = 0; i < 7; ++i)
            if (!parse_double(viewpoint.values[i].text, v[i]) || !std::isfinite(v[i]))
                fail_at(name, viewpoint.line, viewpoint.values[i].column,
                        "bad VIEWPOINT value " + shown(viewpoint.values[i].text));
        Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);  // PCL's order: qw qx qy qz
        if (!(q.norm() > 1e-9)) fail_at(name, viewpoint.line, 1, "the VIEWPOINT rotation is a zero quaternion");
        q.normalize();
        Pose pose = Pose::Identity();
        pose.linear() = q.toRotationMatrix();
        pose.translation() = Vec3(v[0], v[1], v[2]);
        header.viewpoint = pose;
    }

    const std::string_view encoding = data.values[0].text;
    if (data.values.size() != 1) fail_at(name, data.line, data.values[1].column, "DATA takes one value");
    if (encoding == "ascii") header.data = PcdData::ascii;
    else if (encoding == "binary") header.data = PcdData::binary;
    else if (encoding == "binary_compressed") header.data = PcdData::binary_compressed;
    else
        fail_at(name, data.line, data.values[0].column,
                "unknown DATA " + shown(encoding) + " (expected ascii, binary or binary_compressed)");
    header.body_offset = lines.offset();
    header.body_line = lines.next_number();
    return header;
}

}  // namespace visaccess::detail
