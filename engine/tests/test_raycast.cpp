// The ray-cast oracle on hand-counted scenes. The default view looks along +x over the
// workspace [-0.3, 0.3]^3 at 1 cm pixels with a 0.1 m depth margin: right = -y, up = z,
// pixel (i, j) has its centre at y = 0.295 - 0.01 i, z = -0.295 + 0.01 j, and depth is
// x + 0.4. A 0.1 m cube centred on the x axis covers the centres with |y|, |z| < 0.05:
// i, j in [25, 34], 10 x 10 = 100 pixels, and its back face (+x) is the only one the rays
// meet (its side faces are edge-on). No centre lies on the cube's outline, but ten lie on
// the diagonal that splits its back face into two triangles: each must count once.
#include <algorithm>
#include <cmath>
#include <vector>

#include "check.hpp"
#include "visaccess/core/error.hpp"
#include "visaccess/oracle/raycast/raycast_oracle.hpp"

using namespace visaccess;

namespace {

constexpr double kTolerance = 0.0005;

AlignedBox cube_box(double half) {
    AlignedBox b;
    b.extend(Vec3::Constant(-half));
    b.extend(Vec3::Constant(half));
    return b;
}

View axis_view(double resolution = 0.01) { return View(Vec3::UnitX(), cube_box(0.3), resolution, 0.1); }

Clip workspace_clip() {
    Clip c;
    c.workspace = cube_box(0.3);
    return c;
}

Environment environment(std::vector<const TriangleMesh*> meshes, Clip clip = workspace_clip()) {
    return {std::move(meshes), nullptr, clip};
}

Pose at(const Vec3& t) {
    Pose p = Pose::Identity();
    p.translation() = t;
    return p;
}

Pose rotated(double angle, const Vec3& axis, const Vec3& t) {
    Pose p = at(t);
    p.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
    return p;
}

// An obstacle wall across the whole view: `thickness` along x, starting at x = x0.
TriangleMesh wall(double x0, double thickness) { return make_box({thickness, 0.4, 0.4}, {x0 + 0.5 * thickness, 0, 0}); }

const TriangleMesh& cube() {
    static const TriangleMesh m = make_box(Vec3::Constant(0.1));
    return m;
}

// Occluded samples of the cube at x = 0.1 (back face at x = 0.15) behind `env`.
std::uint64_t cube_count(const Environment& env, double tolerance = kTolerance, QueryPicture* picture = nullptr) {
    const View view = axis_view();
    auto oracle = make_raycast_oracle(1);
    oracle->prepare(view, env, tolerance);
    return oracle->occluded_samples(cube(), at({0.1, 0, 0}), picture);
}

// Pixel centres strictly inside the convex hull of the body's projection (Andrew's chain).
long long centres_in_projection(const View& view, const TriangleMesh& body, const Pose& pose, const PixelRect& rect) {
    std::vector<Eigen::Vector2d> p;
    for (const Vec3& v : body.vertices) p.push_back(view.to_grid(pose * v).head<2>());
    std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
    const auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
        return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
    };
    std::vector<Eigen::Vector2d> hull(2 * p.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
        hull[k++] = p[i];
    }
    for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
        while (k >= lower && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
        hull[k++] = p[i];
    }
    hull.resize(k - 1);  // counter-clockwise, first point not repeated
    long long n = 0;
    for (int y = rect.y0; y < rect.y1; ++y)
        for (int x = rect.x0; x < rect.x1; ++x) {
            const Eigen::Vector2d c(x + 0.5, y + 0.5);
            bool inside = true;
            for (std::size_t i = 0; i < hull.size() && inside; ++i)
                inside = cross(hull[i], hull[(i + 1) % hull.size()], c) > 0;
            n += inside;
        }
    return n;
}

}  // namespace

TEST_CASE(body_behind_an_obstacle_is_fully_occluded) {
    const TriangleMesh obstacle = wall(-0.125, 0.05);
    QueryPicture picture;
    CHECK_EQ(cube_count(environment({&obstacle}), kTolerance, &picture), 100u);

    const View view = axis_view();
    const PixelRect expected = view.picture_rect(view.footprint(cube().bounds(), at({0.1, 0, 0})));
    CHECK_EQ(picture.rect.x0, expected.x0);
    CHECK_EQ(picture.rect.x1, expected.x1);
    CHECK_EQ(picture.rect.y0, expected.y0);
    CHECK_EQ(picture.rect.y1, expected.y1);
    CHECK_NEAR(picture.depth_range, 0.8, 1e-6);
    REQUIRE(picture.occluded.size() == static_cast<std::size_t>(expected.area()));
    std::uint64_t total = 0;
    for (int y = expected.y0; y < expected.y1; ++y)
        for (int x = expected.x0; x < expected.x1; ++x) {
            const std::size_t i = picture.index(x, y);
            const bool covered = x >= 25 && x < 35 && y >= 25 && y < 35;
            CHECK_EQ(picture.occluded[i], covered ? 1u : 0u);
            CHECK_NEAR(picture.env_depth[i], 0.275, 1e-6);  // the wall's near face, x = -0.125
            if (covered) CHECK_NEAR(picture.body_depth[i], 0.55, 1e-6);
            else CHECK(std::isinf(picture.body_depth[i]));
            total += picture.occluded[i];
        }
    CHECK_EQ(total, 100u);
}

