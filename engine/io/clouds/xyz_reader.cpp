#include "cloud_formats.hpp"

// XYZ text: x y z first on each line, other columns, blank lines and # comments skipped.

#include <algorithm>
#include <array>
#include <string>
#include <string_view>

#include "cloud_common.hpp"
#include "cloud_text.hpp"

namespace visaccess::detail {

PointCloud read_xyz(const std::string& name, std::string_view bytes) {
    PointCloud cloud;
    // Each point takes at least "0 0 0\n": never reserve past what the file can hold.
    reserve_points(cloud.points, std::min<std::size_t>(bytes.size() / 6 + 1, kMaxPoints));
    LineReader lines(bytes, 0, 1);
    for (Line line; lines.next(line);) {
        Tokens tokens(line.text);
        Token first;
        if (!tokens.next(first) || first.text.front() == '#') continue;
        if (cloud.points.size() == kMaxPoints)
            fail_at(name, line.number, 1, "more than " + std::to_string(kMaxPoints) + " points; " + points_limit_text());
        Vec3 p;
        Token token = first;
        constexpr std::array<const char*, 3> kAxes{"x", "y", "z"};
        for (std::size_t axis = 0; axis < 3; ++axis) {
            if (axis > 0 && !tokens.next(token))
                fail_at(name, line.number, tokens.end_column(),
                        std::string("expected x y z, but ") + kAxes[axis] + " is missing");
            double value = 0;
            if (!parse_double(token.text, value))
                fail_at(name, line.number, token.column, std::string("bad number ") + shown(token.text) + " for " + kAxes[axis]);
            if (!std::isfinite(value))
                fail_at(name, line.number, token.column, std::string("non-finite ") + kAxes[axis] + " " + shown(token.text));
            p[static_cast<Eigen::Index>(axis)] = value;
        }
        cloud.points.push_back(p);
    }
    return cloud;
}

}  // namespace visaccess::detail
