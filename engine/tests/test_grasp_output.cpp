// The chosen access as a moveit_msgs/Grasp (analysis/grasp_output.hpp, formats.md's Grasp):
// the file, read back, says what the result JSON says (the id, the pose at the chosen sample
// and its stand-off, the approach along the access direction, the quality), with the
// distances worked out by hand; the pose puts the gripper's fingers around the target, the
// closing axis along the contact curve's; nothing accessible is `accessible: false`. For the
// paper's box gripper and the Panda hand read from its URDF.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>
#include <string>
#include <vector>

#include "check.hpp"
#include "mesh_parts.hpp"
#include "scratch_dir.hpp"
#include "source_dir.hpp"
#include "visaccess/analysis/grasp_output.hpp"
#include "visaccess/analysis/result_json.hpp"
#include "visaccess/core/safe_write.hpp"
#include "visaccess/io/scene_loader.hpp"
#include "visaccess/oracle/raycast/raycast_oracle.hpp"

using namespace visaccess;
namespace fs = std::filesystem;

namespace {

const fs::path& scratch() {
    static const test::ScratchDir s("test_grasp_output");
    return s.dir;
}

struct Run {
    World world;
    AnalysisResult result;  // read back from its JSON file
    YAML::Node grasp;       // read back from its YAML file
};

// Analyses a bundled scene on the ray caster, writes its result JSON and its Grasp YAML as
// the command line does (core/safe_write.hpp) and reads both back.
Run run(const std::string& scene, double resolution, bool quality = false) {
    Run r{load_scene(test::source_dir() / "scenes" / (scene + ".yaml")), {}, {}};
    r.world.settings.resolution = resolution;
    r.world.settings.quality = quality;
    auto oracle = make_raycast_oracle(0);
    const AnalysisResult result = analyse(r.world, *oracle);
    const fs::path json = scratch() / (scene + ".json"), yaml = scratch() / (scene + ".grasp.yaml");
    write_file_atomically(json, Json(result).dump(2) + "\n");
    write_file_atomically(yaml, grasp_yaml(chosen_grasp(r.world, result)));
    r.result = read_result_file(json.string());
    r.grasp = YAML::LoadFile(yaml.string());
    return r;
}

Vec3 vector3(const YAML::Node& n) { return {n["x"].as<double>(), n["y"].as<double>(), n["z"].as<double>()}; }

Pose pose_of(const YAML::Node& pose) {
    const YAML::Node q = pose["orientation"];
    Pose p = Pose::Identity();
    p.linear() = Eigen::Quaterniond(q["w"].as<double>(), q["x"].as<double>(), q["y"].as<double>(), q["z"].as<double>())
                     .normalized()
                     .toRotationMatrix();
    p.translation() = vector3(pose["position"]);
    return p;
}

bool near(const Vec3& a, const Vec3& b, double tolerance) { return (a - b).cwiseAbs().maxCoeff() <= tolerance; }

// Every field of the file against the result: `approach` and `retreat` are the distances
// worked out by hand for the scene.
void check_fields(const Run& r, double approach_free, double retreat_free, double clear) {
    const AnalysisResult& res = r.result;
    REQUIRE(res.choice.has_value());
    const DirectionResult& d = res.directions[res.choice->direction];
    const GripperTrial& t = d.gripper[res.choice->trial];
    const YAML::Node& g = r.grasp;
    // The message's fields, and no other.
    std::vector<std::string> keys;
    for (const auto& kv : g) keys.push_back(kv.first.as<std::string>());
    CHECK(keys == (std::vector<std::string>{"id", "grasp_pose", "grasp_quality", "pre_grasp_approach", "post_grasp_retreat",
                                            "allowed_touch_objects"}));
    CHECK_EQ(g["id"].as<std::string>(), res.scene + "/" + res.target + "/" + d.name + "/" + std::to_string(t.index));
    CHECK_EQ(g["grasp_pose"]["header"]["frame_id"].as<std::string>(), std::string("world"));
    const Pose pose = pose_of(g["grasp_pose"]["pose"]);
    const double s = t.stand_off.value_or(0.0);
    CHECK(near(pose.translation(), t.point - s * d.direction, 2e-9));  // written to the nanometre
    CHECK(near(pose.linear().col(2), d.direction, 1e-8));               // z: the approach
    CHECK_EQ(g["grasp_quality"].as<double>(), res.settings.quality ? *t.overlap : 1.0);
    const YAML::Node a = g["pre_grasp_approach"], b = g["post_grasp_retreat"];
    CHECK_EQ(a["direction"]["header"]["frame_id"].as<std::string>(), std::string("world"));
    CHECK_EQ(b["direction"]["header"]["frame_id"].as<std::string>(), std::string("world"));
    CHECK(near(vector3(a["direction"]["vector"]), d.direction, 1e-9));
    CHECK(near(vector3(b["direction"]["vector"]), -d.direction, 1e-9));
    CHECK(std::abs(a["desired_distance"].as<double>() - approach_free) < 2e-6);
    CHECK(std::abs(b["desired_distance"].as<double>() - retreat_free) < 2e-6);
    CHECK(std::abs(a["min_distance"].as<double>() - clear) < 2e-6);
    CHECK(std::abs(b["min_distance"].as<double>() - clear) < 2e-6);
    REQUIRE(g["allowed_touch_objects"].IsSequence() && g["allowed_touch_objects"].size() == 1);
    CHECK_EQ(g["allowed_touch_objects"][0].as<std::string>(), res.target);
}


// The gripper, placed by the file's pose, in the world: its fingers (the parts reaching past
// the palm's inner face) lie one on each side of the contact point along the contact curve's
// own closing axis, outside the target's extent there; their tips reach past the contact
// point along the approach; the palm stays before it; the gripper's x is that closing axis.
void check_fingers_around_the_target(const Run& r) {
    const AnalysisResult& res = r.result;
    REQUIRE(res.choice.has_value());
    const DirectionResult& d = res.directions[res.choice->direction];
    const GripperTrial& t = d.gripper[res.choice->trial];
    const Object& target = r.world.target_object();
    const AccessInstance* access = nullptr;
    for (const auto& a : target.access)
        if (a.name == d.name) access = &a;
    REQUIRE(access != nullptr);
    const Vec3 c = (access->samples[t.index].closing - access->samples[t.index].closing.dot(d.direction) * d.direction).normalized();
    const Pose pose = pose_of(r.grasp["grasp_pose"]["pose"]);
    CHECK(std::abs(pose.linear().col(0).dot(c)) > 1 - 1e-9);

    const TriangleMesh& local = r.world.gripper.mesh;
    const Vec3 p = t.point;
    double target_low = 1e9, target_high = -1e9;  // the target's extent along c
    for (const Vec3& v : target.world.vertices) target_low = std::min(target_low, (v - p).dot(c)), target_high = std::max(target_high, (v - p).dot(c));
    int fingers = 0, above = 0, below = 0;
    for (const auto& part : test::mesh_parts(local)) {
        double reach = -1e9, low = 1e9, high = -1e9;
        for (const std::uint32_t i : part) {
            const Vec3 v = pose * local.vertices[i];
            reach = std::max(reach, (v - p).dot(d.direction));
            low = std::min(low, (v - p).dot(c));
            high = std::max(high, (v - p).dot(c));
        }
        const double stand_off = t.stand_off.value_or(0.0);
        if (reach <= 1e-4 - stand_off || reach <= 0) {  // the palm: before the contact point
            CHECK(reach <= 1e-4 - stand_off);
            continue;
        }
        ++fingers;
        CHECK(reach > 0.03 - stand_off);  // the tips reach past the contact point
        if (low > 0) {
            ++above;
            CHECK(low >= target_high - 1e-6);
        } else {
            ++below;
            CHECK(high <= 0 && high <= target_low + 1e-6);
        }
    }
    CHECK_EQ(fingers, 2);
    CHECK_EQ(above, 1);
    CHECK_EQ(below, 1);
}

}  // namespace