TEST_CASE(body_in_front_of_an_obstacle_is_visible) {
    const TriangleMesh obstacle = wall(0.2, 0.05);
    CHECK_EQ(cube_count(environment({&obstacle})), 0u);
}

TEST_CASE(no_environment_means_nothing_is_occluded) {
    QueryPicture picture;
    CHECK_EQ(cube_count(environment({}), kTolerance, &picture), 0u);
    CHECK(std::all_of(picture.env_depth.begin(), picture.env_depth.end(), [](float d) { return std::isinf(d); }));
}

TEST_CASE(contact_within_the_tolerance_is_not_occlusion) {
    const TriangleMesh touching = wall(0.15, 0.1);  // starts on the cube's back face
    CHECK_EQ(cube_count(environment({&touching})), 0u);
    const TriangleMesh overlapping = wall(0.14, 0.1);  // 1 cm into the cube
    CHECK_EQ(cube_count(environment({&overlapping}), 0.0), 100u);
    CHECK_EQ(cube_count(environment({&overlapping}), 0.009), 100u);
    CHECK_EQ(cube_count(environment({&overlapping}), 0.011), 0u);
}

TEST_CASE(environment_counts_from_both_sides) {
    // One open quad at x = -0.1, wound once each way.
    TriangleMesh facing, away;
    facing.vertices = away.vertices = {{-0.1, -0.2, -0.2}, {-0.1, 0.2, -0.2}, {-0.1, 0.2, 0.2}, {-0.1, -0.2, 0.2}};
    facing.triangles = {{0, 2, 1}, {0, 3, 2}};
    away.triangles = {{0, 1, 2}, {0, 2, 3}};
    CHECK_EQ(cube_count(environment({&facing})), 100u);
    CHECK_EQ(cube_count(environment({&away})), 100u);
}

TEST_CASE(clip_removes_environment) {
    const TriangleMesh obstacle = wall(-0.125, 0.05);
    Clip workspace = workspace_clip();
    workspace.workspace.min.x() = -0.05;
    CHECK_EQ(cube_count(environment({&obstacle}, workspace)), 0u);

    Clip sphere = workspace_clip();
    sphere.sphere_centre = Vec3(0.1, 0, 0);
    sphere.sphere_radius = 0.15;
    CHECK_EQ(cube_count(environment({&obstacle}, sphere)), 0u);

    // Clipping the wall's near face only: the rays go on to its far face, still in front.
    Clip partial = workspace_clip();
    partial.workspace.min.x() = -0.1;
    QueryPicture picture;
    CHECK_EQ(cube_count(environment({&obstacle}, partial), kTolerance, &picture), 100u);
    CHECK_NEAR(picture.env_depth[picture.index(30, 30)], 0.325, 1e-6);
}

TEST_CASE(body_is_not_clipped_by_the_workspace) {
    const TriangleMesh obstacle = wall(-0.125, 0.05);
    Clip clip = workspace_clip();
    clip.workspace.max.x() = 0.12;  // the cube's back face, x = 0.15, lies outside
    CHECK_EQ(cube_count(environment({&obstacle}, clip)), 100u);
}

TEST_CASE(every_back_face_layer_counts) {
    // Two 5 cm slabs one behind the other: back faces at x = 0.1 and x = 0.2.
    TriangleMesh slabs = make_box({0.05, 0.1, 0.1}, {0.075, 0, 0});
    slabs.append(make_box({0.05, 0.1, 0.1}, {0.175, 0, 0}));
    const View view = axis_view();
    auto oracle = make_raycast_oracle(1);

    const TriangleMesh front = wall(-0.125, 0.05);
    oracle->prepare(view, environment({&front}), kTolerance);
    QueryPicture picture;
    CHECK_EQ(oracle->occluded_samples(slabs, Pose::Identity(), &picture), 200u);
    CHECK_EQ(picture.occluded[picture.index(30, 30)], 2u);
    CHECK_NEAR(picture.body_depth[picture.index(30, 30)], 0.6, 1e-6);  // the farther layer

    const TriangleMesh between = wall(0.11, 0.03);  // hides only the second layer
    oracle->prepare(view, environment({&between}), kTolerance);
    CHECK_EQ(oracle->occluded_samples(slabs, Pose::Identity()), 100u);
}

