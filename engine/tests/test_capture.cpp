// The captured-scene pipeline of paper III (world/capture.hpp): planes by RANSAC on a
// synthetic table and wall with clutter, and the removal of recognised objects' points.
#include "visaccess/world/capture.hpp"


#include <Eigen/Geometry>
#include <chrono>
#include <cstdio>

#include "check.hpp"
#include "timing.hpp"
#include "visaccess/world/polygon.hpp"

using namespace visaccess;
using visaccess::test::best_of;
using visaccess::test::Timing;

namespace {


struct Lcg {
    std::uint64_t s;
    double next() {  // [0, 1)
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<double>(s >> 11) * 0x1.0p-53;
    }
    double in(double lo, double hi) { return lo + (hi - lo) * next(); }
};

constexpr double distance = 0.004;

// A table (z = 0, 0.8 m x 0.6 m, its 4 corners exact, noise within 0.4 * distance), a wall
// (x = 0.5, from z = 2 cm up) and clutter (a volume above the table, clear of both planes
// by more than `distance`), interleaved.
struct Scene {
    std::vector<Vec3> points;
    std::vector<Vec3> clutter;  // in cloud order
    std::size_t table = 0, wall = 0;
};

Scene make_scene(std::size_t table, std::size_t wall, std::size_t clutter, std::uint64_t seed = 7) {
    Scene s;
    Lcg g{seed};
    const double noise = 0.4 * distance;
    s.points = {{-0.4, -0.3, 0.0}, {0.4, -0.3, 0.0}, {0.4, 0.3, 0.0}, {-0.4, 0.3, 0.0}};
    s.table = 4;
    // A random interleaving with exact counts: each kind drawn in proportion to what is left.
    std::size_t left[3] = {table, wall, clutter};
    while (left[0] + left[1] + left[2] > 0) {
        const double pick = g.next() * static_cast<double>(left[0] + left[1] + left[2]);
        const int kind = pick < static_cast<double>(left[0]) ? 0 : pick < static_cast<double>(left[0] + left[1]) ? 1 : 2;
        --left[kind];
        if (kind == 0) {
            s.points.emplace_back(g.in(-0.4, 0.4), g.in(-0.3, 0.3), g.in(-noise, noise));
            ++s.table;
        } else if (kind == 1) {
            s.points.emplace_back(0.5 + g.in(-noise, noise), g.in(-0.3, 0.3), g.in(0.02, 0.5));
            ++s.wall;
        } else {
            s.points.emplace_back(g.in(-0.2, 0.1), g.in(-0.1, 0.1), g.in(0.03, 0.15));
            s.clutter.push_back(s.points.back());
        }
    }
    return s;
}

PlaneExtractionSettings settings(int max = 3, std::size_t min_points = 1000) {
    PlaneExtractionSettings s;
    s.max = max;
    s.distance = distance;
    s.min_points = min_points;
    s.sensor = Vec3(0, 0, 0.5);  // above the table, in front of the wall (x = 0.5)
    return s;
}

// The hull is right when every inlier projects inside it (or on it) and each vertex is a
// projected inlier; counter-clockwise about the normal; triangulable.
void check_hull(const ExtractedPlane& plane, const std::vector<Vec3>& inliers) {
    const auto& poly = plane.polygon;
    REQUIRE(poly.size() >= 3);
    Vec3 newell = Vec3::Zero();
    for (std::size_t i = 1; i + 1 < poly.size(); ++i) newell += (poly[i] - poly[0]).cross(poly[i + 1] - poly[0]);
    CHECK(newell.dot(plane.normal) > 0);
    for (const Vec3& v : poly) CHECK_NEAR(plane.normal.dot(v), plane.offset, 1e-12);
    std::size_t outside = 0;
    for (const Vec3& p : inliers) {
        const Vec3 q = p - (plane.normal.dot(p) - plane.offset) * plane.normal;
        for (std::size_t k = 0; k < poly.size(); ++k) {
            const Vec3& a = poly[k];
            const Vec3& b = poly[(k + 1) % poly.size()];
            if ((b - a).cross(q - a).dot(plane.normal) < -1e-6 * (b - a).norm()) {
                ++outside;
                break;
            }
        }
    }
    CHECK_EQ(outside, 0u);
    for (const Vec3& v : poly) {
        double nearest = INFINITY;
        for (const Vec3& p : inliers) {
            const Vec3 q = p - (plane.normal.dot(p) - plane.offset) * plane.normal;
            nearest = std::min(nearest, (q - v).norm());
        }
        CHECK(nearest < 1e-6);
    }
    const PolygonResult tri = triangulate_polygon(poly);
    CHECK(!tri.error.has_value());
    CHECK_EQ(tri.mesh.triangles.size(), poly.size() - 2);
}

bool same_planes(const std::vector<ExtractedPlane>& a, const std::vector<ExtractedPlane>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].normal != b[i].normal || a[i].offset != b[i].offset || a[i].inliers != b[i].inliers ||
            a[i].polygon != b[i].polygon)
            return false;
    return true;
}

