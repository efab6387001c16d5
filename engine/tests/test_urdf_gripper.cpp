// Grippers from URDF (io/urdf_gripper.hpp, formats.md's `urdf:` block): where each part of a
// hand-written URDF comes to lie (data/urdf/test_gripper.urdf: every geometry kind, joints,
// a mimic, scales), the frame, package:// through `packages` and ROS_PACKAGE_PATH; the
// shipped Panda hand (scenes/grippers/panda_hand.yaml) as the URDF describes it, and its
// verdicts, overlaps and clearances against its box model's (grippers/panda_box.yaml). Bad
// input is the reliability tests' (engine/tests/reliability: the command line's exit 2 and
// FILE:LINE:COL), with a few messages pinned here too.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <numeric>
#include <tuple>
#include <string>
#include <vector>

#include "check.hpp"
#include "mesh_parts.hpp"
#include "scratch_dir.hpp"
#include "source_dir.hpp"
#include "visaccess/analysis/analysis.hpp"
#include "visaccess/io/scene_loader.hpp"
#include "visaccess/io/urdf_gripper.hpp"
#include "visaccess/oracle/raycast/raycast_oracle.hpp"

using namespace visaccess;
namespace fs = std::filesystem;

namespace {

fs::path data_dir() {
    if (const char* d = std::getenv("VISACCESS_TEST_DATA")) return d;
    return fs::path(__FILE__).parent_path() / "data";
}

const fs::path& scratch() {
    static const test::ScratchDir s("test_urdf_gripper");
    return s.dir;
}

fs::path write(const fs::path& relative, const std::string& text) {
    const fs::path path = scratch() / relative;
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
    return path;
}

// A scene of the loading tests' box whose gripper is `gripper` (a file's text).
World load_with_gripper(const std::string& gripper) {
    write("gripper.yaml", gripper);
    const fs::path scene = write("scene.yaml", "format: visaccess/scene-1\n"
                                               "workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}\n"
                                               "gripper: gripper.yaml\n"
                                               "target: box\n"
                                               "objects:\n"
                                               "  - {id: box, model: " + (data_dir() / "objects/box.yaml").string() + "}\n");
    return load_scene(scene);
}

// The test URDF's gripper with `frame` and `more` (extra keys) in its `urdf:` block.
std::string test_gripper(const std::string& frame = "{origin: [0, 0, 0], approach: [0, 0, 1], closing: [1, 0, 0]}",
                         const std::string& joints = "{left_joint: 0.03, tip_joint: 1.5707963267948966}",
                         const std::string& more = "") {
    return "format: visaccess/gripper-1\n"
           "id: test\n"
           "urdf:\n"
           "  file: " + (data_dir() / "urdf/test_gripper.urdf").string() + "\n" +
           "  packages: {test_meshes: " + (data_dir() / "objects").string() + "}\n" +
           "  root: palm\n"
           "  joints: " + joints + "\n" +
           "  frame: " + frame + "\n" +
           "  finger_length: 0.04\n" + more;
}

// The mesh's parts: its connected components (by shared vertices), each one's bounds.
std::vector<AlignedBox> part_bounds(const TriangleMesh& m) {
    std::vector<AlignedBox> out;
    for (const auto& part : test::mesh_parts(m)) {
        AlignedBox box;
        for (std::uint32_t v : part) box.extend(m.vertices[v]);
        out.push_back(box);
    }
    std::sort(out.begin(), out.end(), [](const AlignedBox& a, const AlignedBox& b) {
        return std::tuple(a.min.x(), a.min.z()) < std::tuple(b.min.x(), b.min.z());
    });
    return out;
}

bool near(const Vec3& a, const Vec3& b, double tolerance = 1e-9) { return (a - b).cwiseAbs().maxCoeff() <= tolerance; }

void check_box(const AlignedBox& box, const Vec3& min, const Vec3& max, double tolerance = 1e-9) {
    CHECK(near(box.min, min, tolerance));
    CHECK(near(box.max, max, tolerance));
    if (!near(box.min, min, tolerance) || !near(box.max, max, tolerance))
        std::cerr << "  bounds (" << box.min.transpose() << ") - (" << box.max.transpose() << "), expected (" << min.transpose()
                  << ") - (" << max.transpose() << ")\n";
}

std::string expect_input_error(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError)";
}

}  // namespace

