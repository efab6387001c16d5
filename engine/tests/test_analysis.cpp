// The analysis's own geometry: each access's view must hold every query it makes (a region
// built from looser or tighter boxes than the oracles' footprints made valid scenes fail).
#include <random>

#include "visaccess/analysis/analysis.hpp"
#include "check.hpp"
#include "visaccess/core/pose.hpp"

using namespace visaccess;

namespace {

World wide_rotated_world(double yaw, const Vec3& direction, const Vec3& closing) {
    World w;
    w.workspace.min = Vec3::Constant(-1);
    w.workspace.max = Vec3::Constant(1);
    w.settings.resolution = 0.002;
    Object disc;
    disc.id = "disc";
    disc.local = make_cylinder(0.3, 0.05, 48);
    disc.pose = make_pose(Vec3(0.1, -0.05, 0.2), quaternion_from_rpy(0.3, -0.2, yaw));
    disc.world = disc.local.transformed(disc.pose);
    AccessInstance a;
    a.name = "oblique";
    a.direction = direction.normalized();
    a.samples = {{disc.pose * Vec3(0.3, 0, 0), closing}, {disc.pose * Vec3(0, 0.3, 0.025), closing}};
    disc.access = {a};
    w.objects = {disc};
    w.gripper.mesh = make_box({0.2, 0.05, 0.03}, {0, 0, -0.015});  // a wide palm
    w.gripper.mesh.append(make_box({0.01, 0.02, 0.1}, {0.09, 0, 0.05}));
    w.gripper.finger_length = 0.1;
    w.gripper.sideways = sideways_offsets(w.gripper.mesh);
    return w;
}

}  // namespace

// The body's footprint lies in the view's region and its depth in the view's range.
static void check_in_view(const View& view, const TriangleMesh& body, const Pose& p) {
    CHECK(view.in_region(view.footprint(body.bounds(), p)));
    for (const Vec3& v : body.vertices) {
        const double depth = view.to_grid(p * v).z();
        CHECK(depth > 0 && depth < view.depth_range());
    }
}

TEST_CASE(every_query_footprint_lies_in_the_access_region) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    int checked = 0;
    for (int k = 0; k < 60; ++k) {
        const Vec3 d(u(rng), u(rng), u(rng));
        const Vec3 c = d.cross(Vec3(u(rng), u(rng), u(rng)));
        if (d.norm() < 0.1 || c.norm() < 0.1) continue;
        World w = wide_rotated_world(M_PI * u(rng), d, c.normalized());
        const Object& t = w.target_object();
        const AccessInstance& a = t.access[0];
        const View view = access_view(w, a);
        CHECK(view.in_region(view.footprint(t.local.bounds(), t.pose)));
        for (const auto& s : a.samples) check_in_view(view, w.gripper.mesh, gripper_pose(s.point, a.direction, s.closing));
        // With quality and clearance: the farthest stand-off, grown the most (every other
        // step lies between it and the plain gripper at the contact point).
        w.settings.quality = w.settings.clearance = true;
        const View wider = access_view(w, a);
        for (const auto& s : a.samples)
            check_in_view(wider, w.gripper.grown(max_clearance),
                          gripper_pose(s.point - w.gripper.finger_length * a.direction, a.direction, s.closing));
        ++checked;
    }
    CHECK(checked > 40);
}

TEST_CASE(priority_order_is_stable_for_ties) {
    Object o;
    for (const auto& [name, priority] : {std::pair{"a", 1.0}, {"b", 2.0}, {"c", 1.0}, {"d", 2.0}}) {
        AccessInstance a;
        a.name = name;
        a.priority = priority;
        o.access.push_back(a);
    }
    std::string order;
    for (const AccessInstance* a : access_in_priority_order(o)) order += a->name;
    CHECK_EQ(order, std::string("bdac"));
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