// The paper's fixture with its small parallel-jaw gripper, from the top (-y: world -z) at the
// middle sample (0, 0, 0.30): the palm (3 cm) tops out at 0.33, 0.25 below the workspace's
// 0.58; the box itself at 0.30, 0.28 below it; the fingers reach 6 cm past the box's top.
TEST_CASE(the_paper_grasp_reads_back_as_its_result) {
    const Run r = run("paper_cereal_box", 0.001);
    check_fields(r, 0.25, 0.25, 0.06);
    check_fingers_around_the_target(r);
}

// The Panda hand on the same fixture: its collision hand tops out 0.091925 m above its
// origin (hand.stl's z from -0.025925 to the origin's 0.066), the finger tips 0.046249 past it.
TEST_CASE(the_panda_grasp_reads_back_as_its_result) {
    const Run r = run("panda_paper_cereal_box", 0.001);
    check_fields(r, 0.58 - 0.30 - 0.091925, 0.58 - 0.30 - 0.091925, 0.0584 + 0.053849 - 0.066);
    check_fingers_around_the_target(r);
    // The URDF root link's pose, for a MoveIt pipeline that moves it, is in a comment.
    const std::string text = grasp_yaml(chosen_grasp(r.world, r.result));
    CHECK(text.find("# the URDF root link \"panda_hand\" is then at position [0.0, 0.0, 0.366]") != std::string::npos);
}