std::vector<Vec3> table_points(const Scene& s) {
    std::vector<Vec3> out;
    for (const Vec3& p : s.points)
        if (p.z() < 0.01) out.push_back(p);
    return out;
}

std::vector<Vec3> wall_points(const Scene& s) {
    std::vector<Vec3> out;
    for (const Vec3& p : s.points)
        if (p.x() > 0.45) out.push_back(p);
    return out;
}

}  // namespace

TEST_CASE(table_and_wall_are_found_largest_first_and_clutter_remains) {
    const Scene scene = make_scene(20000, 8000, 2000);
    CHECK_EQ(scene.table, 20004u);
    CHECK_EQ(scene.wall, 8000u);
    std::vector<Vec3> points = scene.points;
    const auto planes = extract_planes(points, settings());
    REQUIRE(planes.size() == 2);  // the clutter has no plane of 1000 points
    const ExtractedPlane& table = planes[0];
    const ExtractedPlane& wall = planes[1];
    CHECK_EQ(table.inliers, 20004u);
    CHECK_EQ(wall.inliers, 8000u);
    // Each normal toward the sensor's side (formats.md). Table: +z, through z = 0.
    CHECK_MATRIX_NEAR(table.normal, Vec3::UnitZ(), 1e-3);
    CHECK_NEAR(table.normal.norm(), 1.0, 1e-12);
    CHECK_NEAR(table.offset, 0.0, 2e-4);
    // Wall x = 0.5, the sensor at x = 0: -x, offset -0.5, whatever sign its fit's tiny z has.
    CHECK_NEAR(wall.normal.x(), -1.0, 1e-6);
    CHECK_NEAR(wall.offset, -0.5, 2e-4);
    // The table's hull is its 4 corners, projected on the fitted plane (tens of micrometres
    // off z = 0 at 0.5 m from the centre, within the noise of the fit).
    REQUIRE(table.polygon.size() == 4);
    for (const Vec3& corner : {Vec3(-0.4, -0.3, 0), Vec3(0.4, -0.3, 0), Vec3(0.4, 0.3, 0), Vec3(-0.4, 0.3, 0)}) {
        bool found = false;
        for (const Vec3& v : table.polygon) found = found || (v - corner).norm() < 1e-4;
        CHECK(found);
    }
    check_hull(table, table_points(scene));
    check_hull(wall, wall_points(scene));
    const PolygonResult tri = triangulate_polygon(table.polygon);
    double area = 0.0;
    for (const auto& t : tri.mesh.triangles)
        area += 0.5 * (tri.mesh.vertices[t[1]] - tri.mesh.vertices[t[0]]).cross(tri.mesh.vertices[t[2]] - tri.mesh.vertices[t[0]]).norm();
    CHECK_NEAR(area, 0.48, 1e-5);
    // What is left is exactly the clutter, in its order.
    CHECK(points == scene.clutter);
}

TEST_CASE(a_plane_seen_from_below_points_down) {
    // The table's points seen by a sensor under it (a glass table, a ceiling): -z.
    const Scene scene = make_scene(20000, 8000, 2000);
    std::vector<Vec3> points = scene.points;
    PlaneExtractionSettings below = settings();
    below.sensor = Vec3(0, 0, -0.5);
    const auto planes = extract_planes(points, below);
    REQUIRE(!planes.empty());
    CHECK_MATRIX_NEAR(planes[0].normal, Vec3(-Vec3::UnitZ()), 1e-3);
    CHECK_NEAR(planes[0].offset, 0.0, 2e-4);
    CHECK(planes[0].normal.dot(below.sensor) > planes[0].offset);
}

