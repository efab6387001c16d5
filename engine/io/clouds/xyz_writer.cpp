#include "visaccess/io/point_cloud.hpp"

// write_xyz_points: "x y z" a line, exact (shortest round-trip decimals).

#include <string>

#include "atomic_file.hpp"
#include "cloud_writing.hpp"

namespace visaccess {

void write_xyz_points(const std::filesystem::path& file, const std::vector<Vec3>& points) {
    detail::require_finite("write_xyz_points", points);
    std::string text;
    text.reserve(points.size() * 30);
    for (const Vec3& p : points) {
        for (Eigen::Index axis = 0; axis < 3; ++axis) {
            if (axis > 0) text += ' ';
            detail::append_shortest(text, p[axis]);
        }
        text += '\n';
    }
    detail::AtomicFile out(file);
    out.write(text.data(), text.size());
    out.commit();
}

}  // namespace visaccess