// Each part where the joints put it: the palm as it is (the root; "arm" above it left out),
// the left finger's mesh moved 0.03 along the joint's axis (given as 2 0 0: normalised), the
// right's cylinder moved -0.03 by the mimic (multiplier -1), its mirrored cube, the tip box
// turned a quarter about y (its z onto x), the tip sphere with it.
TEST_CASE(parts_are_placed_by_the_joints) {
    const World w = load_with_gripper(test_gripper());
    const Gripper& g = w.gripper;
    CHECK_EQ(g.id, std::string("test"));
    CHECK_EQ(g.finger_length, 0.04);
    CHECK_EQ(g.urdf_root, std::string("palm"));
    CHECK(!closed_mesh_defect(g.mesh));
    CHECK_EQ(g.sideways.size(), g.mesh.vertices.size());
    const std::vector<AlignedBox> parts = part_bounds(g.mesh);
    REQUIRE(parts.size() == 6u);
    const double rc = 0.005 / std::cos(M_PI / urdf_cylinder_segments);  // circumscribed: its faces touch r
    // Sorted by min x: the mirrored cube, the palm, the cylinder, the left mesh, the tip box, the sphere.
    check_box(parts[0], {-0.067, -0.002, 0.048}, {-0.063, 0.002, 0.052});
    check_box(parts[1], {-0.05, -0.02, -0.02}, {0.05, 0.02, 0});
    check_box(parts[2], {-0.035 - rc, -rc, 0}, {-0.035 + rc, rc, 0.04});
    check_box(parts[3], {0.03, -0.01, 0}, {0.04, 0.01, 0.04});
    check_box(parts[4], {0.035, -0.002, 0.039}, {0.055, 0.002, 0.041}, 1e-12);
    // The sphere: centred 0.02 along the turned tip's z, (0.055, 0, 0.04); no face nearer its
    // centre than the radius, no vertex farther than 1.1 % beyond it.
    const Vec3 c(0.055, 0, 0.04);
    CHECK(near(parts[5].centre(), c, 1e-12));
    const double r = 0.5 * (parts[5].max.x() - parts[5].min.x());
    CHECK(r >= 0.003 && r <= 0.003 * 1.011);
    std::size_t faces = 0;
    for (const auto& t : g.mesh.triangles) {
        bool on_sphere = true;
        for (const std::uint32_t v : t) on_sphere = on_sphere && std::abs((g.mesh.vertices[v] - c).norm() - r) < 1e-9;
        if (!on_sphere) continue;
        const Vec3 a = g.mesh.vertices[t[0]];
        const Vec3 n = (g.mesh.vertices[t[1]] - a).cross(g.mesh.vertices[t[2]] - a).normalized();
        CHECK(n.dot(a - c) >= 0.003 - 1e-12);  // outward, and outside the sphere
        ++faces;
    }
    CHECK_EQ(faces, std::size_t(urdf_sphere_slices * (urdf_sphere_slices / 2 - 1) * 2));
    // The mirrored cube's winding was turned back: the whole mesh is outward-wound.
    CHECK(g.mesh.signed_volume() > 0);
}