TEST_CASE(min_points_stops_the_extraction) {
    const Scene scene = make_scene(20000, 8000, 2000);
    std::vector<Vec3> points = scene.points;
    const auto planes = extract_planes(points, settings(3, 10000));
    REQUIRE(planes.size() == 1);
    CHECK_EQ(planes[0].inliers, 20004u);
    CHECK_EQ(points.size(), 10000u);
    // Nothing at all when even the largest plane is too small.
    std::vector<Vec3> again = scene.points;
    CHECK(extract_planes(again, settings(3, 30000)).empty());
    CHECK(again == scene.points);
}

TEST_CASE(max_is_respected) {
    const Scene scene = make_scene(20000, 8000, 2000);
    std::vector<Vec3> points = scene.points;
    const auto one = extract_planes(points, settings(1));
    REQUIRE(one.size() == 1);
    CHECK_EQ(one[0].inliers, 20004u);
    CHECK_EQ(points.size(), 10000u);
    std::vector<Vec3> none = scene.points;
    CHECK(extract_planes(none, settings(0)).empty());
    CHECK_EQ(none.size(), scene.points.size());
}

TEST_CASE(the_same_cloud_gives_the_same_planes_bit_for_bit) {
    const Scene scene = make_scene(20000, 8000, 2000);
    std::vector<Vec3> a = scene.points, b = scene.points;
    const auto pa = extract_planes(a, settings());
    const auto pb = extract_planes(b, settings());
    CHECK(same_planes(pa, pb));
    CHECK(a == b);
    // A fixed hypothesis count and another seed give other draws but the same planes.
    PlaneExtractionSettings other = settings();
    other.seed = 12345;
    other.iterations = 200;
    std::vector<Vec3> c = scene.points;
    const auto pc = extract_planes(c, other);
    REQUIRE(pc.size() == 2);
    CHECK_EQ(pc[0].inliers, 20004u);
    CHECK_EQ(pc[1].inliers, 8000u);
    CHECK(c == scene.clutter);
}

TEST_CASE(a_small_cloud_is_scored_on_every_point) {
    // 500 table points and 100 clutter points: below the scoring sample, min_points 300.
    Lcg g{3};
    std::vector<Vec3> points;
    for (int i = 0; i < 500; ++i) points.emplace_back(g.in(-0.2, 0.2), g.in(-0.2, 0.2), g.in(-0.001, 0.001) + 0.1);
    for (int i = 0; i < 100; ++i) points.emplace_back(g.in(-0.2, 0.2), g.in(-0.2, 0.2), g.in(0.12, 0.3));
    const auto planes = extract_planes(points, settings(2, 300));
    REQUIRE(planes.size() == 1);
    CHECK_EQ(planes[0].inliers, 500u);
    CHECK_NEAR(planes[0].offset, 0.1, 1e-3);
    CHECK_EQ(points.size(), 100u);
    CHECK(!triangulate_polygon(planes[0].polygon).error.has_value());
    std::vector<Vec3> few = {{0, 0, 0}, {1, 0, 0}};
    CHECK(extract_planes(few, settings(2, 0)).empty());
}

TEST_CASE(timing_planes_300k_points) {
    // Printed, not asserted.
    const Scene scene = make_scene(180000, 100000, 20000);
    std::vector<ExtractedPlane> planes;
    std::vector<Vec3> points;
    const Timing t = best_of(5, [&] {
        points = scene.points;
        planes = extract_planes(points, settings(2, 5000));
    });
    std::printf("planes: %zu points, %zu planes: %.1f ms wall (user %.1f, system %.1f, %ld page faults), best of 5 "
                "(a copy of the cloud included)\n",
                scene.points.size(), planes.size(), t.wall_ms, t.user_ms, t.sys_ms, t.faults);
    REQUIRE(planes.size() == 2);
    CHECK_EQ(planes[0].inliers, 180004u);
    CHECK_EQ(planes[1].inliers, 100000u);
    CHECK(points == scene.clutter);
}

// ---------------------------------------------------------------------------------------
// Object points

