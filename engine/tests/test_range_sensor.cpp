// The simulated range sensor: pinhole geometry, occlusion, REP-103 frames, noise, limits.
#include "visaccess/oracle/raycast/range_sensor.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "check.hpp"
#include "visaccess/core/stopwatch.hpp"

using namespace visaccess;

namespace {

// A wall facing the camera: the face x = x0 of a slab reaching far to the sides.
TriangleMesh wall_at_x(double x0, double half = 20.0) { return make_box({0.1, 2 * half, 2 * half}, {x0 + 0.05, 0, 0}); }

// Looking along world +x from the origin at height 0.
RangeCamera camera_along_x(int width, int height, double fov = 60.0) {
    RangeCamera c;
    c.pose = look_at({0, 0, 0}, {1, 0, 0});
    c.width = width;
    c.height = height;
    c.fov_deg = fov;
    return c;
}

double focal(const RangeCamera& c) { return 0.5 * c.width / std::tan(0.5 * c.fov_deg * std::numbers::pi / 180.0); }

}  // namespace

TEST_CASE(wall_at_known_depth_follows_the_pinhole_model) {
    const TriangleMesh wall = wall_at_x(2.0);
    const RangeCamera c = camera_along_x(64, 48);
    const std::vector<Vec3> cloud = simulate_range_capture({&wall}, c);
    REQUIRE(cloud.size() == std::size_t(64 * 48));  // the wall fills the view
    const double f = focal(c);
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        const int u = int(i % 64), v = int(i / 64);  // every pixel hits: row-major order
        const Vec3& p = cloud[i];
        CHECK_NEAR(p.z(), 2.0, 1e-5);
        CHECK_NEAR(p.x() / p.z(), (u + 0.5 - 32.0) / f, 1e-6);
        CHECK_NEAR(p.y() / p.z(), (v + 0.5 - 24.0) / f, 1e-6);
    }
}

TEST_CASE(two_by_two_image_order_and_signs) {
    // fov 90, width 2: focal length 1 pixel, pixel centres at +-0.5 in normalised coordinates.
    RangeCamera c;  // identity pose: optical z is world z
    c.width = 2;
    c.height = 2;
    c.fov_deg = 90.0;
    const TriangleMesh wall = make_box({10, 10, 0.1}, {0, 0, 1.05});
    const std::vector<Vec3> cloud = simulate_range_capture({&wall}, c);
    REQUIRE(cloud.size() == 4u);
    const Vec3 expected[4] = {{-0.5, -0.5, 1}, {0.5, -0.5, 1}, {-0.5, 0.5, 1}, {0.5, 0.5, 1}};
    for (int i = 0; i < 4; ++i) CHECK_MATRIX_NEAR(cloud[i], expected[i], 1e-6);
}

TEST_CASE(tilted_camera_points_lie_on_the_wall_in_the_world) {
    const TriangleMesh wall = wall_at_x(3.0);
    RangeCamera c = camera_along_x(80, 60);
    c.pose = look_at({0.2, -0.4, 1.0}, {3.0, 1.0, 0.3});
    c.max_range = 100.0;
    const std::vector<Vec3> cloud = simulate_range_capture({&wall}, c);
    REQUIRE(cloud.size() == std::size_t(80 * 60));
    for (const Vec3& p : cloud) CHECK_NEAR((c.pose * p).x(), 3.0, 1e-5);
}

TEST_CASE(both_faces_are_seen_from_inside_a_box) {
    const TriangleMesh room = make_box({4, 4, 4});
    const RangeCamera c = camera_along_x(32, 24, 80.0);
    const std::vector<Vec3> cloud = simulate_range_capture({&room}, c);
    CHECK_EQ(cloud.size(), std::size_t(32 * 24));
    for (const Vec3& p : cloud) CHECK_NEAR(p.z(), 2.0, 1e-5);  // the far inner wall at x = 2
}

