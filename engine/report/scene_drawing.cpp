#include "visaccess/report/scene_drawing.hpp"

#include <algorithm>
#include <cmath>

#include <cstdio>

namespace visaccess {

Rgb scene_colours::cell(std::size_t level) {
    // Apart from the target's gold, the verdicts' green, orange and red, and the points' colours.
    static constexpr Rgb by_level[] = {{70, 130, 200}, {60, 160, 170}, {95, 105, 135}, {125, 125, 90}, {110, 110, 110}};
    return by_level[std::min<std::size_t>(level, std::size(by_level) - 1)];
}

Rgb verdict_colour(const DirectionResult& d) {
    if (!d.evaluated) return scene_colours::not_evaluated;
    if (d.accessible) return scene_colours::accessible;
    return d.retrievable ? scene_colours::gripper_blocked : scene_colours::blocked;
}

double nice_length(double limit) {
    const double p = std::pow(10.0, std::floor(std::log10(limit)));
    for (double m : {5.0, 2.0, 1.0})
        if (m * p <= limit) return m * p;
    return p;
}

namespace {

// A cone (tip at z = height, base at z = 0) of `segments` sides, closed, outward-wound.
TriangleMesh make_cone(double radius, double height, int segments) {
    TriangleMesh m;
    const auto n = static_cast<std::uint32_t>(segments);
    for (std::uint32_t i = 0; i < n; ++i) {
        const double a = 2.0 * M_PI * i / n;
        m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), 0.0);
    }
    m.vertices.emplace_back(0, 0, height);
    m.vertices.emplace_back(0, 0, 0);
    for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t j = (i + 1) % n;
        m.triangles.push_back({i, j, n});
        m.triangles.push_back({j, i, n + 1});
    }
    return m;
}

// A pose taking z to the unit `axis` at `origin`.
Pose along(const Vec3& axis, const Vec3& origin) {
    Pose p = Pose::Identity();
    p.linear() = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), axis).toRotationMatrix();
    p.translation() = origin;
    return p;
}

// An arrow from `tail` to `tip`: a shaft and a head.
TriangleMesh make_arrow(const Vec3& tail, const Vec3& tip, double radius) {
    const Vec3 axis = (tip - tail).normalized();
    const double length = (tip - tail).norm(), head = std::min(0.35 * length, 6.0 * radius);
    TriangleMesh shaft = make_cylinder(radius, length - head, 16);
    TriangleMesh arrow = shaft.transformed(along(axis, tail + axis * (0.5 * (length - head))));
    arrow.append(make_cone(2.4 * radius, head, 16).transformed(along(axis, tip - axis * head)));
    return arrow;
}

void add_box_lines(SceneDrawing& d, const AlignedBox& box, Rgb colour) {
    const std::array<Vec3, 8> c = box.corners();
    // corners() orders by bits (x: 1, y: 2, z: 4): an edge joins corners one bit apart.
    for (int i = 0; i < 8; ++i)
        for (int bit : {1, 2, 4})
            if (!(i & bit)) d.lines.push_back({c[i], c[i | bit], colour});
}

// The capture's frustum: the pyramid from the sensor through its points' angular extent
// (the cloud's own frame, z forward as an optical frame), out to the farthest point.
void add_frustum(SceneDrawing& d, const CapturedCloud& cloud) {
    const Pose to_sensor = cloud.sensor.inverse();
    double lo_x = INFINITY, hi_x = -INFINITY, lo_y = INFINITY, hi_y = -INFINITY, far = 0;
    for (const Vec3& w : cloud.points) {
        const Vec3 p = to_sensor * w;
        if (!(p.z() > 0)) continue;
        lo_x = std::min(lo_x, p.x() / p.z()), hi_x = std::max(hi_x, p.x() / p.z());
        lo_y = std::min(lo_y, p.y() / p.z()), hi_y = std::max(hi_y, p.y() / p.z());
        far = std::max(far, p.z());
    }
    if (!(far > 0)) return;  // no point in front of the sensor: no frustum to show
    const Vec3 o = cloud.sensor.translation();
    const std::array<Vec3, 4> corners = {cloud.sensor * Vec3(lo_x * far, lo_y * far, far),
                                         cloud.sensor * Vec3(hi_x * far, lo_y * far, far),
                                         cloud.sensor * Vec3(hi_x * far, hi_y * far, far),
                                         cloud.sensor * Vec3(lo_x * far, hi_y * far, far)};
    for (int i = 0; i < 4; ++i) {
        d.lines.push_back({o, corners[i], scene_colours::frustum});
        d.lines.push_back({corners[i], corners[(i + 1) % 4], scene_colours::frustum});
    }
    d.labels.push_back({o, " sensor", scene_colours::frustum});
}

const AccessInstance* access_named(const Object& target, const std::string& name) {
    for (const AccessInstance& a : target.access)
        if (a.name == name) return &a;
    return nullptr;
}

}  // namespace