namespace {

struct Probe {
    Vec3 p;
    bool removed;
};

// Runs the removal and checks both the count and the survivors, in order.
void check_removal(const std::vector<Probe>& probes, const std::vector<const TriangleMesh*>& meshes, double margin) {
    std::vector<Vec3> points, expected;
    std::size_t expected_removed = 0;
    for (const Probe& pr : probes) {
        points.push_back(pr.p);
        if (pr.removed) ++expected_removed;
        else expected.push_back(pr.p);
    }
    const std::size_t removed = remove_object_points(points, meshes, margin);
    CHECK_EQ(removed, expected_removed);
    CHECK_EQ(points.size(), expected.size());
    if (points != expected) {
        std::size_t shown = 0;
        for (const Probe& pr : probes) {
            const bool kept = std::find(points.begin(), points.end(), pr.p) != points.end();
            if (kept == pr.removed && shown++ < 10)
                std::fprintf(stderr, "  (%g, %g, %g): expected %s\n", pr.p.x(), pr.p.y(), pr.p.z(),
                             pr.removed ? "removed" : "kept");
        }
        CHECK(points == expected);
    }
}

double box_distance(const Vec3& p, const Vec3& lo, const Vec3& hi) {
    return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).norm();
}

}  // namespace

TEST_CASE(box_points_inside_and_within_the_margin_go) {
    const double m = 0.006;
    const Vec3 lo(0.45, -0.1, 0.0), hi(0.55, 0.1, 0.3);
    const TriangleMesh box = make_box(hi - lo, 0.5 * (lo + hi));
    const Vec3 c(0.55, 0.1, 0.3);  // a corner
    std::vector<Probe> probes = {
        {{0.5, 0.0, 0.15}, true},                        // centre
        {{0.55 + 0.5 * m, 0.0, 0.15}, true},             // within the margin of a face
        {{0.5, -0.1 - 0.9 * m, 0.2}, true},
        {{0.5, 0.05, 0.3 + 0.98 * m}, true},
        {{0.55 + 1.02 * m, 0.0, 0.15}, false},           // just beyond it
        {{0.5, 0.1 + 1.1 * m, 0.1}, false},
        {{0.5, 0.0, -1.02 * m}, false},
        {c + Vec3::Constant(0.5 * m), true},             // 0.87 m from the corner
        {c + Vec3::Constant(0.6 * m), false},            // 1.04 m: in the grown box, yet beyond
        {Vec3(0.55, 0.1, 0.15) + Vec3(0.7, 0.7, 0) * m, true},   // 0.99 m from an edge
        {Vec3(0.55, 0.1, 0.15) + Vec3(0.72, 0.72, 0) * m, false},  // 1.02 m
        {{2.0, 2.0, 2.0}, false},
    };
    // A grid through and around the box, coordinates on its face planes included.
    for (int i = 0; i <= 24; ++i)
        for (int j = 0; j <= 30; ++j)
            for (int k = 0; k <= 40; ++k) {
                const Vec3 p(0.38 + 0.01 * i, -0.15 + 0.01 * j, -0.05 + 0.01 * k);
                const bool inside = (p.array() > lo.array()).all() && (p.array() < hi.array()).all();
                const double d = box_distance(p, lo, hi);
                if (!inside && std::abs(d - m) < 1e-6) continue;  // too close to the threshold to say
                probes.push_back({p, inside || d <= m});
            }
    check_removal(probes, {&box}, m);
}

TEST_CASE(cylinder_points_inside_and_within_the_margin_go) {
    const double m = 0.006, r = 0.04, h = 0.2;
    const TriangleMesh local = make_cylinder(r, h, 64);
    Pose pose = Pose::Identity();
    pose.translate(Vec3(-0.3, 0.2, 0.1));
    pose.rotate(Eigen::AngleAxisd(1.2, Vec3(1, 0.5, 0.2).normalized()));
    const TriangleMesh cyl = local.transformed(pose);
    std::vector<Probe> probes;
    for (int a = 0; a < 24; ++a) {
        const double t = 2.0 * M_PI * (a + 0.25) / 24.0;
        const Vec3 dir(std::cos(t), std::sin(t), 0.0);
        for (const double z : {-0.09, 0.0, 0.09}) {
            probes.push_back({pose * (0.03 * dir + Vec3(0, 0, z)), true});     // inside
            probes.push_back({pose * (0.043 * dir + Vec3(0, 0, z)), true});    // within the margin of the side
            probes.push_back({pose * (0.0475 * dir + Vec3(0, 0, z)), false});  // beyond it
        }
        probes.push_back({pose * (0.042 * Vec3(std::cos(t), std::sin(t), 0) * std::sqrt(2.0)), false});  // in the grown box
    }
    probes.push_back({pose * Vec3(0, 0, 0), true});
    probes.push_back({pose * Vec3(0.01, 0, 0.1 + 0.8 * m), true});    // above the top cap, within
    probes.push_back({pose * Vec3(0.01, 0, 0.1 + 1.1 * m), false});   // beyond
    probes.push_back({pose * Vec3(0, 0.02, -0.1 - 0.98 * m), true});  // below the bottom cap
    probes.push_back({pose * Vec3(0, 0.02, -0.1 - 1.2 * m), false});
    probes.push_back({pose * Vec3(0, 0, 0.3), false});                // on the axis, far
    check_removal(probes, {&cyl}, m);
}