// The gripper frame: origin, approach as z, closing as x made orthogonal to it.
TEST_CASE(the_frame_moves_the_mesh_into_the_gripper_frame) {
    const World plain = load_with_gripper(test_gripper());
    const World turned = load_with_gripper(test_gripper("{origin: [0.01, 0, 0], approach: [2, 0, 0], closing: [0.3, 0, 1]}"));
    REQUIRE(plain.gripper.mesh.vertices.size() == turned.gripper.mesh.vertices.size());
    // Gripper z = root x, x = root z (the closing axis less its part along z), y = z cross x = -root y.
    bool all = true;
    for (std::size_t i = 0; i < plain.gripper.mesh.vertices.size(); ++i) {
        const Vec3 p = plain.gripper.mesh.vertices[i];
        all = all && near(turned.gripper.mesh.vertices[i], Vec3(p.z(), -p.y(), p.x() - 0.01), 1e-12);
    }
    CHECK(all);
    // The root link's frame in the gripper frame: the root's origin is at gripper (0, 0, -0.01).
    CHECK(near(turned.gripper.urdf_root_pose.translation(), Vec3(0, 0, -0.01), 1e-12));
}

TEST_CASE(visual_geometry_is_read_when_asked) {
    const World w = load_with_gripper(test_gripper("{origin: [0, 0, 0], approach: [0, 0, 1], closing: [1, 0, 0]}",
                                                   "{left_joint: 0.03}", "  geometry: visual\n"));
    const std::vector<AlignedBox> parts = part_bounds(w.gripper.mesh);
    REQUIRE(parts.size() == 1u);  // the palm's sphere, the only <visual>
    CHECK(near(parts[0].centre(), Vec3::Zero(), 1e-12));
    CHECK(parts[0].max.x() >= 0.01 && parts[0].max.x() <= 0.01 * 1.011);
}

// Joints not given are at 0 (the mimic follows its leader there too), and a mesh's
// package:// resolves through ROS_PACKAGE_PATH when `packages` does not name it.
TEST_CASE(unlisted_joints_are_zero_and_ros_package_path_resolves) {
    std::string gripper = test_gripper("{origin: [0, 0, 0], approach: [0, 0, 1], closing: [1, 0, 0]}", "{}");
    gripper.replace(gripper.find("  packages:"), gripper.find("  root:") - gripper.find("  packages:"), "");
    fs::create_directories(scratch() / "ros" / "share");
    std::error_code ec;
    fs::create_directory_symlink(data_dir() / "objects", scratch() / "ros" / "share" / "test_meshes", ec);
    const std::string path = "/nowhere:" + (scratch() / "ros" / "share").string();
    ::setenv("ROS_PACKAGE_PATH", path.c_str(), 1);
    const World w = load_with_gripper(gripper);
    ::unsetenv("ROS_PACKAGE_PATH");
    const std::vector<AlignedBox> parts = part_bounds(w.gripper.mesh);
    REQUIRE(parts.size() == 6u);
    // The left mesh at q = 0: x 0 to 0.01; the tip box unturned: along z above (0.005, 0, 0.04).
    bool left = false, tip = false;
    for (const AlignedBox& b : parts) {
        left = left || (near(b.min, {0, -0.01, 0}) && near(b.max, {0.01, 0.01, 0.04}));
        tip = tip || (near(b.min, {0.004, -0.002, 0.04}, 1e-12) && near(b.max, {0.006, 0.002, 0.06}, 1e-12));
    }
    CHECK(left);
    CHECK(tip);
    // Without it, the package is named and how to give it.
    const std::string e = expect_input_error([&] { load_with_gripper(gripper); });
    CHECK(e.find("test_gripper.urdf:33:17:") != std::string::npos);
    CHECK(e.find("package 'test_meshes' is neither in the gripper's 'packages' nor in a folder of ROS_PACKAGE_PATH") != std::string::npos);
}