// Between the ledges: the block's top at 0.10, the workspace's at 0.35, the hand 0.091925
// above the top; the target (its top) would leave after 0.25.
TEST_CASE(the_panda_grasp_between_the_ledges) {
    const Run r = run("panda_fingers_past_ledges", 0.0005);
    check_fields(r, 0.35 - 0.10 - 0.091925, 0.35 - 0.10 - 0.091925, 0.0584 + 0.053849 - 0.066);
    check_fingers_around_the_target(r);
}

// With quality the box model must stand off 12.7 mm (to a pixel) to clear the ledges: the
// grasp pose is that far back, its quality the overlap, and the distances are the gripper's
// from there (its tips then reach 0.0462 - s past the block's top).
TEST_CASE(a_stand_off_moves_the_grasp_back) {
    const Run r = run("panda_box_fingers_past_ledges", 0.0005, true);
    REQUIRE(r.result.choice.has_value());
    const GripperTrial& t = r.result.directions[0].gripper[r.result.choice->trial];
    REQUIRE(t.stand_off.has_value());
    CHECK(*t.stand_off > 0.012);
    const double s = *t.stand_off;
    check_fields(r, 0.35 - 0.10 - 0.092 - s, 0.35 - 0.10 - 0.092 - s, 0.0462 - s);
    check_fingers_around_the_target(r);
}

// Nothing accessible: the file says so, and nothing else.
TEST_CASE(no_access_is_accessible_false) {
    const Run r = run("panda_box_fingers_past_ledges", 0.0005);
    CHECK(!r.result.choice.has_value());
    REQUIRE(r.grasp.IsMap());
    CHECK_EQ(r.grasp.size(), 1u);
    CHECK_EQ(r.grasp["accessible"].as<bool>(), false);
}

// free_run: the box's slabs and the locality sphere; a vertex outside either gives 0.
TEST_CASE(free_run_is_the_smallest_vertex_run_to_the_region_boundary) {
    TriangleMesh m = make_box({0.02, 0.02, 0.02}, {0, 0, 0.1});
    Clip clip;
    clip.workspace.min = Vec3(-0.3, -0.3, -0.02);
    clip.workspace.max = Vec3(0.3, 0.3, 0.58);
    CHECK(std::abs(free_run(m, {0, 0, 1}, clip) - 0.47) < 1e-12);   // the top face at 0.11
    CHECK(std::abs(free_run(m, {0, 0, -1}, clip) - 0.11) < 1e-12);  // the bottom at 0.09, to -0.02
    CHECK(std::abs(free_run(m, Vec3(1, 0, 1).normalized(), clip) - 0.29 * std::sqrt(2.0)) < 1e-12);  // x runs out first
    clip.sphere_centre = Vec3(0, 0, 0.1);
    clip.sphere_radius = 0.2;
    CHECK(std::abs(free_run(m, {0, 0, 1}, clip) - (std::sqrt(0.04 - 0.0002) - 0.01)) < 1e-12);  // a top corner meets the sphere
    clip.sphere_radius = 0.01;  // the box's corners lie outside
    CHECK_EQ(free_run(m, {0, 0, 1}, clip), 0.0);
}

int main(int argc, char** argv) { return test::run_all(argc, argv); }