TEST_CASE(an_occluded_box_gets_no_points) {
    const TriangleMesh near_box = make_box({0.4, 1.0, 1.0}, {2.2, 0, 0});  // front face at x = 2
    const TriangleMesh far_box = make_box({0.4, 0.5, 0.5}, {4.2, 0, 0});   // front face at x = 4, hidden
    const RangeCamera c = camera_along_x(160, 120);
    const std::vector<Vec3> both = simulate_range_capture({&far_box, &near_box}, c);
    const std::vector<Vec3> near_only = simulate_range_capture({&near_box}, c);
    const std::vector<Vec3> far_only = simulate_range_capture({&far_box}, c);
    CHECK(!far_only.empty());  // the far box is in view when alone
    CHECK(!both.empty());
    REQUIRE(both.size() == near_only.size());
    for (std::size_t i = 0; i < both.size(); ++i) CHECK_MATRIX_NEAR(both[i], near_only[i], 1e-9);
    for (const Vec3& p : both) CHECK_NEAR(p.z(), 2.0, 1e-5);
}

TEST_CASE(look_at_conventions) {
    const Pose along_x = look_at({0, 0, 0}, {5, 0, 0});
    CHECK_MATRIX_NEAR(along_x.linear().col(2), Vec3(1, 0, 0), 1e-12);   // z toward the target
    CHECK_MATRIX_NEAR(along_x.linear().col(1), Vec3(0, 0, -1), 1e-12);  // y down: image up is world z
    CHECK_MATRIX_NEAR(along_x.linear().col(0), Vec3(0, -1, 0), 1e-12);  // x right

    const Vec3 eye(1, 2, 3), target(-2, 0.5, 1.5);
    const Pose p = look_at(eye, target);
    const auto r = p.linear();
    CHECK_MATRIX_NEAR(p.translation(), eye, 0.0);
    CHECK_MATRIX_NEAR(r.col(2), (target - eye).normalized(), 1e-12);
    CHECK_MATRIX_NEAR((r.transpose() * r).eval(), Eigen::Matrix3d::Identity(), 1e-12);
    CHECK_NEAR(r.determinant(), 1.0, 1e-12);
    CHECK_NEAR(r.col(0).z(), 0.0, 1e-12);  // no roll: image rows stay level
    CHECK(r.col(1).z() < 0.0);             // world up appears up in the image
    // The target lands on the principal point.
    CHECK_MATRIX_NEAR((p.inverse() * target).eval(), Vec3(0, 0, (target - eye).norm()), 1e-12);

    const Pose down = look_at({0, 0, 5}, {0, 0, 0});  // vertical: world y is up in the image
    CHECK_MATRIX_NEAR(down.linear().col(2), Vec3(0, 0, -1), 1e-12);
    CHECK_MATRIX_NEAR(down.linear().col(1), Vec3(0, -1, 0), 1e-12);
    CHECK_MATRIX_NEAR(down.linear().col(0), Vec3(1, 0, 0), 1e-12);
    const Pose up = look_at({0, 0, 0}, {0, 0, 2});
    CHECK_MATRIX_NEAR(up.linear().col(1), Vec3(0, -1, 0), 1e-12);
    CHECK_NEAR(up.linear().determinant(), 1.0, 1e-12);
    const Pose nearly = look_at({0, 0, 5}, {1e-12, 0, 0});  // nearly vertical falls back too
    CHECK_MATRIX_NEAR(nearly.linear().col(1), Vec3(0, -1, 0), 1e-9);

    CHECK_THROWS(std::invalid_argument, look_at({1, 2, 3}, {1, 2, 3}));
    CHECK_THROWS(std::invalid_argument, look_at({0, 0, 0}, {std::numeric_limits<double>::quiet_NaN(), 0, 0}));
}

TEST_CASE(image_up_is_world_up_in_a_capture) {
    // A small box above the line of sight shows in the top half of the image (y < 0).
    const TriangleMesh above = make_box({0.2, 0.2, 0.2}, {3, 0, 0.5});
    const RangeCamera c = camera_along_x(64, 48);
    const std::vector<Vec3> cloud = simulate_range_capture({&above}, c);
    REQUIRE(!cloud.empty());
    for (const Vec3& p : cloud) CHECK(p.y() < 0.0);
}