SceneDrawing draw_scene(const World& world, const AnalysisResult* result) {
    SceneDrawing d;
    const AlignedBox& ws = world.workspace;
    const double size = (ws.max - ws.min).norm();
    add_box_lines(d, ws, scene_colours::workspace);

    for (const TriangleMesh& p : world.planes) d.solids.push_back({"plane", p, scene_colours::plane});
    for (const TriangleMesh& o : world.obstacles) d.solids.push_back({"obstacle", o, scene_colours::obstacle});
    if (world.cells) {
        std::vector<TriangleMesh> by_level;
        for (const Cell& c : world.cells->cells) {
            if (by_level.size() <= c.level) by_level.resize(c.level + 1u);
            by_level[c.level].append(cell_mesh(c));
        }
        for (std::size_t level = 0; level < by_level.size(); ++level)
            if (!by_level[level].triangles.empty())
                d.solids.push_back({"cells level " + std::to_string(level), std::move(by_level[level]), scene_colours::cell(level)});
    }
    for (std::size_t i = 0; i < world.objects.size(); ++i)
        if (i != world.target) d.solids.push_back({"object", world.objects[i].world, scene_colours::object});
    const Object& target = world.target_object();
    d.solids.push_back({"target", target.world, scene_colours::target});

    if (world.captured_cloud) {
        const CapturedCloud& cloud = *world.captured_cloud;
        for (std::size_t i = 0; i < cloud.points.size(); ++i) {
            const CapturedPointRole role = cloud.roles[i];
            d.points.push_back({cloud.points[i], role == CapturedPointRole::plane    ? scene_colours::plane_point
                                                 : role == CapturedPointRole::object ? scene_colours::object_point
                                                                                      : scene_colours::obstacle_point});
        }
        add_frustum(d, cloud);
    }

    if (result) {
        // Arrows come toward the target along each access direction (the gripper's way in),
        // stopping short of its surface.
        const AlignedBox bounds = target.world.bounds();
        const double radius = 0.5 * (bounds.max - bounds.min).norm();
        const double length = std::clamp(1.2 * radius, 0.04, 0.25 * size);
        for (const DirectionResult& dir : result->directions) {
            const Vec3 tip = target.centre - dir.direction * (radius + 0.15 * length);
            const Vec3 tail = tip - dir.direction * length;
            d.solids.push_back({"arrow " + dir.name, make_arrow(tail, tip, 0.035 * length), verdict_colour(dir)});
            d.labels.push_back({tail - dir.direction * (0.06 * length), " " + dir.name, verdict_colour(dir)});
        }
        if (result->choice) {
            const DirectionResult& dir = result->directions[result->choice->direction];
            const GripperTrial& trial = dir.gripper[result->choice->trial];
            if (const AccessInstance* access = access_named(target, dir.name); access && trial.index < access->samples.size()) {
                const Vec3 at = trial.point - dir.direction * trial.stand_off.value_or(0.0);
                const Pose pose = gripper_pose(at, dir.direction, access->samples[trial.index].closing);
                d.solids.push_back({"gripper", world.gripper.mesh.transformed(pose), scene_colours::gripper});
            }
        }
    }

    // World axes at the origin where it is inside the workspace (else at its lowest corner),
    // hidden where a solid is in front; a scale bar along the workspace's front bottom edge,
    // over everything.
    const Vec3 origin = (ws.min.array() <= 0).all() && (ws.max.array() >= 0).all() ? Vec3::Zero() : ws.min;
    const double axis = nice_length(0.2 * (ws.max - ws.min).minCoeff() + 1e-12);
    const Rgb axis_colour[3] = {scene_colours::axis_x, scene_colours::axis_y, scene_colours::axis_z};
    const char* axis_name[3] = {" x", " y", " z"};
    for (int k = 0; k < 3; ++k) {
        const Vec3 end = origin + Vec3::Unit(k) * axis;
        d.lines.push_back({origin, end, axis_colour[k]});
        d.labels.push_back({end, axis_name[k], axis_colour[k]});
    }
    d.scale_bar = nice_length(0.3 * (ws.max.x() - ws.min.x()));
    const Vec3 a = ws.min, b = ws.min + Vec3::UnitX() * d.scale_bar, tick = Vec3::UnitZ() * (0.08 * d.scale_bar);
    d.lines.push_back({a, b, scene_colours::ink, true});
    d.lines.push_back({a, a + tick, scene_colours::ink, true});
    d.lines.push_back({b, b + tick, scene_colours::ink, true});
    const double cm = d.scale_bar * 100.0;
    char text[32];
    std::snprintf(text, sizeof text, cm >= 1 ? " %g cm" : " %g mm", cm >= 1 ? cm : cm * 10.0);
    d.labels.push_back({b, text, scene_colours::ink});
    return d;
}

}  // namespace visaccess