TEST_CASE(joint_errors_name_the_key) {
    const auto error = [](const std::string& joints) {
        return expect_input_error([&] { load_with_gripper(test_gripper("{origin: [0, 0, 0], approach: [0, 0, 1], closing: [1, 0, 0]}", joints)); });
    };
    // The line of the joints key's entry: `joints:` is line 7 of the gripper file, column 12 its first key.
    std::string e = error("{left_joint: 0.06}");
    CHECK(e.find("gripper.yaml:7:12: error: joint 'left_joint' at 0.06 is beyond its limits [0, 0.05] (") != std::string::npos);
    e = error("{left_joint: -0.01}");
    CHECK(e.find("gripper.yaml:7:12: error: joint 'left_joint' at -0.01 is beyond its limits") != std::string::npos);
    e = error("{right_joint: -0.01}");
    CHECK(e.find("gripper.yaml:7:12: error: joint 'right_joint' mimics 'left_joint': give the position of 'left_joint' instead") != std::string::npos);
    e = error("{wrist: 0}");
    CHECK(e.find("joint 'wrist' does not move the gripper: it is not below the root link 'palm'") != std::string::npos);
    e = error("{no_such_joint: 0}");
    CHECK(e.find("gripper.yaml:7:12: error: the URDF '") != std::string::npos);
    CHECK(e.find("has no joint 'no_such_joint'") != std::string::npos);
    e = error("{tip_joint: 2.5}");
    CHECK(e.find("joint 'tip_joint' at 2.5 is beyond its limits [-2, 2] (") != std::string::npos);
}

// What the reliability tests cannot write into a command line: a NUL byte in the URDF, and a
// joint left at its default 0 outside its limits (named, at the `joints` key).
TEST_CASE(a_nul_byte_and_a_default_outside_the_limits_are_refused) {
    std::string urdf = "<robot name=\"r\">\n  <link name=\"palm\"><collision><geometry><box size=\"1 1 1\"/></geometry></collision></link>\n</robot>\n";
    urdf.insert(urdf.find("<link"), 1, '\0');
    write("nul.urdf", urdf);
    const std::string block = "format: visaccess/gripper-1\nid: t\nurdf:\n  file: nul.urdf\n  root: palm\n"
                              "  frame: {origin: [0, 0, 0], approach: [0, 0, 1], closing: [1, 0, 0]}\n  finger_length: 0.04\n";
    std::string e = expect_input_error([&] { load_with_gripper(block); });
    CHECK(e.find("nul.urdf:2:3: error: the URDF file holds a NUL byte") != std::string::npos);
    write("offset.urdf", "<robot name=\"r\">\n  <link name=\"palm\"/>\n  <link name=\"f\"><collision><geometry><box size=\"1 1 1\"/></geometry></collision></link>\n"
                         "  <joint name=\"j\" type=\"prismatic\"><parent link=\"palm\"/><child link=\"f\"/><axis xyz=\"1 0 0\"/>"
                         "<limit lower=\"0.01\" upper=\"0.02\" effort=\"1\" velocity=\"1\"/></joint>\n</robot>\n");
    std::string offset = block;
    offset.replace(offset.find("nul.urdf"), 8, "offset.urdf");
    e = expect_input_error([&] { load_with_gripper(offset + "  joints: {}\n"); });
    CHECK(e.find("gripper.yaml:8:3: error: joint 'j' is not given in 'joints', and its position 0 (the default) is beyond its limits [0.01, 0.02] (") != std::string::npos);
    CHECK(load_with_gripper(offset + "  joints: {j: 0.015}\n").gripper.mesh.triangles.size() == 12u);
}

