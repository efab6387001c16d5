// Real data against what its owners say: PCL's own plane test on its sac_plane_test.pcd, and
// the milk-carton capture's object points counted here, independently of the capture code.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "check.hpp"
#include "source_dir.hpp"
#include "visaccess/core/pose.hpp"
#include "visaccess/io/point_cloud.hpp"
#include "visaccess/io/scene_loader.hpp"
#include "visaccess/world/capture.hpp"

using namespace visaccess;
namespace fs = std::filesystem;

namespace {

using visaccess::test::source_dir;

Vec3 vec3(const YAML::Node& n) { return {n[0].as<double>(), n[1].as<double>(), n[2].as<double>()}; }

// Distance from p to the axis-aligned box [lo, hi] (0 inside).
double box_distance(const Vec3& p, const Vec3& lo, const Vec3& hi) {
    return (lo - p).cwiseMax(p - hi).cwiseMax(Vec3::Zero()).norm();
}

}  // namespace

TEST_CASE(sac_plane_test_gives_the_plane_pcls_own_test_expects) {
    // PCL's test_sample_consensus_plane_models.cpp: RANSAC at 0.03 finds more than 2000
    // inliers and a/d, b/d, c/d = (-0.8964, -0.5868, -1.208) within 0.1 (ax + by + cz + d = 0).
    const fs::path file = source_dir() / "engine" / "tests" / "data" / "real" / "sac_plane_test.pcd";
    std::vector<Vec3> points = read_point_cloud(file, {file.string(), 0, 0}).points;
    REQUIRE(points.size() == 3283u);
    PlaneExtractionSettings settings;
    settings.max = 1;
    settings.distance = 0.03;
    settings.min_points = 3;
    const std::vector<ExtractedPlane> planes = extract_planes(points, settings);
    REQUIRE(planes.size() == 1u);
    CHECK(planes[0].inliers > 2000u);
    // n . x = offset is (a, b, c, d) = (n, -offset), up to scale.
    const Vec3 over_d = planes[0].normal / -planes[0].offset;
    CHECK_NEAR(over_d.x(), -0.8964, 0.1);
    CHECK_NEAR(over_d.y(), -0.5868, 0.1);
    CHECK_NEAR(over_d.z(), -1.208, 0.1);
    std::printf("sac_plane_test: %zu inliers, a/d b/d c/d = %.4f %.4f %.4f\n", planes[0].inliers, over_d.x(), over_d.y(),
                over_d.z());
}

TEST_CASE(milk_carton_object_points_are_the_points_near_the_carton_off_the_table) {
    // The capture's object points: the scene points within object_margin of the carton box and
    // more than the plane distance above the table. Counted here from the scene file's numbers
    // and the cloud, with the world's table taken as z = 0 (the frame was fitted to it; the
    // capture's own plane fit tilts 1.3 mrad from it): within 2 %.
    const fs::path scene = source_dir() / "scenes" / "real_milk_carton.yaml";
    const YAML::Node s = YAML::LoadFile(scene.string());
    const YAML::Node capture = s["capture"];
    const YAML::Node q = capture["pose"]["orientation"]["xyzw"];
    const Pose sensor = make_pose(vec3(capture["pose"]["position"]),
                                  quaternion_from_xyzw({q[0].as<double>(), q[1].as<double>(), q[2].as<double>(), q[3].as<double>()}));
    const double margin = capture["object_margin"].as<double>(), distance = capture["planes"]["distance"].as<double>();
    const YAML::Node model = YAML::LoadFile((scene.parent_path() / s["objects"][0]["model"].as<std::string>()).string());
    const Vec3 size = vec3(model["shape"]["box"]["size"]), centre = vec3(s["objects"][0]["pose"]["position"]);
    const fs::path cloud = scene.parent_path() / capture["cloud"].as<std::string>();
    std::size_t near_carton = 0;
    for (const Vec3& p : read_point_cloud(cloud, {cloud.string(), 0, 0}).points) {
        const Vec3 w = sensor * p;
        if (w.z() > distance && box_distance(w, centre - size / 2, centre + size / 2) <= margin) ++near_carton;
    }
    const World world = load_scene(scene);
    REQUIRE(world.capture.has_value());
    const double counted = static_cast<double>(near_carton), removed = static_cast<double>(world.capture->object_points);
    std::printf("milk carton: %zu points near the carton off the table here, %zu object points in the capture\n", near_carton,
                world.capture->object_points);
    CHECK(near_carton > 10000u);  // the carton's own milk.pcd holds 13704
    CHECK_NEAR(removed / counted, 1.0, 0.02);
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
