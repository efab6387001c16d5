// MoveIt .scene files (io/moveit_scene.hpp): both text formats, every shape type MoveIt
// writes, pose composition, the obstacles ID/k and `exclude` of a scene's `moveit_scene:`,
// the tessellation's containment, and export-moveit's file read back (the same meshes to the
// bit, and the same verdicts and counts on the ray caster).
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <yaml-cpp/yaml.h>

#include "check.hpp"
#include "source_dir.hpp"
#include "visaccess/analysis/analysis.hpp"
#include "visaccess/io/moveit_scene.hpp"
#include "visaccess/io/scene_loader.hpp"
#include "visaccess/oracle/raycast/raycast_oracle.hpp"

using namespace visaccess;
namespace fs = std::filesystem;

namespace {

fs::path scratch() {
    static const fs::path dir = [] {
        const fs::path d = fs::temp_directory_path() / ("visaccess_test_moveit_scene_" + std::to_string(::getpid()));
        fs::remove_all(d);
        fs::create_directories(d);
        return d;
    }();
    return dir;
}

fs::path scenes() { return fs::absolute(test::source_dir() / "scenes").lexically_normal(); }

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// The message of the InputError `f` throws, as FILE:LINE:COL: error: WHAT ("" when none).
template <typename F>
std::string error_of(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

bool near(const Vec3& a, const Vec3& b, double eps = 1e-12) { return (a - b).norm() <= eps; }

// The newer format with one object of every shape type, as saveGeometryToStream writes it.
const char* const every_shape = R"(every_shape
* thing
1 2 3
0 0 0 1
5
box
0.1 0.2 0.3
0 0 0
0 0 0 1
0 0 0 0
cylinder
0.05 0.4
0.5 0 0
0 0 0 1
0 0 0 0
sphere
0.25
0 0.5 0
0 0 0 1
0.5 0.5 0.5 1
cone
0.1 0.2
0 0 0.5
0 0 0 1
0 0 0 0
mesh
4 4
0 0 0
1 0 0
0 1 0
0 0 1
0 2 1
0 1 3
0 3 2
1 2 3
0 0 -1
0 0 0 1
0 0 0 0
2
grip
0 0 0.1
0 0 0 1
tip
0 0 0.2
0 0 0 1
.
)";

TEST_CASE(newer_format_reads_every_shape_type_placed_by_object_and_shape_poses) {
    const MoveItScene s = parse_moveit_scene(every_shape, "every.scene");
    CHECK_EQ(s.name, std::string("every_shape"));
    CHECK(s.newer_format);
    REQUIRE(s.objects.size() == 1u);
    const MoveItObject& o = s.objects[0];
    CHECK_EQ(o.id, std::string("thing"));
    CHECK_EQ(o.where.line, 2u);
    REQUIRE(o.shapes.size() == 5u);
    const char* types[] = {"box", "cylinder", "sphere", "cone", "mesh"};
    const std::size_t lines[] = {6, 11, 16, 21, 26};
    for (std::size_t k = 0; k < 5; ++k) {
        CHECK_EQ(o.shapes[k].type, std::string(types[k]));
        CHECK_EQ(o.shapes[k].where.line, lines[k]);
        CHECK_EQ(o.shapes[k].where.column, 1u);
    }
    CHECK_EQ(o.subframes.size(), 2u);
    CHECK_EQ(o.subframes[1], std::string("tip"));
    // The box: 0.1 x 0.2 x 0.3 about the object's origin (1, 2, 3).
    const AlignedBox box = o.shapes[0].mesh.bounds();
    CHECK(near(box.min, {0.95, 1.9, 2.85}));
    CHECK(near(box.max, {1.05, 2.1, 3.15}));
    // The cylinder along z at (1.5, 2, 3), 0.4 long, its corners at r / cos(pi / 48).
    const AlignedBox cyl = o.shapes[1].mesh.bounds();
    CHECK(near(cyl.max, {1.5 + 0.05 / std::cos(M_PI / 48), 2 + 0.05 / std::cos(M_PI / 48) * std::sin(M_PI / 2), 3.2}, 1e-9));
    CHECK(std::abs(cyl.min.z() - 2.8) < 1e-12);
    // The cone's tip at +length/2 on its axis, its base at -length/2 (geometric_shapes).
    const TriangleMesh& cone = o.shapes[3].mesh;
    CHECK(near(cone.vertices[moveit_round_segments], {1, 2, 3.6}));
    CHECK(std::abs(cone.bounds().min.z() - 3.4) < 1e-12);
    // The mesh: its vertices as given, moved by the shape pose (z -1) and the object pose.
    const TriangleMesh& mesh = o.shapes[4].mesh;
    REQUIRE(mesh.vertices.size() == 4u);
    CHECK(near(mesh.vertices[3], {1, 2, 3}));
    CHECK(near(mesh.vertices[1], {2, 2, 2}));
    CHECK_EQ(mesh.triangles[1][2], 3u);
    for (std::size_t k = 0; k < 5; ++k) CHECK(!closed_mesh_defect(o.shapes[k].mesh));
}

TEST_CASE(older_format_has_no_object_pose_and_no_subframes) {
    const char* text = "old\n* a\n1\nbox\n1 1 1\n0.5 0 0\n0 0 0 1\n0 0 0 0\n* b\n2\nsphere\n0.1\n0 0 0\n0 0 0 1\n0 0 0 0\n"
                       "cylinder\n0.1 0.2\n0 0 1\n0 0 0 1\n1 0 0 1\n.\n";
    const MoveItScene s = parse_moveit_scene(text, "old.scene");
    CHECK(!s.newer_format);
    REQUIRE(s.objects.size() == 2u);
    CHECK_EQ(s.objects[1].id, std::string("b"));
    CHECK_EQ(s.objects[1].shapes.size(), 2u);
    CHECK(s.objects[0].pose.isApprox(Pose::Identity()));
    CHECK(near(s.objects[0].shapes[0].mesh.bounds().centre(), {0.5, 0, 0}));
    CHECK(near(s.objects[1].shapes[1].mesh.bounds().max, {0.1 / std::cos(M_PI / 48), 0.1 / std::cos(M_PI / 48), 1.1}, 1e-9));
}

TEST_CASE(a_rotated_object_pose_turns_its_shapes_poses) {
    // Object turned 90 degrees about z (x y z w), a 0.1 x 0.2 x 0.3 box 1 m along the object's x.
    const char* text = "r\n* o\n0 0 1\n0 0 0.7071067811865476 0.7071067811865476\n1\nbox\n0.1 0.2 0.3\n1 0 0\n0 0 0 1\n"
                       "0 0 0 0\n0\n.\n";
    const MoveItScene s = parse_moveit_scene(text, "r.scene");
    const AlignedBox b = s.objects[0].shapes[0].mesh.bounds();
    CHECK(near(b.centre(), {0, 1, 1}, 1e-12));
    CHECK(near(b.max - b.min, {0.2, 0.1, 0.3}, 1e-12));
}

TEST_CASE(round_shapes_are_circumscribed) {
    // Every face plane of each mesh lies at least r from the shape's axis (or centre), and its
    // farthest point at most r / cos(pi / 48) (a sphere's: by the nearest-face scale).
    const double r = 0.3;
    const auto min_face_distance = [](const TriangleMesh& m, bool axial) {
        double nearest = 1e9;
        for (const auto& t : m.triangles) {
            const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
            Vec3 n = (b - a).cross(c - a).normalized();
            if (axial && std::abs(n.z()) > 1e-9) continue;  // caps: at the length, exactly
            nearest = std::min(nearest, n.dot(a));
        }
        return nearest;
    };
    CHECK(std::abs(min_face_distance(moveit_cylinder_mesh(r, 1), true) - r) < 1e-12);
    CHECK(std::abs(min_face_distance(moveit_sphere_mesh(r), false) - r) < 1e-12);
    // The cone's side faces hold the cone (tip and base circle): each lies r cos(a) from the
    // base circle's farthest point along its normal, where a is the side's half-angle.
    const TriangleMesh cone = moveit_cone_mesh(r, 1);
    for (const auto& t : cone.triangles) {
        const Vec3 &a = cone.vertices[t[0]], &b = cone.vertices[t[1]], &c = cone.vertices[t[2]];
        const Vec3 n = (b - a).cross(c - a).normalized();
        if (n.z() < -0.99) continue;
        const Vec3 radial = Vec3(n.x(), n.y(), 0).normalized();
        CHECK(n.dot(Vec3(0, 0, -0.5) + r * radial) <= n.dot(a) + 1e-12);  // the circle is inside
    }
    for (const TriangleMesh& m : {moveit_cylinder_mesh(r, 1), moveit_cone_mesh(r, 1), moveit_sphere_mesh(r)}) {
        CHECK(!closed_mesh_defect(m));
        CHECK(m.signed_volume() > 0);
    }
    // A sphere's poles stand farthest out: 1.0043 r (its thin cap triangles are nearest).
    CHECK(std::abs(moveit_sphere_mesh(r).bounds().max.z() / r - 1.004287) < 1e-6);
}

TEST_CASE(fixture_obstacles_are_named_id_slash_k_without_the_excluded) {
    const World w = load_scene(scenes() / "moveit_table_objects.yaml");
    const std::vector<std::string> ids{"table/0", "left_book/0", "right_book/0", "mug/0", "orange/0", "funnel/0", "funnel/1"};
    CHECK_EQ(w.obstacle_ids.size(), ids.size());
    CHECK_EQ(w.obstacles.size(), ids.size());
    for (std::size_t i = 0; i < ids.size() && i < w.obstacle_ids.size(); ++i) CHECK_EQ(w.obstacle_ids[i], ids[i]);
    // The table's top at z 0; the mug's shape 5 cm up in its frame at y 0.22.
    CHECK(std::abs(w.obstacles[0].bounds().max.z()) < 1e-15);
    CHECK(near(w.obstacles[3].bounds().centre(), {0, 0.22, 0.05}, 1e-12));
}

TEST_CASE(the_scene_pose_places_the_file_frame) {
    // The older-format fixture's frame stands 5 cm along -x: its table is centred once placed.
    const World w = load_scene(scenes() / "moveit_old_format.yaml");
    REQUIRE(w.obstacles.size() == 5u);
    CHECK_EQ(w.obstacle_ids[2], std::string("roof/0"));
    CHECK_EQ(w.obstacle_ids[4], std::string("clutter/1"));
    CHECK(near(w.obstacles[0].bounds().centre(), {0, 0, -0.01}, 1e-12));
    CHECK(near(w.obstacles[2].bounds().min, {-0.12, -0.06, 0.40}, 1e-12));
    // A turned scene frame: the YAML pose composes before the object's.
    const fs::path f = scratch() / "turned.yaml";
    write(f, "format: visaccess/scene-1\nworkspace: {min: [-1, -1, -1], max: [1, 1, 1]}\ngripper: " +
                 (scenes() / "grippers/small_parallel.yaml").string() + "\ntarget: b\nobjects:\n  - id: b\n    model: " +
                 (scenes() / "objects/cereal_box.yaml").string() +
                 "\nobstacles:\n  - moveit_scene: " + (scenes() / "moveit/table.scene").string() +
                 "\n    pose: {position: [0, 0, 1], orientation: {rpy: [0, 0, 1.5707963267948966]}}\n"
                 "    exclude: [table, cereal_box, orange, funnel, mug]\n");
    const World t = load_scene(f);
    REQUIRE(t.obstacles.size() == 2u);
    CHECK_EQ(t.obstacle_ids[0], std::string("left_book/0"));
    CHECK(near(t.obstacles[0].bounds().centre(), {0, -0.16, 1.2}, 1e-12));  // (-0.16, 0, 0.2) turned
}

TEST_CASE(exclude_must_name_objects_of_the_file) {
    const fs::path f = scratch() / "bad_exclude.yaml";
    const std::string head = "format: visaccess/scene-1\nworkspace: {min: [-1, -1, -1], max: [1, 1, 1]}\ngripper: " +
                             (scenes() / "grippers/small_parallel.yaml").string() + "\ntarget: b\nobjects:\n  - id: b\n    model: " +
                             (scenes() / "objects/cereal_box.yaml").string() + "\nobstacles:\n  - moveit_scene: " +
                             (scenes() / "moveit/shelf.scene").string() + "\n";
    write(f, head + "    exclude: [cereal_box, cereal]\n");
    CHECK_EQ(error_of([&] { load_scene(f); }),
             f.string() + ":10:27: error: exclude names 'cereal', which is not an object of '" +
                 (scenes() / "moveit/shelf.scene").string() + "'");
    write(f, head + "    exclude: [bottle, bottle]\n");
    CHECK_EQ(error_of([&] { load_scene(f); }), f.string() + ":10:23: error: exclude names 'bottle' twice");
    write(f, head + "    id: shelf\n");
    CHECK(error_of([&] { load_scene(f); }).find(":10:5: error: a moveit_scene obstacle takes its ids from the file") !=
          std::string::npos);
}

// Malformed inputs, each at its token (the reliability tests run the same through the CLI).
TEST_CASE(malformed_files_are_refused_at_their_token) {
    struct Row {
        const char* text;
        const char* error;
    };
    const Row rows[] = {
        {"", "m.scene:1:1: error: an empty file: a MoveIt scene starts with its name's line"},
        {"s\n* a\n0 0 0\n0 0 0 1\n1\nbox\n1 1", "m.scene:7:4: error: the file ends where the box z size of shape 0 of object 'a' was expected"},
        {"s\n* a\n0 0 0\n0 0 0 1\n1\nbox\n1 1 1\n0 0 0\n0 0 0 1\n0 0 0 0\n0\n",
         "m.scene:12:1: error: the file ends without the '.' line that closes a MoveIt scene"},
        {"s\n* a\n0 0 0\n0 0 0 1\n1\nbox\n1 nan 1\n", "m.scene:7:3: error: the box y size of shape 0 of object 'a' must be a finite number, got 'nan'"},
        {"s\n* a\n0 0 0\n0 0 0 1\n1\nbox\n1 -1 1\n",
         "m.scene:7:3: error: the box y size of shape 0 of object 'a' must be above zero and at most 10000 m, got -1"},
        {"s\n* a\n0 0 0\n0 0 0 1\n1\nplane\n0 0 1 0\n",
         "m.scene:6:1: error: a plane shape (shape 0 of object 'a') is infinite, a x + b y + c z + d = 0: visaccess reads "
         "bounded geometry only; give it as a thin box or a mesh"},
        {"s\n* a\n0 0 0\n0 0 0 1\n1\ncapsule\n", "m.scene:6:1: error: unknown shape type 'capsule' for shape 0 of object 'a'"},
        {"s\n* a\n0 0 0\n0 0 0 1\n1\nmesh\n3 1\n0 0 0\n1 0 0\n0 1 0\n0 1 3\n",
         "m.scene:11:5: error: corner 2 of triangle 0 of shape 0 of object 'a' names vertex 3, but the mesh has 3 vertices (0 to 2)"},
        {"s\n* a\n0 0 0\n0 0 0 1\n-1\n", "m.scene:5:1: error: expected the shape count of object 'a' (a whole number"},
        {"s\n* a\n0 0 0\n0 0 0 1\n900\nbox\n", "m.scene:5:1: error: the shape count of object 'a' is 900, more than the"},
        {"s\n* a\n0 0 0\n0 0 0 2\n", "m.scene:4:1: error: the quaternion (x y z w) of the pose of object 'a' has norm 2"},
        {"s\n* a\n0 0 0\n0 0 0 1\n0\n0\n* a\n0 0 0\n0 0 0 1\n0\n0\n.\n", "m.scene:7:1: error: a second object with the id 'a'"},
        {"s\n*\n", "m.scene:2:1: error: an object's '*' line names no id"},
        {"s\n* a\n0 0 0\n0 0 0 1\n0\n0\n.\nmore\n", "m.scene:8:1: error: text after the '.' that ends the scene ('more')"},
        {"s\n* a\n0 0 0\n0 0 0 1\n0\n0\n+ b\n", "m.scene:7:1: error: expected '* ID' (an object) or '.' (the end of the scene), got '+'"},
        // The older format decided by the first object: a later pose line is read as a count.
        {"s\n* a\n0\n* b\n0 0 0\n0 0 0 1\n0\n.\n",
         "m.scene:5:3: error: expected '* ID' (an object) or '.' (the end of the scene), got '0' (read in the older format, "
         "without object pose lines, because line 3 holds no space, as MoveIt decides)"},
        {"s\n* a\n0 0 0\n0 0 0 1\n1\nsphere\n1e999\n", "m.scene:7:1: error: the sphere radius of shape 0 of object 'a' is out of range"},
        {"s\n* a\n0 0 0\n0 0 0 1\n1\nmesh\n3 0\n0 0 0\n1 0 0\n0 1 0\n", "m.scene:7:3: error: a mesh needs at least 1 triangle"},
    };
    for (const Row& row : rows) {
        const std::string e = error_of([&] { parse_moveit_scene(row.text, "m.scene"); });
        if (e.rfind(row.error, 0) != 0) std::printf("  got      %s\n  expected %s...\n", e.c_str(), row.error);
        CHECK(e.rfind(row.error, 0) == 0);
    }
}

// export-moveit's text, read back: every object at its pose with its own mesh, the planes and
// obstacles as world-frame meshes, the same doubles.
TEST_CASE(export_reads_back_to_the_same_meshes) {
    const World w = load_scene(scenes() / "plane_blocker_tilted.yaml");
    const MoveItScene s = parse_moveit_scene(moveit_scene_text(w), "x.scene");
    CHECK(s.newer_format);
    CHECK_EQ(s.name, std::string("plane_blocker_tilted"));
    REQUIRE(s.objects.size() == w.objects.size() + w.planes.size() + w.obstacles.size());
    CHECK_EQ(s.objects[0].id, std::string("block"));
    CHECK_EQ(s.objects[1].id, std::string("table"));
    CHECK_EQ(s.objects[2].id, std::string("slanted_board"));
    CHECK(s.objects[0].pose.isApprox(w.objects[0].pose, 1e-15));
    const auto same = [](const TriangleMesh& a, const TriangleMesh& b) {
        if (a.vertices.size() != b.vertices.size() || a.triangles != b.triangles) return false;
        for (std::size_t i = 0; i < a.vertices.size(); ++i)
            if (a.vertices[i] != b.vertices[i]) return false;
        return true;
    };
    CHECK(same(s.objects[1].shapes[0].mesh, w.planes[0]));
    CHECK(same(s.objects[2].shapes[0].mesh, w.planes[1]));
}

// A scene, exported, then read as a scene whose only obstacle is the exported file (the target
// excluded): the same verdicts and the same counts, direction by direction, on the ray caster.
void round_trip(const std::string& fixture) {
    const fs::path original = scenes() / (fixture + ".yaml");
    const World a = load_scene(original);
    const fs::path exported = scratch() / (fixture + ".scene");
    write(exported, moveit_scene_text(a));
    YAML::Node doc = YAML::LoadFile(original.string());
    for (const char* key : {"planes", "obstacles", "octree", "capture"}) doc.remove(key);
    if (doc["gripper"].IsScalar()) doc["gripper"] = (scenes() / doc["gripper"].as<std::string>()).string();
    for (YAML::Node o : doc["objects"]) o["model"] = (scenes() / o["model"].as<std::string>()).string();
    YAML::Node obstacle;
    obstacle["moveit_scene"] = exported.string();
    obstacle["exclude"].push_back(a.target_object().id);
    doc["obstacles"].push_back(obstacle);
    const fs::path again = scratch() / (fixture + "_round_trip.yaml");
    YAML::Emitter out;
    out << doc;
    write(again, out.c_str());
    const World b = load_scene(again);
    CHECK_EQ(b.obstacles.size(), a.planes.size() + a.obstacles.size() + (a.cells ? a.cells->cells.size() : 0) +
                                     (a.objects.size() - 1));
    const auto oracle = make_raycast_oracle(2);
    const AnalysisResult ra = analyse(a, *oracle), rb = analyse(b, *oracle);
    REQUIRE(ra.directions.size() == rb.directions.size());
    for (std::size_t i = 0; i < ra.directions.size(); ++i) {
        const DirectionResult &x = ra.directions[i], &y = rb.directions[i];
        CHECK_EQ(x.name, y.name);
        CHECK_EQ(x.evaluated, y.evaluated);
        CHECK_EQ(x.retrievable, y.retrievable);
        CHECK_EQ(x.accessible, y.accessible);
        CHECK_EQ(x.object_occluded_samples, y.object_occluded_samples);
    }
    REQUIRE(ra.choice.has_value() == rb.choice.has_value());
    if (ra.choice) {
        CHECK_EQ(ra.choice->direction, rb.choice->direction);
        CHECK_EQ(ra.choice->trial, rb.choice->trial);
    }
}

TEST_CASE(export_round_trip_paper_cereal_box) { round_trip("paper_cereal_box"); }
TEST_CASE(export_round_trip_planes_tilted) { round_trip("plane_blocker_tilted"); }
TEST_CASE(export_round_trip_octree_cells) { round_trip("points_walls_ply"); }
TEST_CASE(export_round_trip_top_first_clutter) { round_trip("top_first_clutter"); }
TEST_CASE(export_round_trip_moveit_shelf) { round_trip("moveit_shelf"); }

}  // namespace

int main(int argc, char** argv) { return test::run_all(argc, argv); }