// The shipped Panda hand: the URDF's three links and their collision meshes (closed), in the
// gripper frame of panda_hand.yaml, the fingers at the joint's 0.04.
TEST_CASE(the_panda_hand_is_its_urdf) {
    const World w = load_scene(test::source_dir() / "scenes/panda_paper_cereal_box.yaml");
    const Gripper& g = w.gripper;
    CHECK_EQ(g.id, std::string("panda_hand"));
    CHECK_EQ(g.urdf_root, std::string("panda_hand"));
    CHECK(!closed_mesh_defect(g.mesh));
    const std::vector<AlignedBox> parts = part_bounds(g.mesh);
    REQUIRE(parts.size() == 3u);  // the hand, the right finger, the left (by min x)
    // The hand: hand.stl's bounds, its y as the gripper's x, its x as the gripper's -y, its z less 0.066.
    check_box(parts[0], {-0.103990, -0.031616, -0.025925 - 0.066}, {0.100426, 0.031636, 0.065962 - 0.066}, 2e-6);
    // The fingers: pads' inner faces at +-0.04 (finger.stl's y from -0.00013), 0.02640 thick,
    // from 0.0584 + 0.00013 to 0.0584 + 0.05385 up the hand; the right one turned by pi.
    check_box(parts[2], {0.04 - 0.000133, -0.010495, 0.0584 + 0.000132 - 0.066}, {0.04 + 0.026403, 0.010479, 0.0584 + 0.053849 - 0.066}, 2e-6);
    check_box(parts[1], {-0.04 - 0.026403, -0.010479, 0.0584 + 0.000132 - 0.066}, {-0.04 + 0.000133, 0.010495, 0.0584 + 0.053849 - 0.066}, 2e-6);
    // finger_length is the tips' reach past the origin, rounded down to the 0.1 mm.
    CHECK(std::abs(parts[2].max.z() - g.finger_length) < 1e-4);
    // The palm's inner face: nothing of the hand beyond the origin on the gripper axis.
    CHECK(parts[0].max.z() <= 0);
    // Its root link sits at the hand's own origin: 0.066 back along z, turned (x, y) -> (y, -x).
    CHECK(near(g.urdf_root_pose.translation(), Vec3(0, 0, -0.066), 1e-12));
    CHECK(near(g.urdf_root_pose.linear() * Vec3(0, 1, 0), Vec3(1, 0, 0), 1e-12));
}

namespace {

struct Verdicts {
    std::vector<std::tuple<std::string, bool, bool, std::vector<bool>>> directions;
    std::optional<std::pair<std::size_t, std::size_t>> choice;
    bool operator==(const Verdicts&) const = default;
};

Verdicts verdicts(const AnalysisResult& r) {
    Verdicts v;
    for (const auto& d : r.directions) {
        std::vector<bool> trials;
        for (const auto& t : d.gripper) trials.push_back(t.accessible);
        v.directions.emplace_back(d.name, d.retrievable, d.accessible, trials);
    }
    if (r.choice) v.choice = std::pair{r.choice->direction, r.choice->trial};
    return v;
}

// The bundled scene SCENE with its gripper replaced by scenes/grippers/GRIPPER, at `resolution`.
World with_gripper(const std::string& scene, const std::string& gripper, double resolution) {
    World w = load_scene(test::source_dir() / "scenes" / scene);
    const fs::path s = write("shipped_gripper.yaml", "format: visaccess/scene-1\n"
                                                     "workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}\n"
                                                     "gripper: " + (test::source_dir() / "scenes/grippers" / gripper).string() + "\n"
                                                     "target: box\n"
                                                     "objects:\n"
                                                     "  - {id: box, model: " + (data_dir() / "objects/box.yaml").string() + "}\n");
    w.gripper = load_scene(s).gripper;
    w.settings.resolution = resolution;
    seal_meshes(w);  // the gripper's mesh, copied in
    return w;
}

}  // namespace

// On the paper's fixture the hand gives the verdicts of its box model, direction by direction
// and sample by sample, and the same choice.
TEST_CASE(the_panda_hand_gives_its_box_models_verdicts_on_the_paper_fixture) {
    auto oracle = make_raycast_oracle(0);
    const AnalysisResult hand = analyse(with_gripper("paper_cereal_box.yaml", "panda_hand.yaml", 0.001), *oracle);
    const AnalysisResult box = analyse(with_gripper("paper_cereal_box.yaml", "panda_box.yaml", 0.001), *oracle);
    CHECK(verdicts(hand) == verdicts(box));
    REQUIRE(hand.choice.has_value());
    CHECK_EQ(hand.directions[hand.choice->direction].name, std::string("-y"));
    CHECK_EQ(hand.directions[hand.choice->direction].gripper[hand.choice->trial].index, 4u);
}