TEST_CASE(noise_has_the_requested_statistics_and_is_seeded) {
    const TriangleMesh wall = wall_at_x(2.0);
    RangeCamera c = camera_along_x(200, 200);
    const std::vector<Vec3> clean = simulate_range_capture({&wall}, c);
    c.noise = 0.01;
    c.seed = 42;
    const std::vector<Vec3> noisy = simulate_range_capture({&wall}, c);
    REQUIRE(clean.size() == std::size_t(200 * 200));
    REQUIRE(noisy.size() == clean.size());
    double sum = 0, sum2 = 0;
    int within_sigma = 0;
    for (std::size_t i = 0; i < clean.size(); ++i) {
        const double e = noisy[i].norm() - clean[i].norm();
        sum += e;
        sum2 += e * e;
        if (std::abs(e) <= c.noise) ++within_sigma;
        CHECK_NEAR(noisy[i].normalized().dot(clean[i].normalized()), 1.0, 1e-12);  // along the ray
    }
    const double n = double(clean.size());
    const double mean = sum / n, sigma = std::sqrt(sum2 / n - mean * mean);
    CHECK_NEAR(mean, 0.0, 5 * c.noise / std::sqrt(n));
    CHECK_NEAR(sigma, c.noise, 0.02 * c.noise);
    CHECK_NEAR(within_sigma / n, 0.6827, 0.01);

    CHECK(simulate_range_capture({&wall}, c) == noisy);  // same seed: same cloud, bit for bit
    c.seed = 43;
    const std::vector<Vec3> other = simulate_range_capture({&wall}, c);
    REQUIRE(other.size() == noisy.size());
    std::size_t same = 0;
    for (std::size_t i = 0; i < other.size(); ++i) same += other[i] == noisy[i];
    CHECK_EQ(same, std::size_t(0));
}

TEST_CASE(max_range_drops_far_hits) {
    const TriangleMesh wall = wall_at_x(2.0);
    RangeCamera c = camera_along_x(64, 48);
    c.max_range = 1.9;
    CHECK(simulate_range_capture({&wall}, c).empty());
    c.max_range = 2.5;  // the corner pixels' rays reach the wall at 2.47 m
    CHECK_EQ(simulate_range_capture({&wall}, c).size(), std::size_t(64 * 48));

    // A wall seen at a slant: exactly the unlimited cloud's points within range remain.
    c.pose = look_at({0, 0, 0}, {2, 1.5, 0});
    c.max_range = 10.0;
    const std::vector<Vec3> all = simulate_range_capture({&wall}, c);
    c.max_range = 3.0;
    const std::vector<Vec3> limited = simulate_range_capture({&wall}, c);
    std::vector<Vec3> expected;
    for (const Vec3& p : all)
        if (p.norm() <= 3.0) expected.push_back(p);
    CHECK(!limited.empty());
    CHECK(limited.size() < all.size());
    REQUIRE(limited.size() == expected.size());
    for (std::size_t i = 0; i < limited.size(); ++i) CHECK_MATRIX_NEAR(limited[i], expected[i], 1e-12);

    c.noise = 0.05;  // the limit applies to the measured range
    for (const Vec3& p : simulate_range_capture({&wall}, c)) CHECK(p.norm() <= 3.0);
}

TEST_CASE(misses_and_empty_scenes_give_no_points) {
    const TriangleMesh behind = make_box({1, 1, 1}, {-3, 0, 0});
    const RangeCamera c = camera_along_x(32, 24);
    CHECK(simulate_range_capture({&behind}, c).empty());
    CHECK(simulate_range_capture({}, c).empty());
    const TriangleMesh empty;
    CHECK(simulate_range_capture({&empty}, c).empty());
}