TEST_CASE(added_environment_joins_the_prepared_one) {
    const View view = axis_view();
    auto oracle = make_raycast_oracle(1);
    oracle->prepare(view, environment({}), kTolerance);
    CHECK_EQ(oracle->occluded_samples(cube(), at({0.1, 0, 0})), 0u);  // memoises "no environment"
    const TriangleMesh obstacle = wall(-0.125, 0.05);
    oracle->add_to_environment(obstacle);
    CHECK_EQ(oracle->occluded_samples(cube(), at({0.1, 0, 0})), 100u);

    Clip clip = workspace_clip();
    clip.workspace.min.x() = -0.05;  // added meshes are clipped as the others
    oracle->prepare(view, environment({}, clip), kTolerance);
    oracle->add_to_environment(obstacle);
    CHECK_EQ(oracle->occluded_samples(cube(), at({0.1, 0, 0})), 0u);
}

TEST_CASE(convex_bodies_have_one_layer_per_covered_pixel) {
    // Rotated bodies put shared edges and vertices across the grid at every angle: each
    // covered centre must still count exactly once.
    const View view(Vec3(1, 0.3, -0.2), cube_box(0.3), 0.002, 0.1);
    const TriangleMesh obstacle = wall(-0.29, 0.01);
    const TriangleMesh box = make_box({0.08, 0.05, 0.12});
    const TriangleMesh cylinder = make_cylinder(0.04, 0.1, 48);
    auto oracle = make_raycast_oracle(2);
    oracle->prepare(view, environment({&obstacle}), kTolerance);
    for (const TriangleMesh* body : {&box, &cylinder})
        for (int k = 0; k < 4; ++k) {
            const Pose pose = rotated(0.3 + 0.7 * k, Vec3(0.2 * k, 1, 0.5), {0.05 * k - 0.05, 0.02, -0.03});
            QueryPicture picture;
            const std::uint64_t n = oracle->occluded_samples(*body, pose, &picture);
            CHECK(std::all_of(picture.occluded.begin(), picture.occluded.end(), [](std::uint32_t c) { return c <= 1; }));
            CHECK_EQ(static_cast<long long>(n), centres_in_projection(view, *body, pose, picture.rect));
        }
}

TEST_CASE(results_do_not_depend_on_the_thread_count) {
    const View view(Vec3(0.4, -1, 0.3), cube_box(0.3), 0.002, 0.1);
    const TriangleMesh post = make_cylinder(0.03, 0.5, 32).transformed(rotated(0.4, Vec3::UnitX(), {0.0, 0.05, 0.0}));
    const TriangleMesh block = make_box({0.1, 0.04, 0.1}, {0.05, -0.1, 0.05});
    TriangleMesh gripper = make_box({0.12, 0.04, 0.02}, {0, 0, -0.01});
    gripper.append(make_box({0.015, 0.02, 0.1}, {-0.05, 0, 0.05}));
    gripper.append(make_box({0.015, 0.02, 0.1}, {0.05, 0, 0.05}));
    const Pose pose = rotated(1.1, Vec3(1, 2, 3), {0.0, 0.08, 0.02});

    std::vector<std::uint64_t> counts;
    std::vector<QueryPicture> pictures;
    for (unsigned threads : {1u, 2u, 5u}) {
        auto oracle = make_raycast_oracle(threads);
        oracle->prepare(view, environment({&post, &block}), kTolerance);
        pictures.emplace_back();
        counts.push_back(oracle->occluded_samples(gripper, pose, &pictures.back()));
        CHECK_EQ(oracle->occluded_samples(gripper, pose), counts.back());  // memoised depths agree
    }
    CHECK(counts[0] > 0);
    CHECK(counts[0] < static_cast<std::uint64_t>(pictures[0].rect.area()));
    for (std::size_t k = 1; k < counts.size(); ++k) {
        CHECK_EQ(counts[k], counts[0]);
        CHECK(pictures[k].occluded == pictures[0].occluded);
        CHECK(std::equal(pictures[k].env_depth.begin(), pictures[k].env_depth.end(), pictures[0].env_depth.begin(),
                         [](float a, float b) { return a == b || (std::isinf(a) && std::isinf(b)); }));
        CHECK(std::equal(pictures[k].body_depth.begin(), pictures[k].body_depth.end(), pictures[0].body_depth.begin(),
                         [](float a, float b) { return a == b || (std::isinf(a) && std::isinf(b)); }));
    }
}

TEST_CASE(a_query_before_prepare_fails) {
    auto oracle = make_raycast_oracle(1);
    CHECK_EQ(oracle->name(), std::string("raycast"));
    CHECK_THROWS(OracleFailure, oracle->occluded_samples(cube(), Pose::Identity()));
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
