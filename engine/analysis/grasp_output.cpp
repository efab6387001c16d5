#include "visaccess/analysis/grasp_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <nlohmann/json.hpp>

namespace visaccess {

double free_run(const TriangleMesh& mesh, const Vec3& direction, const Clip& clip) {
    double run = std::numeric_limits<double>::infinity();
    const Vec3 u = direction.normalized();
    for (const Vec3& p : mesh.vertices) {
        // The box: each axis's slab, left through the face ahead.
        for (int k = 0; k < 3; ++k) {
            if (p[k] < clip.workspace.min[k] || p[k] > clip.workspace.max[k]) return 0;
            if (u[k] > 0) run = std::min(run, (clip.workspace.max[k] - p[k]) / u[k]);
            else if (u[k] < 0) run = std::min(run, (clip.workspace.min[k] - p[k]) / u[k]);
        }
        // The sphere: |p + t u - c| = r, its larger root.
        if (clip.sphere_centre) {
            const Vec3 q = p - *clip.sphere_centre;
            const double r = clip.sphere_radius;
            if (q.squaredNorm() > r * r) return 0;
            const double b = q.dot(u);
            run = std::min(run, -b + std::sqrt(std::max(0.0, b * b - q.squaredNorm() + r * r)));
        }
    }
    return std::isfinite(run) ? std::max(0.0, run) : 0.0;
}

namespace {

const AccessInstance* access_named(const Object& target, const std::string& name) {
    for (const AccessInstance& a : target.access)
        if (a.name == name) return &a;
    return nullptr;
}

std::string metres(double v) {
    char text[64];
    std::snprintf(text, sizeof text, "%.4f m", v);
    return text;
}

}  // namespace

std::optional<Grasp> chosen_grasp(const World& world, const AnalysisResult& result) {
    if (!result.choice) return std::nullopt;
    const DirectionResult& d = result.directions.at(result.choice->direction);
    const GripperTrial& trial = d.gripper.at(result.choice->trial);
    const Object& target = world.target_object();
    const AccessInstance* access = access_named(target, d.name);
    if (!access || trial.index >= access->samples.size())
        throw std::logic_error("chosen_grasp: the result's choice names no sample of the world's target");
    const ContactSample& sample = access->samples[trial.index];
    const Vec3 approach = access->direction;
    const double stand_off = trial.stand_off.value_or(0.0);

    Grasp g;
    g.id = result.scene + "/" + result.target + "/" + d.name + "/" + std::to_string(trial.index);
    g.target = target.id;
    g.pose = gripper_pose(sample.point - stand_off * approach, approach, sample.closing);
    g.quality = result.settings.quality ? trial.overlap.value_or(0.0) : 1.0;

    // The proved sweeps (grasp_output.hpp): the gripper as it is (never smaller than the body
    // the analysis tested, which a side tolerance erodes) and the target, back along -d.
    const TriangleMesh gripper = world.gripper.mesh.transformed(g.pose);
    const Clip clip = world_clip(world);
    g.gripper_free = free_run(gripper, -approach, clip);
    g.target_free = free_run(target.world, -approach, clip);
    double deepest = -std::numeric_limits<double>::infinity(), nearest = std::numeric_limits<double>::infinity();
    for (const Vec3& v : gripper.vertices) deepest = std::max(deepest, v.dot(approach));
    for (const Vec3& v : target.world.vertices) nearest = std::min(nearest, v.dot(approach));
    g.clear_distance = std::max(0.0, deepest - nearest);

    g.approach = {approach, g.gripper_free, g.clear_distance};
    g.retreat = {-approach, std::min(g.gripper_free, g.target_free), g.clear_distance};
    if (!world.gripper.urdf_root.empty()) {
        g.root_link = world.gripper.urdf_root;
        g.root_pose = g.pose * world.gripper.urdf_root_pose;
    }
    if (g.gripper_free == 0)
        g.notes.push_back("the gripper at the grasp reaches outside the analysed region (the workspace" +
                          std::string(clip.sphere_centre ? " and the locality sphere" : "") +
                          "): no approach and no retreat is proved free; enlarge the workspace");
    else if (g.approach.desired_distance < g.approach.min_distance)
        g.notes.push_back("the approach is proved free for " + metres(g.approach.desired_distance) + ", less than the " +
                          metres(g.approach.min_distance) + " it needs to start clear of the target; enlarge the workspace");
    if (g.gripper_free > 0 && g.retreat.desired_distance < g.retreat.min_distance)
        g.notes.push_back("the retreat is proved free for " + metres(g.retreat.desired_distance) + ", less than its " +
                          metres(g.retreat.min_distance) + " minimum; enlarge the workspace");
    return g;
}

namespace {

// To the nanometre (as the result's points), with a decimal point, no exponent, no "-0".
std::string number(double v) {
    double r = std::round(v * 1e9) / 1e9;
    if (r == 0) r = 0;  // -0 too
    char text[64];
    std::snprintf(text, sizeof text, "%.9f", r);
    std::string s = text;
    while (s.size() > 1 && s.back() == '0' && s[s.size() - 2] != '.') s.pop_back();
    return s;
}

// A JSON string is a YAML double-quoted scalar: control characters and non-ASCII escaped.
std::string quoted(const std::string& s) { return nlohmann::json(s).dump(-1, ' ', true, nlohmann::json::error_handler_t::replace); }

std::string vector3(const Vec3& v) { return "{x: " + number(v.x()) + ", y: " + number(v.y()) + ", z: " + number(v.z()) + "}"; }

// Normalised, w >= 0 (q and -q are one rotation: the file is the same on every machine).
Eigen::Quaterniond orientation(const Pose& pose) {
    Eigen::Quaterniond q(pose.linear());
    q.normalize();
    if (q.w() < 0) q.coeffs() = -q.coeffs();
    return q;
}

std::string quaternion(const Pose& pose) {
    const Eigen::Quaterniond q = orientation(pose);
    return "{x: " + number(q.x()) + ", y: " + number(q.y()) + ", z: " + number(q.z()) + ", w: " + number(q.w()) + "}";
}

std::string motion(const char* name, const GraspMotion& m) {
    return std::string(name) + ":\n" +
           "  direction:\n"
           "    header:\n"
           "      frame_id: world\n"
           "    vector: " + vector3(m.direction) + "\n" +
           "  desired_distance: " + number(m.desired_distance) + "\n" +
           "  min_distance: " + number(m.min_distance) + "\n";
}

}  // namespace

std::string grasp_yaml(const std::optional<Grasp>& grasp) {
    std::string out = "# moveit_msgs/Grasp, written by visaccess analyze --grasp (docs/formats.md, Grasp)\n";
    if (!grasp) return out + "# no access of the target is accessible: there is no grasp\naccessible: false\n";
    const Grasp& g = *grasp;
    out += "# grasp_pose: the gripper frame (origin on its axis at the palm's inner face, z the approach, x the closing axis)\n"
           "# the gripper's sweep is proved free for " + number(g.gripper_free) + " m back along the approach, the target's for " +
           number(g.target_free) + " m; min_distance: the gripper clear of the target (" + number(g.clear_distance) + " m)\n";
    if (!g.root_link.empty()) {
        const Vec3 p = g.root_pose.translation();
        const Eigen::Quaterniond q = orientation(g.root_pose);
        out += "# the URDF root link " + quoted(g.root_link) + " is then at position [" + number(p.x()) + ", " + number(p.y()) + ", " +
               number(p.z()) + "], orientation xyzw [" + number(q.x()) + ", " + number(q.y()) + ", " + number(q.z()) + ", " +
               number(q.w()) + "]\n";
    }
    for (const std::string& note : g.notes) out += "# note: " + note + "\n";
    const Vec3 p = g.pose.translation();
    out += "id: " + quoted(g.id) + "\n" +
           "grasp_pose:\n"
           "  header:\n"
           "    frame_id: world\n"
           "  pose:\n"
           "    position: " + vector3(p) + "\n" +
           "    orientation: " + quaternion(g.pose) + "\n" +
           "grasp_quality: " + number(g.quality) + "\n" +
           motion("pre_grasp_approach", g.approach) + motion("post_grasp_retreat", g.retreat) +
           "allowed_touch_objects: [" + quoted(g.target) + "]\n";
    return out;
}

}  // namespace visaccess
