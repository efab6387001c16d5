#include "visaccess/io/urdf_gripper.hpp"

// read_urdf_gripper: the `urdf:` block's keys, the URDF read (urdf/urdf_document.hpp), the
// links under the root placed by the joint positions, and their geometries as one mesh
// (urdf/urdf_geometry.hpp) in the gripper frame.

#include <urdf_model/model.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "urdf/urdf_common.hpp"
#include "urdf/urdf_document.hpp"
#include "urdf/urdf_geometry.hpp"

namespace visaccess {
namespace fs = std::filesystem;
namespace {

using detail::finite_within;
using detail::GripperBuilder;
using detail::LinkAt;
using detail::UrdfIndex;
using detail::lower;
using detail::number_text;

// ---------------------------------------------------------------------------------------
// Poses and joints as urdfdom gives them, checked.

Pose pose_of(const urdf::Pose& p, const SourceLocation& where, const std::string& what) {
    const Vec3 t(p.position.x, p.position.y, p.position.z);
    const Eigen::Vector4d q(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w);
    if (!finite_within(t.x()) || !finite_within(t.y()) || !finite_within(t.z()))
        throw InputError(where, what + "'s origin xyz must be finite and at most " +
                                    std::to_string(static_cast<long long>(max_coordinate)) + " m in magnitude");
    if (!q.allFinite() || q.norm() < 1e-9) throw InputError(where, what + "'s origin rpy is not a rotation");
    Pose pose = Pose::Identity();
    pose.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
    pose.translation() = t;
    return pose;
}

const char* joint_type_name(int type) {
    switch (type) {
        case urdf::Joint::REVOLUTE: return "revolute";
        case urdf::Joint::CONTINUOUS: return "continuous";
        case urdf::Joint::PRISMATIC: return "prismatic";
        case urdf::Joint::FLOATING: return "floating";
        case urdf::Joint::PLANAR: return "planar";
        case urdf::Joint::FIXED: return "fixed";
        default: return "unknown";
    }
}

bool moves(const urdf::Joint& j) {
    return j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS || j.type == urdf::Joint::PRISMATIC;
}

// A joint position the gripper file gives, and where.
struct GivenPosition {
    double value;
    SourceLocation where;
};

}  // namespace

UrdfGripper read_urdf_gripper(const Field& f) {
    // The gripper file's own keys first, so that a missing one is said before any file is read.
    const MapReader u(f, {"file", "packages", "root", "joints", "geometry", "frame", "finger_length"});
    const Field file_field = u.required("file");
    const fs::path path = file_field.resolve_path(read_string(file_field));
    if (lower(path.extension().string()) == ".xacro") {
        const std::string stem = path.stem().string();
        file_field.fail("'" + path.string() + "' is a xacro file: expand it first with ROS's xacro ('xacro " + path.filename().string() +
                        " > " + stem + (lower(fs::path(stem).extension().string()) == ".urdf" ? "" : ".urdf") + "') and name the .urdf");
    }
    std::vector<std::pair<std::string, fs::path>> packages;
    if (auto p = u.optional("packages"))
        for (const NamedField& n : read_named_fields(*p)) {
            const fs::path folder = n.value.resolve_path(read_string(n.value));
            std::error_code ec;
            if (!fs::is_directory(folder, ec)) n.value.fail("package '" + shown(n.key) + "': '" + folder.string() + "' is not a folder");
            packages.emplace_back(n.key, folder);
        }
    const Field root_field = u.required("root");
    const std::string root = read_string(root_field);
    bool visual = false;
    if (auto g = u.optional("geometry")) visual = read_choice(*g, {"collision", "visual"}) == "visual";
    // The gripper frame in the root link's frame: z the approach, x the closing axis made
    // orthogonal to it.
    const MapReader frame(u.required("frame"), {"origin", "approach", "closing"});
    const Vec3 origin = read_vec3(frame.required("origin"));
    const Vec3 z = read_direction(frame.required("approach"));
    const Field closing_field = frame.required("closing");
    const Vec3 closing = read_direction(closing_field);
    const Vec3 x_raw = closing - closing.dot(z) * z;
    if (x_raw.norm() < 1e-6) closing_field.fail("the closing axis is parallel to the approach: the gripper frame needs them apart");
    const Vec3 x = x_raw.normalized();
    Pose gripper_in_root = Pose::Identity();
    gripper_in_root.linear().col(0) = x;
    gripper_in_root.linear().col(1) = z.cross(x);
    gripper_in_root.linear().col(2) = z;
    gripper_in_root.translation() = origin;
    const double finger_length = read_positive(u.required("finger_length"));
    const std::optional<Field> joints_field = u.optional("joints");

    const std::string urdf_file = path.lexically_normal().string();
    const std::string text = detail::read_urdf_text(path, file_field);
    detail::screen_urdf_text(urdf_file, text);
    const UrdfIndex index = detail::index_urdf(urdf_file, text);
    const urdf::ModelInterfaceSharedPtr model = detail::parse_urdf_model(text, index);
    const auto joint_at = [&](const std::string& name) { return index.joints.count(name) ? index.joints.at(name).where : index.robot; };

    const urdf::LinkConstSharedPtr root_link = model->getLink(root);
    if (!root_link) {
        std::string names;
        std::size_t k = 0;
        for (const auto& entry : model->links_) {
            if (k++ == 8) {
                names += ", ...";
                break;
            }
            names += (names.empty() ? "" : ", ") + entry.first;
        }
        root_field.fail("the URDF '" + urdf_file + "' has no link '" + shown(root) + "' (its links: " + names + ")");
    }

    // The links and joints under the root, parents before children (a loop, not recursion: a
    // chain of a million links must not overflow the stack).
    struct Step {
        urdf::JointConstSharedPtr joint;  // the joint leading to links[i + 1]
        std::size_t parent;               // its parent link, an index into links
    };
    std::vector<urdf::LinkConstSharedPtr> links{root_link};
    std::vector<Step> steps;
    std::set<std::string> reached{root};
    for (std::size_t i = 0; i < links.size(); ++i)
        for (const urdf::JointSharedPtr& j : links[i]->child_joints) {
            const urdf::LinkConstSharedPtr child = model->getLink(j->child_link_name);
            if (!child) throw InputError(joint_at(j->name), "joint '" + j->name + "' leads to no link");
            if (!reached.insert(child->name).second)
                throw InputError(joint_at(j->name), "joint '" + j->name + "' leads to link '" + child->name +
                                                        "', reached already: the URDF's links are no tree");
            steps.push_back({j, i});
            links.push_back(child);
        }
    std::set<std::string> below;
    for (const Step& s : steps) below.insert(s.joint->name);

    // Joint positions given: each a joint that moves the gripper (below the root, or led by a
    // mimic joint that is), of a moving type, and not itself a mimic.
    std::map<std::string, GivenPosition> given;
    if (joints_field)
        for (const NamedField& n : read_named_fields(*joints_field)) {
            const urdf::JointConstSharedPtr j = model->getJoint(n.key);
            if (!j) n.value.fail("the URDF '" + urdf_file + "' has no joint '" + shown(n.key) + "'");
            bool leads = false;
            for (const Step& s : steps)
                if (s.joint->mimic && s.joint->mimic->joint_name == n.key) leads = true;
            if (!below.count(n.key) && !leads)
                n.value.fail("joint '" + n.key + "' does not move the gripper: it is not below the root link '" + root + "'");
            if (j->mimic)
                n.value.fail("joint '" + n.key + "' mimics '" + j->mimic->joint_name + "': give the position of '" + j->mimic->joint_name + "' instead");
            if (!moves(*j))
                n.value.fail("joint '" + n.key + "' is " + joint_type_name(j->type) + ": only revolute, continuous and prismatic joints take a position");
            const double value = j->type == urdf::Joint::PRISMATIC ? read_coordinate(n.value) : read_number(n.value);
            given.emplace(n.key, GivenPosition{value, n.value.where});
        }

    // A leader given above the root (its mimic below it moves the gripper) is within its own limits too.
    for (const auto& [name, g] : given) {
        const urdf::JointConstSharedPtr j = model->getJoint(name);
        if (below.count(name) || j->type == urdf::Joint::CONTINUOUS || !j->limits) continue;
        if (!(g.value >= j->limits->lower && g.value <= j->limits->upper))
            throw InputError(g.where, "joint '" + name + "' at " + number_text(g.value) + " is beyond its limits [" +
                                          number_text(j->limits->lower) + ", " + number_text(j->limits->upper) + "] (" +
                                          joint_at(name).file + ":" + std::to_string(joint_at(name).line) + ")");
    }

    // A joint's position: given, a mimic's (multiplier * leader + offset, followed along a
    // chain of mimics), or 0; and the joint whose position decides it.
    const auto position = [&](const urdf::Joint& joint) {
        double scale = 1, offset = 0;
        const urdf::Joint* j = &joint;
        std::set<std::string> seen{j->name};
        while (j->mimic) {
            const SourceLocation mimic_at = index.joints.count(j->name) ? index.joints.at(j->name).mimic : index.robot;
            const urdf::JointConstSharedPtr leader = model->getJoint(j->mimic->joint_name);
            if (!leader) throw InputError(mimic_at, "joint '" + j->name + "' mimics joint '" + shown(j->mimic->joint_name) + "', which the URDF has not");
            if (!std::isfinite(j->mimic->multiplier) || !std::isfinite(j->mimic->offset))
                throw InputError(mimic_at, "joint '" + j->name + "': its mimic multiplier and offset must be finite");
            offset += scale * j->mimic->offset;
            scale *= j->mimic->multiplier;
            if (!seen.insert(leader->name).second)
                throw InputError(mimic_at, "joint '" + j->name + "' mimics '" + leader->name + "', which follows it back: a cycle of mimic joints");
            j = leader.get();
        }
        const auto g = given.find(j->name);
        const double q = scale * (g == given.end() ? 0.0 : g->second.value) + offset;
        if (!finite_within(q))
            throw InputError(joint_at(joint.name), "joint '" + joint.name + "' would be at " + number_text(q) + ", beyond 10000");
        return std::pair{q, j};
    };
    std::vector<Pose> link_pose{Pose::Identity()};
    for (const Step& s : steps) {
        const urdf::Joint& j = *s.joint;
        const SourceLocation where = joint_at(j.name);
        const auto [q, leader] = position(j);
        if (moves(j) && j.type != urdf::Joint::CONTINUOUS && j.limits) {
            const double lo = j.limits->lower, hi = j.limits->upper;
            const double slack = 1e-12 * std::max({1.0, std::abs(lo), std::abs(hi)});
            if (!(q >= lo - slack && q <= hi + slack)) {
                // std::string("["), not "[": GCC 12 warns falsely (-Wrestrict) on "[" + number_text(lo) here.
                const std::string limits = std::string("[") + number_text(lo) + ", " + number_text(hi) + "] (" + where.file + ":" +
                                           std::to_string(where.line) + ")";
                const auto g = given.find(leader->name);
                if (leader == &j && g != given.end())
                    throw InputError(g->second.where, "joint '" + j.name + "' at " + number_text(q) + " is beyond its limits " + limits);
                if (g != given.end())
                    throw InputError(g->second.where, "joint '" + leader->name + "' at " + number_text(g->second.value) + " puts its mimic joint '" +
                                                          j.name + "' at " + number_text(q) + ", beyond its limits " + limits);
                throw InputError(joints_field ? joints_field->where : f.where,
                                 "joint '" + j.name + "' is not given in 'joints', and its position " + number_text(q) +
                                     (leader == &j ? " (the default)" : " (its mimic leader '" + leader->name + "' at 0)") +
                                     " is beyond its limits " + limits + ": give its position");
            }
        }
        Pose motion = Pose::Identity();
        if (moves(j)) {
            const Vec3 axis(j.axis.x, j.axis.y, j.axis.z);
            if (!axis.allFinite() || axis.norm() < 1e-9) throw InputError(where, "joint '" + j.name + "' has no axis (its <axis xyz> is zero)");
            if (j.type == urdf::Joint::PRISMATIC) motion.translation() = q * axis.normalized();
            else motion.linear() = Eigen::AngleAxisd(q, axis.normalized()).toRotationMatrix();
        }
        link_pose.push_back(link_pose[s.parent] * pose_of(j.parent_to_joint_origin_transform, where, "joint '" + j.name + "'") * motion);
    }

    GripperBuilder builder(path, std::move(packages));
    for (std::size_t i = 0; i < links.size(); ++i) {
        const urdf::Link& link = *links[i];
        const LinkAt* link_at = index.links.count(link.name) ? &index.links.at(link.name) : nullptr;
        const std::vector<SourceLocation>* located = link_at ? (visual ? &link_at->visual : &link_at->collision) : nullptr;
        const std::size_t count = visual ? link.visual_array.size() : link.collision_array.size();
        for (std::size_t k = 0; k < count; ++k) {
            const urdf::GeometrySharedPtr geometry = visual ? link.visual_array[k]->geometry : link.collision_array[k]->geometry;
            const urdf::Pose& placed = visual ? link.visual_array[k]->origin : link.collision_array[k]->origin;
            const SourceLocation where = located && k < located->size() ? (*located)[k] : link_at ? link_at->where : index.robot;
            if (!geometry) throw InputError(where, "a geometry of link '" + link.name + "' has no shape");
            const std::string what = std::string(visual ? "a <visual>" : "a <collision>") + " of link '" + link.name + "'";
            builder.add(*geometry, link_pose[i] * pose_of(placed, where, what), where, link.name);
        }
    }
    if (builder.parts() == 0)
        root_field.fail("no link from '" + root + "' down has a <" + (visual ? "visual" : "collision") + "> geometry in '" + urdf_file + "'");

    UrdfGripper out;
    out.root = root;
    out.root_in_gripper = gripper_in_root.inverse();
    out.mesh = builder.mesh().transformed(out.root_in_gripper);
    out.finger_length = finger_length;
    out.parts = builder.parts();
    return out;
}

}  // namespace visaccess
