#pragma once
// The chosen access as a moveit_msgs/Grasp (formats.md, Grasp: `visaccess analyze --grasp`),
// for a MoveIt pick pipeline.
//
// What the distances mean (README, "The answer as a moveit_msgs/Grasp"). The analysis proves
// two sweeps free of the environment inside the analysed region (the workspace, and the
// locality sphere when there is one), and nothing outside it:
//   - the object test: the target swept from its pose toward the camera (along -d),
//   - the gripper test: the gripper, at its final pose (the chosen sample, moved back by the
//     stand-off with quality), swept the same way, the target part of its environment.
// A straight motion of a body is then proved free for as long as everything it sweeps stays
// inside that region: the body's free run along -d (free_run below: the region is convex, so
// it is the smallest run of any of the body's vertices to the region's boundary).
//   pre_grasp_approach: along d; desired_distance the gripper's free run (a pre-grasp pose
//     that far back reaches the grasp through proved-free space).
//   post_grasp_retreat: along -d; desired_distance the smaller of the gripper's and the
//     target's free runs (the two leave together).
//   min_distance (both): the clear distance, how far back the gripper must start to lie
//     wholly in front of the target along d (no gripper point deeper than the target's
//     nearest point); a contact on the face the gripper meets makes it the fingers' reach
//     past the contact point, L - s. A shorter approach starts with the fingers already
//     around the object; the retreat takes them at least as far back out.
#include <optional>
#include <string>
#include <vector>

#include "visaccess/analysis/analysis.hpp"

namespace visaccess {

// One approach or retreat (moveit_msgs/GripperTranslation), in the world frame.
struct GraspMotion {
    Vec3 direction = Vec3::Zero();  // unit
    double desired_distance = 0;    // metres
    double min_distance = 0;        // metres
};

struct Grasp {
    std::string id;              // SCENE/TARGET/DIRECTION/SAMPLE
    std::string target;          // the target's id (allowed_touch_objects)
    Pose pose = Pose::Identity();  // the gripper frame at the chosen sample (stand-off included), world
    GraspMotion approach, retreat;
    double quality = 1;          // the chosen sample's overlap with quality, else 1
    double gripper_free = 0, target_free = 0;  // the free runs along -d (see above)
    double clear_distance = 0;
    std::string root_link;       // a URDF gripper's root link, and its pose (world)
    Pose root_pose = Pose::Identity();
    std::vector<std::string> notes;  // what a user must know: a distance proved shorter than needed
};

// How far `mesh` (world frame) can move along the unit `direction` with every point of it in
// `clip`'s region (its workspace box, and sphere when it has one): the smallest such run of
// its vertices, 0 when one lies outside already.
double free_run(const TriangleMesh& mesh, const Vec3& direction, const Clip& clip);

// The grasp of `result`'s chosen access (analysed on `world`), or nothing when there is none.
std::optional<Grasp> chosen_grasp(const World& world, const AnalysisResult& result);

// The Grasp as YAML (a moveit_msgs/Grasp message, as `ros2 topic echo` prints one, with the
// fields formats.md names and allowed_touch_objects), or `accessible: false`. Numbers are
// written to 1e-9 with a decimal point (a YAML float in both 1.1 and 1.2), strings as JSON
// strings (YAML double-quoted scalars).
std::string grasp_yaml(const std::optional<Grasp>& grasp);

}  // namespace visaccess