TEST_CASE(arguments_are_validated) {
    const TriangleMesh wall = wall_at_x(2.0);
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    const auto rejects = [&](auto edit) {
        RangeCamera c = camera_along_x(8, 6);
        edit(c);
        bool threw = false;
        try {
            simulate_range_capture({&wall}, c);
        } catch (const std::invalid_argument&) {
            threw = true;
        }
        return threw;
    };
    CHECK(rejects([](RangeCamera& c) { c.width = 0; }));
    CHECK(rejects([](RangeCamera& c) { c.width = 8193; }));
    CHECK(rejects([](RangeCamera& c) { c.height = 0; }));
    CHECK(rejects([](RangeCamera& c) { c.height = -5; }));
    CHECK(rejects([](RangeCamera& c) { c.fov_deg = 0.0; }));
    CHECK(rejects([](RangeCamera& c) { c.fov_deg = 180.0; }));
    CHECK(rejects([&](RangeCamera& c) { c.fov_deg = nan; }));
    CHECK(rejects([](RangeCamera& c) { c.noise = -0.1; }));
    CHECK(rejects([&](RangeCamera& c) { c.noise = nan; }));
    CHECK(rejects([&](RangeCamera& c) { c.noise = inf; }));
    CHECK(rejects([](RangeCamera& c) { c.max_range = 0.0; }));
    CHECK(rejects([](RangeCamera& c) { c.max_range = -1.0; }));
    CHECK(rejects([&](RangeCamera& c) { c.max_range = nan; }));
    CHECK(rejects([&](RangeCamera& c) { c.pose.translation().x() = nan; }));
    CHECK(rejects([&](RangeCamera& c) { c.pose.linear()(0, 0) = inf; }));
    CHECK(rejects([](RangeCamera& c) { c.pose.translation().y() = 1e300; }));  // Embree would see it
    CHECK(rejects([](RangeCamera& c) { c.pose.linear() *= 2.0; }));           // not rigid
    CHECK(rejects([](RangeCamera& c) { c.pose.linear().col(0) *= -1.0; }));   // a reflection

    const RangeCamera ok = camera_along_x(8, 6);
    CHECK_THROWS(std::invalid_argument, simulate_range_capture({nullptr}, ok));
    TriangleMesh bad = wall;
    bad.vertices[0].x() = nan;
    CHECK_THROWS(std::invalid_argument, simulate_range_capture({&bad}, ok));
    bad = wall;
    bad.vertices[0].x() = 1e30;
    CHECK_THROWS(std::invalid_argument, simulate_range_capture({&bad}, ok));
    bad = wall;
    bad.triangles[0][1] = std::uint32_t(bad.vertices.size());
    CHECK_THROWS(std::invalid_argument, simulate_range_capture({&bad}, ok));

    // The extremes that are allowed run.
    RangeCamera edge = camera_along_x(8192, 1, 179.9);
    edge.max_range = inf;  // no range limit
    CHECK(!simulate_range_capture({&wall}, edge).empty());
    edge = camera_along_x(1, 1, 1e-6);
    CHECK_EQ(simulate_range_capture({&wall}, edge).size(), 1u);
}

TEST_CASE(a_320_by_240_capture_of_a_few_boxes_is_timed_and_lands_on_them) {
    const TriangleMesh table = make_box({1.2, 0.8, 0.05}, {0, 0, 0.725});
    const TriangleMesh a = make_box({0.2, 0.07, 0.3}, {-0.2, 0.1, 0.9});
    const TriangleMesh b = make_box({0.1, 0.1, 0.25}, {0.1, -0.1, 0.875});
    Pose on_table = Pose::Identity();
    on_table.translation() = Vec3(0.3, 0.2, 0.85);
    const TriangleMesh cyl = make_cylinder(0.04, 0.2, 32).transformed(on_table);
    const TriangleMesh floor = make_box({6, 6, 0.02}, {0, 0, -0.01});
    RangeCamera c;  // 320 x 240, 60 degrees
    c.pose = look_at({1.2, -0.9, 1.5}, {0, 0, 0.8});
    c.noise = 0.002;
    simulate_range_capture({&table, &a, &b, &cyl, &floor}, c);  // warm-up
    const Stopwatch watch;
    const std::vector<Vec3> cloud = simulate_range_capture({&table, &a, &b, &cyl, &floor}, c);
    const double ms = watch.elapsed_ms();
    std::printf("  320x240 capture of 5 meshes: %zu points in %.2f ms (printed, not asserted)\n", cloud.size(), ms);
    CHECK(cloud.size() > std::size_t(320 * 240 / 2));
    // Every point, back in the world, lies on one of the meshes: inside a bounding box grown
    // by 5 sigma of the depth noise (1 cm), in front of the camera (sensor z > 0).
    std::size_t off = 0;
    for (const Vec3& p : cloud) {
        bool on = p.z() > 0;
        const Vec3 w = c.pose * p;
        bool near_one = false;
        for (const TriangleMesh* m : {&table, &a, &b, &cyl, &floor}) {
            const AlignedBox box = m->bounds();
            near_one = near_one || ((w.array() >= box.min.array() - 0.01).all() && (w.array() <= box.max.array() + 0.01).all());
        }
        off += !(on && near_one);
    }
    CHECK_EQ(off, std::size_t{0});
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