// Where the fingers' real shape decides, the two part: the box fingers' tips come down on the
// ledges, the real fingers (sloping in toward their pads) pass them.
TEST_CASE(the_real_fingers_pass_where_the_box_fingers_do_not) {
    auto oracle = make_raycast_oracle(0);
    const AnalysisResult hand = analyse(with_gripper("panda_fingers_past_ledges.yaml", "panda_hand.yaml", 0.0005), *oracle);
    const AnalysisResult box = analyse(with_gripper("panda_fingers_past_ledges.yaml", "panda_box.yaml", 0.0005), *oracle);
    REQUIRE(hand.directions.size() == 1u && box.directions.size() == 1u);
    CHECK(hand.directions[0].retrievable && box.directions[0].retrievable);
    CHECK(hand.directions[0].accessible);
    CHECK(!box.directions[0].accessible);
    for (const auto& t : hand.directions[0].gripper) CHECK_EQ(t.occluded_samples, 0u);
    for (const auto& t : box.directions[0].gripper) CHECK_EQ(t.occluded_samples, 1092u);
}

// Quality and clearance read the URDF gripper as any mesh: on the ledges with quality, the
// box model must stand off until its tips clear the ledges' tops (0.067 - 0.0538 less the
// contact tolerance: 12.7 mm), the hand needs none; with clearance on the paper fixture both
// are stopped by the box between their jaws (below).
TEST_CASE(quality_and_clearance_work_on_the_urdf_gripper) {
    auto oracle = make_raycast_oracle(0);
    World hand_w = with_gripper("panda_fingers_past_ledges.yaml", "panda_hand.yaml", 0.0005);
    World box_w = with_gripper("panda_fingers_past_ledges.yaml", "panda_box.yaml", 0.0005);
    for (World* w : {&hand_w, &box_w}) w->settings.quality = true;
    const AnalysisResult hand = analyse(hand_w, *oracle), box = analyse(box_w, *oracle);
    REQUIRE(hand.choice.has_value() && box.choice.has_value());
    const GripperTrial& h = hand.directions[0].gripper[hand.choice->trial];
    const GripperTrial& b = box.directions[0].gripper[box.choice->trial];
    CHECK_EQ(*h.stand_off, 0.0);
    CHECK_EQ(*h.overlap, 1.0);
    CHECK(std::abs(*b.stand_off - 0.0127) <= 0.0005 + 1e-9);
    CHECK(std::abs(*b.overlap - (0.0462 - *b.stand_off) / 0.0462) < 1e-9);

    World hand_c = with_gripper("paper_cereal_box.yaml", "panda_hand.yaml", 0.0005);
    World box_c = with_gripper("paper_cereal_box.yaml", "panda_box.yaml", 0.0005);
    for (World* w : {&hand_c, &box_c}) {
        w->settings.clearance = true;
        w->settings.mode = Mode::far;
    }
    const AnalysisResult hc = analyse(hand_c, *oracle), bc = analyse(box_c, *oracle);
    REQUIRE(hc.choice.has_value() && bc.choice.has_value());
    const double hand_clearance = *hc.directions[hc.choice->direction].gripper[hc.choice->trial].clearance;
    const double box_clearance = *bc.directions[bc.choice->direction].gripper[bc.choice->trial].clearance;
    // The box model to a pixel of its pads' 5 mm (the bisection's step, and the grid's pixel
    // centres, which need not fall on the box's faces). The hand less: its pads are 4.87 mm
    // from the box, but the sideways growth rule (world.hpp, sideways_offsets: least squares
    // where a vertex's faces disagree) moves the inner corner of each pad's tip, where four
    // face directions meet, 1.21 c inward (and its side 0.75 c): the hand grown by c reaches
    // the box at c = 4.87 / 1.21 = 4.0 mm, to a pixel (README, Known limits).
    CHECK(std::abs(box_clearance - 0.005) <= 0.0005 + 1e-9);
    CHECK(hand_clearance >= 0.00487 / 1.21 - 0.0005 - 1e-9 && hand_clearance <= 0.00487 / 1.21 + 0.0005);
    CHECK(hand_clearance < box_clearance);
}

int main(int argc, char** argv) { return test::run_all(argc, argv); }