TEST_CASE(a_turned_box_agrees_with_its_own_frame) {
    // Random points about a box at a general pose, judged in the box's frame exactly.
    const double m = 0.005;
    const Vec3 half(0.06, 0.1, 0.035);
    Pose pose = Pose::Identity();
    pose.translate(Vec3(0.2, -0.1, 0.3));
    pose.rotate(Eigen::AngleAxisd(0.7, Vec3(0.3, -1.0, 0.4).normalized()));
    const TriangleMesh box = make_box(2 * half).transformed(pose);
    Lcg g{5};
    std::vector<Probe> probes;
    while (probes.size() < 20000) {
        const Vec3 local(g.in(-0.08, 0.08), g.in(-0.12, 0.12), g.in(-0.05, 0.05));
        const double d = box_distance(local, -half, half);
        const bool inside = (local.cwiseAbs().array() < half.array()).all();
        if (!inside && std::abs(d - m) < 1e-9) continue;
        probes.push_back({pose * local, inside || d <= m});
    }
    check_removal(probes, {&box}, m);
}

TEST_CASE(two_shells_several_objects_and_no_margin) {
    // One mesh of two disjoint boxes: a ray through both crosses 4 faces.
    TriangleMesh twin = make_box(Vec3(0.1, 0.1, 0.1), Vec3(0, 0, 0));
    twin.append(make_box(Vec3(0.1, 0.1, 0.1), Vec3(0.3, 0, 0)));
    const TriangleMesh cyl = make_cylinder(0.05, 0.1, 32).transformed(Pose(Eigen::Translation3d(0, 0.4, 0)));
    const std::vector<Probe> probes = {
        {{0.0, 0.0, 0.0}, true},   {{0.3, 0.01, -0.02}, true}, {{0.15, 0.0, 0.0}, false}, {{-0.2, 0.0, 0.0}, false},
        {{0.5, 0.0, 0.0}, false},  {{0.0, 0.4, 0.0}, true},    {{0.0, 0.46, 0.0}, false}, {{0.049, 0.049, 0.0}, true},
        {{0.051, 0.0, 0.0}, false}, {{0.0499, 0.0, 0.0}, true},
    };
    check_removal(probes, {&twin, &cyl}, 0.0);
    std::vector<Vec3> untouched = {{1, 2, 3}};
    CHECK_EQ(remove_object_points(untouched, {}, 0.01), 0u);
    CHECK_EQ(untouched.size(), 1u);
}

TEST_CASE(timing_object_points_300k) {
    Lcg g{11};
    std::vector<Vec3> cloud;
    for (int i = 0; i < 300000; ++i) cloud.emplace_back(g.in(-0.5, 0.5), g.in(-0.5, 0.5), g.in(0.0, 0.5));
    const TriangleMesh box = make_box(Vec3(0.19, 0.30, 0.07), Vec3(0.0, 0.0, 0.035));
    const TriangleMesh cyl = make_cylinder(0.04, 0.2, 64).transformed(Pose(Eigen::Translation3d(0.25, 0.1, 0.1)));
    std::vector<Vec3> points;
    std::size_t removed = 0;
    const Timing t = best_of(5, [&] {
        points = cloud;
        removed = remove_object_points(points, {&box, &cyl}, 0.006);
    });
    std::printf("objects: %zu points, %zu removed: %.1f ms wall (user %.1f, system %.1f), best of 5\n", cloud.size(),
                removed, t.wall_ms, t.user_ms, t.sys_ms);
    CHECK(removed > 0);
    CHECK_EQ(points.size() + removed, cloud.size());
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
